// The boom plugin's memo of analytical_coordinates (aar/boom/constraint/coordinates_memo.hpp): it
// returns, for every state asked for, what analytical_coordinates and nozzle_jacobian_TB give for
// that state's bits, evaluates each of the last two states once, and the law's loads from the kept
// Jacobian are those worked out from the state.
#include "aar/boom/constraint/coordinates_memo.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace aar::boom {
namespace {

JointState state(double theta, double psi, double x) {
  JointState s;
  s.theta_rad = theta;
  s.psi_rad = psi;
  s.x_m = x;
  s.theta_dot_radps = 0.03;
  s.psi_dot_radps = -0.05;
  s.x_dot_mps = 0.4;
  return s;
}

BoomGeometry turned_geometry() {
  BoomGeometry g;
  g.nominal_azimuth_rad = -9.0 * kDeg;  // the two conventions differ: the mapping is not trivial
  g.theta_B_rad = -27.0 * kDeg;
  return g;
}

bool same_bits(const BoomCoordinates& a, const BoomCoordinates& b) {
  const double x[] = {a.theta_rad, a.psi_rad,  a.x_m,           a.theta_dot_radps, a.psi_dot_radps,
                      a.x_dot_mps, a.length_m, a.elevation_rad, a.azimuth_rad};
  const double y[] = {b.theta_rad, b.psi_rad,  b.x_m,           b.theta_dot_radps, b.psi_dot_radps,
                      b.x_dot_mps, b.length_m, b.elevation_rad, b.azimuth_rad};
  return std::memcmp(x, y, sizeof x) == 0 && a.p_TP_nozzle_m == b.p_TP_nozzle_m &&
         a.v_TP_nozzle_mps == b.v_TP_nozzle_mps && a.R_TP_TR == b.R_TP_TR;
}

TEST(CoordinatesMemo, EveryAnswerIsThatOfTheStateAskedFor) {
  const BoomGeometry g = turned_geometry();
  const GeometryRotations rot = geometry_rotations(g);
  const ConstraintBoomGeometry c = constraint_geometry_of(g);
  const JointState a = state(0.08, -0.11, 3.2);
  JointState b = a;
  b.x_dot_mps = std::nextafter(a.x_dot_mps, 1.0);  // one ulp in one rate: another state
  JointState zero = state(0.0, 0.0, 2.5);
  JointState minus_zero = zero;
  minus_zero.psi_rad = -0.0;  // the same number, other bits: a miss, not a hit
  const JointState d = state(-0.02, 0.07, 1.0);
  // The plugin's pattern (start, start, end, then the end is the next start) and a few others.
  const std::vector<JointState> asked = {a, a, b, b, b, a, zero, minus_zero, zero, d, a, d};
  const std::vector<long> evaluations = {1, 1, 2, 2, 2, 2, 3, 4, 4, 5, 6, 6};
  CoordinatesMemo memo;
  for (std::size_t i = 0; i < asked.size(); ++i) {
    const AnalyticalPose& got = memo(g, rot, asked[i]);
    EXPECT_TRUE(same_bits(got.q_a, analytical_coordinates(g, rot, asked[i]))) << i;
    EXPECT_EQ(got.J_TB, nozzle_jacobian_TB(c, asked[i].q())) << i;
    EXPECT_EQ(memo.evaluations(), evaluations[i]) << i;
  }
  // A memo keyed on the coordinates only would give a's rates for a state that differs from a in
  // its rates alone. (Not with b: whether one ulp in a rate survives the rotation to the analytical
  // rates depends on rounding, and with -march=x86-64-v3 it does not.)
  JointState faster = a;
  faster.x_dot_mps = a.x_dot_mps + 0.25;
  EXPECT_NE(memo(g, rot, a).q_a.x_dot_mps, memo(g, rot, faster).q_a.x_dot_mps);
  memo.clear();
  const long before = memo.evaluations();
  memo(g, rot, a);
  EXPECT_EQ(memo.evaluations(), before + 1);  // cleared: evaluated again
}

// The law from the kept Jacobian gives the loads of the overload that works it out from the state.
TEST(CoordinatesMemo, LawFromTheKeptJacobianIsTheLawFromTheState) {
  BoomParams p;
  p.geometry = turned_geometry();
  p.tuning.K_rtheta_Nm_per_rad = 3e5;
  p.tuning.K_rpsi_Nm_per_rad = 2e5;
  p.tuning.K_x_N_per_m = 4e4;
  const GeometryRotations rot = geometry_rotations(p.geometry);
  CoordinatesMemo memo;
  for (const JointState& s : {state(0.08, -0.11, 3.2), state(-0.02, 0.07, 1.0)}) {
    const AnalyticalPose& pose = memo(p.geometry, rot, s);
    Vec3 F_kept, F_state;
    const JointLoads kept = analytical_joint_loads(p, rot, pose.q_a, pose.J_TB, 0.7, &F_kept);
    const JointLoads from_state = analytical_joint_loads(p, rot, s, pose.q_a, 0.7, &F_state);
    ASSERT_GT(kept.vec().norm(), 1e3);
    EXPECT_EQ(kept.vec(), from_state.vec());
    EXPECT_EQ(kept.vec(), analytical_joint_loads(p, s, 0.7).vec());
    EXPECT_EQ(F_kept, F_state);
  }
  // A Jacobian of another state gives other loads (the one kept must be the state's own).
  const JointState s = state(0.08, -0.11, 3.2);
  const AnalyticalPose pose = memo(p.geometry, rot, s);
  const Mat3 J_other = memo(p.geometry, rot, state(-0.02, 0.07, 1.0)).J_TB;
  EXPECT_NE(analytical_joint_loads(p, rot, pose.q_a, J_other, 0.7).vec(),
            analytical_joint_loads(p, rot, pose.q_a, pose.J_TB, 0.7).vec());
}

}  // namespace
}  // namespace aar::boom
