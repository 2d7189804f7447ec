// End-to-end: `boomsim trim` and `boomsim modes` on the free-air and latched scenarios, and bad
// input exits 2.
#include <gtest/gtest.h>

#include "support/test_support.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

namespace aar::test {
namespace {

TEST(BoomsimTrim, PrintsAConvergedTrim) {
  const auto r = run_boomsim("trim " + source_path("scenarios/free_air_trim.yaml").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("trim converged"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("throttle"), std::string::npos);
  EXPECT_NE(r.output.find("residual angular"), std::string::npos);
}

TEST(BoomsimModes, PrintsTheNamedModes) {
  const auto r = run_boomsim("modes " + source_path("scenarios/free_air_trim.yaml").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* m : {"short period", "phugoid", "roll", "spiral", "Dutch roll"}) {
    EXPECT_NE(r.output.find(m), std::string::npos) << m << "\n" << r.output;
  }
}

TEST(BoomsimModes, FreeAirScenarioReportsTheFreeAirSystem) {
  const auto r =
      run_boomsim("modes --json " + source_path("scenarios/free_air_trim.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["system"], "free_air");
  EXPECT_EQ(j["modes"][0]["name"], "short period");
}

// A latched start reports the latched system, each mode with its sensitivity to the boom's nine
// tuning parameters, the ramp's three at 0 with the reason.
TEST(BoomsimModes, LatchedScenarioReportsTheLatchedModesAndTheirSensitivities) {
  const auto r = run_boomsim("modes " + source_path("scenarios/latched_hold.yaml").string() +
                             " --json --sensitivity");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["system"], "latched");
  EXPECT_EQ(j["boom_model"], "analytical");
  EXPECT_EQ(j["state_names"][9], "p_TB_cg_x_m");
  std::set<std::string> names;
  const std::vector<std::string> params = {"K_rtheta", "B_rtheta",  "K_rpsi",    "B_rpsi", "K_x",
                                           "B_x",      "F_rmpinit", "M_rmpinit", "t_rmp"};
  for (const auto& m : j["modes"]) {
    names.insert(m["name"].get<std::string>());
    ASSERT_EQ(m["sensitivity"].size(), params.size()) << m["name"];
    for (std::size_t k = 0; k < params.size(); ++k) {
      EXPECT_EQ(m["sensitivity"][k]["parameter"], params[k]);
      if (k >= 6) {
        EXPECT_EQ(m["sensitivity"][k]["wn_pct_per_pct"].get<double>(), 0.0) << params[k];
      }
    }
    EXPECT_FALSE(m["dominant"].empty()) << m["name"];
  }
  for (const char* want : {"surge", "engine spool"}) {
    EXPECT_TRUE(names.count(want)) << want << "\n" << r.output;
  }
  const auto& surge = *std::find_if(j["modes"].begin(), j["modes"].end(),
                                    [](const auto& m) { return m["name"] == "surge"; });
  EXPECT_EQ(surge["dominant"][0]["coordinate"], "surge");
  EXPECT_GT(surge["sensitivity"][4]["wn_pct_per_pct"].get<double>(), 0.3);  // K_x stiffens it
  for (std::size_t k = 6; k < 9; ++k) {
    EXPECT_NE(j["sensitivity"]["parameters"][k]["note"].get<std::string>().find("ramp"),
              std::string::npos);
  }
}

TEST(BoomsimModes, SensitivityWithoutABoomExitsWithStatus2AndTheLocation) {
  const auto r =
      run_boomsim("modes --sensitivity " + source_path("scenarios/free_air_trim.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("free_air_trim.yaml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("boom: found no boom: section"), std::string::npos) << r.output;
}

TEST(BoomsimTrim, BadScenarioExitsWithStatus2AndTheLocation) {
  TempDir d;
  write_file(d / "s.yaml",
             "simulation: {duration_s: 1}\nownship:\n  aircraft: assets/aircraft/e7a.yaml\n"
             "  mass_kg: -1\n");
  const auto r = run_boomsim("trim " + (d / "s.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("s.yaml:4:12: ownship.mass_kg: found -1, expected a number > 0"),
            std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace aar::test
