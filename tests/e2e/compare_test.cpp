// End-to-end: boomsim compare runs the analytical and the constraint boom on the same scenario and
// reports their differences axis by axis.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <vector>

#include "support/test_support.hpp"

namespace aar::test {
namespace {

namespace fs = std::filesystem;

TEST(Compare, AnalyticalAgainstConstraintOnALatchedHold) {
  TempDir tmp;
  const auto r = run_boomsim("compare " + source_path("scenarios/latched_hold.yaml").string() +
                             " --set simulation.duration_s=20 --out " + (tmp / "cmp").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(read_file(tmp / "cmp" / "compare.json"));
  EXPECT_EQ(j["models"], nlohmann::json({"analytical", "constraint"}));
  for (const char* k :
       {"force_rel_rms", "moment_rel_rms", "force_abs_max_N", "moment_abs_max_Nm"}) {
    ASSERT_TRUE(j.contains(k)) << k;
    for (const char* axis : {"x", "y", "z"}) {
      EXPECT_TRUE(j[k].contains(axis)) << k << "." << axis;
    }
  }
  // The loads that matter when latched (surge and heave): the joint force matches the analytical
  // model on the same state to the boom's physical inertia, ~1e-6 per kg of boom (800 kg here).
  EXPECT_LT(j["force_rel_rms"]["x"].get<double>(), 2e-6 * 800);
  EXPECT_LT(j["force_rel_rms"]["z"].get<double>(), 2e-6 * 800);
  // Every axis is relative to the whole load's RMS magnitude, so the axes the load has next to
  // nothing on (force y, moments x and z: rounding, ~1e-12) report next to nothing too.
  EXPECT_GT(j["force_ref_rms_N"].get<double>(), 1000.0);
  EXPECT_GT(j["moment_ref_rms_Nm"].get<double>(), 1000.0);
  for (const char* axis : {"x", "y", "z"}) {
    EXPECT_LT(j["force_rel_rms"][axis].get<double>(), 2e-6 * 800) << axis;
    EXPECT_LT(j["moment_rel_rms"][axis].get<double>(), 2e-6 * 800) << axis;
  }
  EXPECT_LT(j["uarrsi_drift_max_m"].get<double>(), 1e-5);
  // The two trajectories stay together (the boom's inertia is all that differs).
  EXPECT_LT(j["trajectory_divergence_max_m"].get<double>(), 0.01);
  EXPECT_TRUE(fs::exists(tmp / "cmp" / "analytical" / "timeseries.csv"));
  EXPECT_TRUE(fs::exists(tmp / "cmp" / "constraint" / "timeseries.csv"));
}

// A boom turned to the side (nominal azimuth -6 deg): the constraint boom's gimbal pitches about
// the turned boom's own lateral axis, as the analytical boom's does, and the two agree as they do
// straight aft, now with a lateral load on the receiver.
TEST(Compare, BothModelsAgreeOnABoomTurnedToTheSide) {
  TempDir tmp;
  const auto r =
      run_boomsim("compare " + source_path("scenarios/latched_hold.yaml").string() +
                  " --set simulation.duration_s=20 --set boom.geometry.nominal_azimuth_deg=-6"
                  " --quiet --out " +
                  (tmp / "cmp").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(read_file(tmp / "cmp" / "compare.json"));
  for (const char* axis : {"x", "y", "z"}) {
    EXPECT_LT(j["force_rel_rms"][axis].get<double>(), 1e-3) << axis;
  }
  EXPECT_LT(j["uarrsi_drift_max_m"].get<double>(), 1e-5);
  EXPECT_LT(j["trajectory_divergence_max_m"].get<double>(), 0.01);
  // Not vacuous: the turned boom pushes the receiver sideways by hundreds of newtons.
  const CsvColumns c =
      parse_timeseries_csv(read_file(tmp / "cmp" / "analytical" / "timeseries.csv"));
  const std::vector<double>& F_y = c.columns.at("F_OB_boom_y_N");
  ASSERT_FALSE(F_y.empty());
  double sum2 = 0.0;
  for (double f : F_y) sum2 += f * f;
  EXPECT_GT(std::sqrt(sum2 / static_cast<double>(F_y.size())), 200.0);
}

}  // namespace
}  // namespace aar::test
