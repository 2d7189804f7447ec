// End-to-end: `boomsim trim` on a scenario with a tanker and its wake prints the free-air trim and
// the trim at the contact position side by side, with the changes in the direction the downwash
// implies (more pitch attitude, throttle and thrust), and refuses a bad tanker section with its
// location.
#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>
#include <string>

#include "support/test_support.hpp"

namespace aar::test {
namespace {

// The three numbers (free air, in wake, difference) of the report row starting with `label`.
bool row_values(const std::string& out, const std::string& label, double v[3]) {
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    const auto k = line.find(label);
    if (k == std::string::npos || line.find_first_not_of(' ') != k) {
      continue;
    }
    std::istringstream f(line.substr(k + label.size()));
    std::string unit;
    return static_cast<bool>(f >> unit >> v[0] >> v[1] >> v[2]);
  }
  return false;
}

TEST(BoomsimTrimWake, PrintsFreeAirAndContactTrimsWithTheirDifferences) {
  const auto r = run_boomsim("trim " + source_path("scenarios/wake_trim.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("free air"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("in wake"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;  // tanker in formation
  double theta[3], throttle[3], thrust[3], alpha[3], stab[3];
  ASSERT_TRUE(row_values(r.output, "theta (alpha to path)", theta)) << r.output;
  ASSERT_TRUE(row_values(r.output, "throttle", throttle)) << r.output;
  ASSERT_TRUE(row_values(r.output, "thrust (total)", thrust)) << r.output;
  ASSERT_TRUE(row_values(r.output, "alpha (to the air)", alpha)) << r.output;
  ASSERT_TRUE(row_values(r.output, "stabiliser", stab)) << r.output;
  // Free air: the trim of docs/references.md §6 (alpha about 2.8 deg, this model 3.1; thrust about
  // 2 x 21 kN).
  EXPECT_NEAR(alpha[0], 2.8, 0.4);
  EXPECT_NEAR(thrust[0], 42000, 5000);
  // The difference column is in wake minus free air (to the printed precision).
  EXPECT_NEAR(theta[2], theta[1] - theta[0], 2e-4);
  EXPECT_NEAR(thrust[2], thrust[1] - thrust[0], 0.2);
  // Direction and size: ~4 m/s downwash on 208 m/s tilts the relative wind by ~1.1 deg, so the
  // attitude rises by about that and the thrust by about W sin(1.1 deg) = 637 kN x 0.019 = 12 kN.
  EXPECT_GT(theta[2], 0.8);
  EXPECT_LT(theta[2], 1.4);
  EXPECT_GT(throttle[2], 0.0);
  EXPECT_GT(thrust[2], 0.75 * 12200);
  EXPECT_LT(thrust[2], 1.25 * 12200);
}

TEST(BoomsimTrimWake, BadTankerSectionExitsWithStatus2AndTheLocation) {
  TempDir d;
  write_file(d / "s.yaml",
             "simulation: {duration_s: 1}\n"
             "ownship:\n  aircraft: assets/aircraft/e7a.yaml\n  mass_kg: 65000\n"
             "  altitude_ft: 25000\n  speed_kcas: 280\n  heading_deg: 0\n"
             "tanker:\n  path: straight\n  speed_kcas: 280\n  altitude_ft: 25000\n"
             "  heading_deg: 0\n  mass_kg: 190000\n  wake:\n    table: nowhere.wake\n");
  const auto r = run_boomsim("trim " + (d / "s.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("s.yaml:15:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("tanker.wake.table"), std::string::npos) << r.output;
}

TEST(BoomsimTrimWake, WithoutABoomThereIsNoContactPointAndTheTrimIsInFreeAirOnly) {
  TempDir d;
  write_file(d / "s.yaml",
             "simulation: {duration_s: 1}\n"
             "ownship:\n  aircraft: " +
                 source_path("assets/aircraft/e7a.yaml").string() +
                 "\n  mass_kg: 65000\n"
                 "  altitude_ft: 25000\n  speed_kcas: 280\n  heading_deg: 0\n"
                 "tanker:\n  path: straight\n  start_north_m: 100\n  speed_kcas: 280\n"
                 "  altitude_ft: 25000\n  heading_deg: 0\n  mass_kg: 190000\n  wake:\n    table: " +
                 source_path("assets/wake/kc30a_fl250_280kcas_190t.wake").string() + "\n");
  const auto r = run_boomsim("trim " + (d / "s.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("no boom: section, hence no contact point"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("in wake"), std::string::npos) << r.output;
  double theta[3];
  EXPECT_FALSE(row_values(r.output, "theta (alpha to path)", theta)) << r.output;
}

}  // namespace
}  // namespace aar::test
