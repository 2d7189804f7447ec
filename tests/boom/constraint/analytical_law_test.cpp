// The one place where the analytical and the constraint sign conventions meet
// (boom/include/aar/boom/constraint/analytical_law.hpp): for the same physical boom pose both
// give the same theta, psi, x and rates; the analytical law on the constraint coordinates gives
// the nozzle force J^-T tau of the analytical model; the paper form differs from it by cos(psi).
#include "aar/boom/constraint/analytical_law.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "aar/boom/constraint/constraint_geometry.hpp"
#include "aar/boom/model/boom_pose.hpp"

namespace aar::boom {
namespace {

// Pure kinematics in double precision: rounding only (a few 1e-16 relative, times a few
// operations); a wrong sign or axis gives errors of the size of the angles (1e-2).
constexpr double kExact = 1e-12;
// Central differences with step 1e-6 s of a smooth pose: truncation O(h^2) ~ 1e-12, rounding
// ~1e-16 / 1e-6 = 1e-10 relative.
constexpr double kFiniteDifference = 1e-8;

JointState pose() {
  JointState s;
  s.theta_rad = 0.08;
  s.psi_rad = -0.11;
  s.x_m = 3.2;
  s.theta_dot_radps = 0.03;
  s.psi_dot_radps = -0.05;
  s.x_dot_mps = 0.4;
  return s;
}

JointState advanced(const JointState& s, double t) {
  JointState a = s;
  a.theta_rad += t * s.theta_dot_radps;
  a.psi_rad += t * s.psi_dot_radps;
  a.x_m += t * s.x_dot_mps;
  return a;
}

TEST(AnalyticalLaw, SamePhysicalPoseGivesTheSameCoordinatesAndRatesAtZeroAzimuth) {
  const BoomGeometry g;  // pivot (-24.5, 0, 0), 30 deg, azimuth 0, L_full 17 m
  const JointState s = pose();
  // The physical nozzle by hand from the docs: elevation e = 30 deg + theta below the TB x-y
  // plane, azimuth a = psi to the right, length 17 - x: p = pivot + L (-cos e cos a, sin a,
  // sin e cos a).
  const double e = 30.0 * kDeg + s.theta_rad, a = s.psi_rad, L = 17.0 - s.x_m;
  const Vec3 p_hand =
      g.p_TB_pivot_m + L * Vec3(-std::cos(e) * std::cos(a), std::sin(a), std::sin(e) * std::cos(a));
  EXPECT_LT((p_TB_nozzle(constraint_geometry_of(g), s.q()) - p_hand).norm(), kExact);
  const BoomCoordinates q = analytical_coordinates(g, s);
  EXPECT_LT((g.p_TB_pivot_m + R_TB_TP(g) * q.p_TP_nozzle_m - p_hand).norm(), kExact);
  // Both conventions: theta > 0 nozzle down, psi > 0 nozzle right, x > 0 pushed in; the same
  // numbers when the nominal azimuth is zero.
  EXPECT_NEAR(q.theta_rad, s.theta_rad, kExact);
  EXPECT_NEAR(q.psi_rad, s.psi_rad, kExact);
  EXPECT_NEAR(q.x_m, s.x_m, kExact);
  EXPECT_NEAR(q.theta_dot_radps, s.theta_dot_radps, kExact);
  EXPECT_NEAR(q.psi_dot_radps, s.psi_dot_radps, kExact);
  EXPECT_NEAR(q.x_dot_mps, s.x_dot_mps, kExact);
  // The analytical model's elevation and azimuth (its envelope) are those of the pivot-to-nozzle
  // vector itself: the angle below the TB x-y plane, asin(z / L), and the heading of its horizontal
  // projection, atan2(y, -x) (not the gimbal angles e, a when psi != 0).
  const Vec3 r = p_hand - g.p_TB_pivot_m;
  EXPECT_NEAR(q.elevation_rad, std::asin(r.z() / L), kExact);
  EXPECT_NEAR(q.azimuth_rad, std::atan2(r.y(), -r.x()), kExact);
  EXPECT_NEAR(q.length_m, L, kExact);
}

TEST(AnalyticalLaw, RatesAreTheTimeDerivativesOfTheMappedCoordinatesAtAnyAzimuth) {
  BoomGeometry g;
  g.nominal_azimuth_rad = 12.0 * kDeg;  // the two conventions' pitch axes now differ
  const JointState s = pose();
  const BoomCoordinates q = analytical_coordinates(g, s);
  const double h = 1e-6;
  const BoomCoordinates qp = analytical_coordinates(g, advanced(s, h));
  const BoomCoordinates qm = analytical_coordinates(g, advanced(s, -h));
  EXPECT_NEAR(q.theta_dot_radps, (qp.theta_rad - qm.theta_rad) / (2 * h), kFiniteDifference);
  EXPECT_NEAR(q.psi_dot_radps, (qp.psi_rad - qm.psi_rad) / (2 * h), kFiniteDifference);
  EXPECT_NEAR(q.x_dot_mps, (qp.x_m - qm.x_m) / (2 * h), kFiniteDifference);
  // At a nonzero nominal azimuth the analytical theta is not the constraint theta (a mapping that
  // copied the numbers would pass the zero-azimuth test only).
  EXPECT_GT(std::abs(q.psi_rad - s.psi_rad) + std::abs(q.theta_rad - s.theta_rad), 1e-4);
  // And back: the round trip returns the constraint coordinates and rates.
  const JointState b = constraint_joint_state(g, q);
  EXPECT_NEAR(b.theta_rad, s.theta_rad, kExact);
  EXPECT_NEAR(b.psi_rad, s.psi_rad, kExact);
  EXPECT_NEAR(b.x_m, s.x_m, kExact);
  EXPECT_NEAR(b.theta_dot_radps, s.theta_dot_radps, kExact);
  EXPECT_NEAR(b.psi_dot_radps, s.psi_dot_radps, kExact);
  EXPECT_NEAR(b.x_dot_mps, s.x_dot_mps, kExact);
}

TEST(AnalyticalLaw, JointLoadsAreThePapersSpringDampersAtZeroAzimuth) {
  BoomParams p;
  p.tuning.K_rtheta_Nm_per_rad = 3e5;
  p.tuning.K_rpsi_Nm_per_rad = 2e5;
  const JointState s = pose();
  const double ramp = 0.6;
  const JointLoads l = analytical_joint_loads(p, s, ramp);
  // tau = -F_rmp (K q + B q_dot), by hand from the nine parameters (coordinates coincide).
  const double tol = 1e-9 * 1e5;  // rounding of forces of order 1e5 through J and J^-T
  EXPECT_NEAR(l.tau_theta_Nm, -ramp * (3e5 * 0.08 + 2e6 * 0.03), tol);
  EXPECT_NEAR(l.tau_psi_Nm, -ramp * (2e5 * -0.11 + 2e6 * -0.05), tol);
  EXPECT_NEAR(l.F_x_N, -ramp * (2e3 * 3.2 + 1.5e4 * 0.4), tol);
}

TEST(AnalyticalLaw, MasslessBoomPassesTheAnalyticalExactForceAtAnyAzimuth) {
  BoomParams p;
  p.tuning.K_rtheta_Nm_per_rad = 3e5;
  p.tuning.K_rpsi_Nm_per_rad = 2e5;
  p.geometry.nominal_azimuth_rad = -9.0 * kDeg;
  const JointState s = pose();
  const JointLoads l = analytical_joint_loads(p, s, 1.0);
  const Vec3 F_massless = massless_tip_force_TB(constraint_geometry_of(p.geometry), s.q(), l);
  const Vec3 F_analytical =
      analytical_exact_tip_force_TB(p, analytical_coordinates(p.geometry, s), 1.0);
  EXPECT_LT((F_massless - F_analytical).norm(), 1e-9 * F_analytical.norm());
  // Power is convention-free: tau_c . q_dot_c = tau_a . q_dot_a.
  const BoomCoordinates q = analytical_coordinates(p.geometry, s);
  const GeneralisedForces ga = generalised_forces(p, q);
  const double P_a = ga.tau_theta_Nm * q.theta_dot_radps + ga.tau_psi_Nm * q.psi_dot_radps +
                     ga.F_x_N * q.x_dot_mps;
  EXPECT_NEAR(l.vec().dot(s.q_dot()), P_a, 1e-9 * std::abs(P_a));
}

TEST(AnalyticalLaw, PaperFormDiffersFromTheExactByCosPsiInThePitchForce) {
  // Paper: F_TRz = tau_theta / d_b; exact: tau_theta / (d_b cos psi); the other components agree.
  // So |F_exact - F_paper| = |tau_theta| / L (1 / cos psi - 1), in any axes.
  BoomParams p;
  p.tuning.K_rtheta_Nm_per_rad = 3e5;
  const JointState s = pose();
  const ShadowLoads sh = shadow_loads(p, s, Mat3::Identity(), dcm_2(0.05), 1.0, 1.0);
  const double L = 17.0 - s.x_m;
  const double tau = -(3e5 * 0.08 + 2e6 * 0.03);
  const double expected = std::abs(tau) / L * (1.0 / std::cos(s.psi_rad) - 1.0);
  EXPECT_GT(expected, 30.0);  // 8.4e4 N m / 13.8 m * 6.1e-3 = 37 N: a visible effect
  EXPECT_NEAR((sh.F_OB_exact_N - sh.F_OB_paper_N).norm(), expected, 1e-9 * 1e5);
  // The exact moment is r x F about the CG.
  EXPECT_LT((sh.M_OB_exact_Nm - p.geometry.p_OB_uarrsi_m.cross(sh.F_OB_exact_N)).norm(), 1e-6);
}

// The plugin runs the overloads taking the geometry's rotations every substep; the tests above
// check the geometry-only ones. They must agree bit for bit, at an azimuth and theta_B where the
// rotations matter.
TEST(AnalyticalLaw, RotationOverloadsGiveBitForBitTheSameNumbers) {
  BoomParams p;
  p.tuning.K_rtheta_Nm_per_rad = 3e5;
  p.tuning.K_rpsi_Nm_per_rad = 2e5;
  p.tuning.K_x_N_per_m = 4e4;
  p.geometry.nominal_azimuth_rad = -9.0 * kDeg;
  p.geometry.theta_B_rad = -27.0 * kDeg;
  p.options.moment_model = MomentModel::kPaper;
  const GeometryRotations rot = geometry_rotations(p.geometry);
  const JointState s = pose();
  const BoomCoordinates q = analytical_coordinates(p.geometry, s);
  const BoomCoordinates q_rot = analytical_coordinates(p.geometry, rot, s);
  EXPECT_EQ(q.theta_rad, q_rot.theta_rad);
  EXPECT_EQ(q.psi_dot_radps, q_rot.psi_dot_radps);
  EXPECT_EQ(q.azimuth_rad, q_rot.azimuth_rad);
  const Vec3 F = analytical_exact_tip_force_TB(p, q, 0.7);
  ASSERT_GT(F.norm(), 1e3);
  EXPECT_EQ(F, analytical_exact_tip_force_TB(p, rot, q_rot, 0.7));
  Vec3 F_out;
  const JointLoads l = analytical_joint_loads(p, rot, s, q_rot, 0.7, &F_out);
  EXPECT_EQ(l.vec(), analytical_joint_loads(p, s, 0.7).vec());
  EXPECT_EQ(F_out, F);
  const Mat3 R_W_OB = dcm_2(0.05).transpose();
  const ShadowLoads a = shadow_loads(p, s, Mat3::Identity(), R_W_OB, 0.7, 0.6);
  const ShadowLoads b = shadow_loads(p, rot, q_rot, F, Mat3::Identity(), R_W_OB, 0.7, 0.6);
  EXPECT_EQ(a.F_OB_paper_N, b.F_OB_paper_N);
  EXPECT_EQ(a.M_OB_paper_Nm, b.M_OB_paper_Nm);
  EXPECT_EQ(a.F_OB_exact_N, b.F_OB_exact_N);
  EXPECT_EQ(a.M_OB_exact_Nm, b.M_OB_exact_Nm);
}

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

// The law from the kept Jacobian gives the loads of the overload that works it out from the state.
TEST(AnalyticalLaw, LawFromThePosesJacobianIsTheLawFromTheState) {
  BoomParams p;
  p.geometry = turned_geometry();
  p.tuning.K_rtheta_Nm_per_rad = 3e5;
  p.tuning.K_rpsi_Nm_per_rad = 2e5;
  p.tuning.K_x_N_per_m = 4e4;
  const GeometryRotations rot = geometry_rotations(p.geometry);
  for (const JointState& s : {state(0.08, -0.11, 3.2), state(-0.02, 0.07, 1.0)}) {
    const AnalyticalPose pose = analytical_pose(p.geometry, rot, s);
    Vec3 F_kept, F_state;
    const JointLoads kept = analytical_joint_loads(p, rot, pose.q_a, pose.J_TB, 0.7, &F_kept);
    const JointLoads from_state = analytical_joint_loads(p, rot, s, pose.q_a, 0.7, &F_state);
    ASSERT_GT(kept.vec().norm(), 1e3);
    EXPECT_EQ(kept.vec(), from_state.vec());
    EXPECT_EQ(kept.vec(), analytical_joint_loads(p, s, 0.7).vec());
    EXPECT_EQ(F_kept, F_state);
  }
  // A Jacobian of another state gives other loads (the pose's must be the state's own).
  const JointState s = state(0.08, -0.11, 3.2);
  const AnalyticalPose pose = analytical_pose(p.geometry, rot, s);
  const Mat3 J_other = analytical_pose(p.geometry, rot, state(-0.02, 0.07, 1.0)).J_TB;
  EXPECT_NE(analytical_joint_loads(p, rot, pose.q_a, J_other, 0.7).vec(),
            analytical_joint_loads(p, rot, pose.q_a, pose.J_TB, 0.7).vec());
}

// The boom's three body frames are one frame up to a half turn: the analytical model's TR and the
// mesh's BB both have x from the nozzle to the pivot (BB = TR), and the constraint boom's BM has x
// from the pivot to the nozzle, BM = BB turned by pi about z. Checked for the same physical pose
// in both coordinate conventions, at zero and at a non-zero nominal azimuth.
TEST(BoomFrames, TrIsBbAndBmIsBbTurnedHalfAboutZ) {
  const Mat3 Rz_pi = Eigen::AngleAxisd(kPi, Vec3::UnitZ()).toRotationMatrix();
  for (const double azimuth0 : {0.0, -9.0 * kDeg}) {
    BoomGeometry g;
    g.nominal_azimuth_rad = azimuth0;
    const ConstraintBoomGeometry c = constraint_geometry_of(g);
    for (const auto& [theta, psi] : {std::pair{0.08, -0.11}, std::pair{-0.2, 0.3}}) {
      JointState s = pose();
      s.theta_rad = theta;
      s.psi_rad = psi;
      const BoomCoordinates q = analytical_coordinates(g, s);
      const Mat3 R_TB_TR = R_TB_TP(g) * q.R_TP_TR;
      const Mat3 R_TB_BB_ = R_TB_BB_from_boom_coordinates(
          g.nominal_elevation_rad, g.nominal_azimuth_rad, q.theta_rad, q.psi_rad);
      EXPECT_LT((R_TB_TR - R_TB_BB_).norm(), kExact) << azimuth0 << " " << theta;
      // The constraint boom's angles are the gimbal's own: elevation e0 + theta, azimuth a0 + psi.
      const Mat3 R_TB_BB_gimbal =
          R_TB_BB(g.nominal_elevation_rad + s.theta_rad, g.nominal_azimuth_rad + s.psi_rad);
      EXPECT_LT((R_TB_BM(c, s.theta_rad, s.psi_rad) - R_TB_BB_gimbal * Rz_pi).norm(), kExact)
          << azimuth0 << " " << theta;
      // The same physical boom: the nozzle on BB's -x, L from the pivot, either way.
      const double L = q.length_m;
      EXPECT_LT((R_TB_BB_ * Vec3(-L, 0, 0) - R_TB_BB_gimbal * Vec3(-L, 0, 0)).norm(), 1e-9);
    }
  }
}

}  // namespace
}  // namespace aar::boom
