// The analytical law on the constraint boom (boom/include/aar/boom/constraint/analytical_law.hpp):
// the joint state is the boom's coordinates, at the nozzle and attitude the one kinematics says;
// the law's joint loads are the paper's spring-dampers and give, through a massless boom, the
// nozzle force J^-T tau of the analytical model; the paper form differs from it by cos(psi).
#include "aar/boom/constraint/analytical_law.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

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

BoomGeometry turned_geometry() {
  BoomGeometry g;
  g.nominal_azimuth_rad = -9.0 * kDeg;  // TP's pitch axis is not the tanker's y axis
  g.theta_B_rad = -27.0 * kDeg;
  return g;
}

// The nozzle by hand: the boom at elevation e = e0 + theta in the vertical plane of the nominal
// boom, yawed by psi out of it, L = 17 - x from the pivot: L (-cos e cos psi, sin psi,
// sin e cos psi); then that plane turned about the tanker's z axis by the nominal azimuth a0, so
// that a0 > 0 puts an aft-pointing boom to the right.
Vec3 nozzle_by_hand(const BoomGeometry& g, const JointState& s) {
  const double e = g.nominal_elevation_rad + s.theta_rad, ps = s.psi_rad, L = 17.0 - s.x_m;
  const Vec3 r = L * Vec3(-std::cos(e) * std::cos(ps), std::sin(ps), std::sin(e) * std::cos(ps));
  const double a0 = g.nominal_azimuth_rad;
  return g.p_TB_pivot_m + Vec3(r.x() * std::cos(a0) + r.y() * std::sin(a0),
                               -r.x() * std::sin(a0) + r.y() * std::cos(a0), r.z());
}

TEST(AnalyticalLaw, TheJointStateIsTheBoomsCoordinatesAtAnyAzimuth) {
  for (const BoomGeometry& g : {BoomGeometry{}, turned_geometry()}) {
    const GeometryRotations rot = geometry_rotations(g);
    const JointState s = pose();
    const BoomCoordinates q = coordinates_of(g, rot, s);
    const Vec3 p_hand = nozzle_by_hand(g, s);
    EXPECT_LT((g.p_TB_pivot_m + rot.R_TB_TP * q.p_TP_nozzle_m - p_hand).norm(), kExact);
    EXPECT_LT((p_TB_nozzle(g, s.theta_rad, s.psi_rad, s.x_m) - p_hand).norm(), kExact);
    // The same numbers, and the inverse map returns them.
    EXPECT_EQ(q.theta_rad, s.theta_rad);
    EXPECT_EQ(q.psi_dot_radps, s.psi_dot_radps);
    const BoomCoordinates back =
        coordinates_from_nozzle(g, rot, q.p_TP_nozzle_m, q.v_TP_nozzle_mps);
    EXPECT_NEAR(back.theta_rad, s.theta_rad, kExact);
    EXPECT_NEAR(back.psi_rad, s.psi_rad, kExact);
    EXPECT_NEAR(back.x_m, s.x_m, kExact);
    EXPECT_NEAR(back.theta_dot_radps, s.theta_dot_radps, kExact);
    EXPECT_NEAR(back.psi_dot_radps, s.psi_dot_radps, kExact);
    EXPECT_NEAR(back.x_dot_mps, s.x_dot_mps, kExact);
    // The nozzle's velocity is the time derivative of its position along the rates.
    const double h = 1e-6;
    const Vec3 v_fd =
        (nozzle_by_hand(g, advanced(s, h)) - nozzle_by_hand(g, advanced(s, -h))) / (2 * h);
    EXPECT_LT((rot.R_TB_TP * q.v_TP_nozzle_mps - v_fd).norm(), kFiniteDifference);
    // The envelope's elevation and azimuth are those of the pivot-to-nozzle vector itself: the
    // angle below the TB x-y plane, asin(z / L), and the heading of its horizontal projection,
    // atan2(y, -x) (not the gimbal angles when psi != 0).
    const Vec3 r = p_hand - g.p_TB_pivot_m;
    const double L = 17.0 - s.x_m;
    EXPECT_NEAR(q.elevation_rad, std::asin(r.z() / L), kExact);
    EXPECT_NEAR(q.azimuth_rad, std::atan2(r.y(), -r.x()), kExact);
    EXPECT_NEAR(q.length_m, L, kExact);
  }
}

TEST(AnalyticalLaw, JointLoadsAreThePapersSpringDampers) {
  BoomParams p;
  p.geometry = turned_geometry();
  p.tuning.K_rtheta_Nm_per_rad = 3e5;
  p.tuning.K_rpsi_Nm_per_rad = 2e5;
  const GeometryRotations rot = geometry_rotations(p.geometry);
  const JointState s = pose();
  const double ramp = 0.6;
  Vec3 F_TB;
  const JointLoads l =
      analytical_joint_loads(p, rot, coordinates_of(p.geometry, rot, s), ramp, &F_TB);
  // tau = -F_rmp (K q + B q_dot), by hand from the nine parameters.
  const double tol = 1e-12 * 1e5;
  EXPECT_NEAR(l.tau_theta_Nm, -ramp * (3e5 * 0.08 + 2e6 * 0.03), tol);
  EXPECT_NEAR(l.tau_psi_Nm, -ramp * (2e5 * -0.11 + 2e6 * -0.05), tol);
  EXPECT_NEAR(l.F_x_N, -ramp * (2e3 * 3.2 + 1.5e4 * 0.4), tol);
  EXPECT_EQ(F_TB, analytical_exact_tip_force_TB(p, coordinates_of(p.geometry, rot, s), ramp));
}

TEST(AnalyticalLaw, MasslessBoomPassesTheAnalyticalExactForceAtAnyAzimuth) {
  BoomParams p;
  p.tuning.K_rtheta_Nm_per_rad = 3e5;
  p.tuning.K_rpsi_Nm_per_rad = 2e5;
  p.geometry = turned_geometry();
  const GeometryRotations rot = geometry_rotations(p.geometry);
  const JointState s = pose();
  const BoomCoordinates q = coordinates_of(p.geometry, rot, s);
  const JointLoads l = analytical_joint_loads(p, rot, q, 1.0);
  const Vec3 F_massless = massless_tip_force_TB(p.geometry, s.q(), l);
  const Vec3 F_analytical = analytical_exact_tip_force_TB(p, q, 1.0);
  ASSERT_GT(F_analytical.norm(), 1e3);
  EXPECT_LT((F_massless - F_analytical).norm(), 1e-9 * F_analytical.norm());
  // The force does the law's work on the nozzle's motion: F . v = tau . q_dot.
  EXPECT_NEAR(F_analytical.dot(rot.R_TB_TP * q.v_TP_nozzle_mps), l.vec().dot(s.q_dot()),
              1e-9 * F_analytical.norm());
}

TEST(AnalyticalLaw, PaperFormDiffersFromTheExactByCosPsiInThePitchForce) {
  // Paper: F_TRz = tau_theta / d_b; exact: tau_theta / (d_b cos psi); the other components agree.
  // So |F_exact - F_paper| = |tau_theta| / L (1 / cos psi - 1), in any axes.
  BoomParams p;
  p.tuning.K_rtheta_Nm_per_rad = 3e5;
  const JointState s = pose();
  const GeometryRotations rot = geometry_rotations(p.geometry);
  const BoomCoordinates q = coordinates_of(p.geometry, rot, s);
  const ShadowLoads sh = shadow_loads(p, rot, q, analytical_exact_tip_force_TB(p, rot, q, 1.0),
                                      Mat3::Identity(), dcm_2(0.05), 1.0, 1.0);
  const double L = 17.0 - s.x_m;
  const double tau = -(3e5 * 0.08 + 2e6 * 0.03);
  const double expected = std::abs(tau) / L * (1.0 / std::cos(s.psi_rad) - 1.0);
  EXPECT_GT(expected, 30.0);  // 8.4e4 N m / 13.8 m * 6.1e-3 = 37 N: a visible effect
  EXPECT_NEAR((sh.F_OB_exact_N - sh.F_OB_paper_N).norm(), expected, 1e-9 * 1e5);
  // The exact moment is r x F about the CG.
  EXPECT_LT((sh.M_OB_exact_Nm - p.geometry.p_OB_uarrsi_m.cross(sh.F_OB_exact_N)).norm(), 1e-6);
}

// The boom's three body frames are one frame up to a half turn: the analytical model's TR and the
// mesh's BB both have x from the nozzle to the pivot (BB = TR), and the constraint boom's BM has x
// from the pivot to the nozzle, BM = BB turned by pi about z. Checked on the physical nozzle, at
// zero and at a non-zero nominal azimuth.
TEST(BoomFrames, TrIsBbAndBmIsBbTurnedHalfAboutZ) {
  const Mat3 Rz_pi = Eigen::AngleAxisd(kPi, Vec3::UnitZ()).toRotationMatrix();
  for (const BoomGeometry& g : {BoomGeometry{}, turned_geometry()}) {
    for (const auto& [theta, psi] : {std::pair{0.08, -0.11}, std::pair{-0.2, 0.3}}) {
      JointState s = pose();
      s.theta_rad = theta;
      s.psi_rad = psi;
      const BoomCoordinates q = coordinates_of(g, geometry_rotations(g), s);
      const Mat3 R_TB_BB = R_TB_TR(g, theta, psi);
      EXPECT_LT((R_TB_BB - R_TB_TP(g) * q.R_TP_TR).norm(), kExact);
      EXPECT_LT((R_TB_BM(g, theta, psi) - R_TB_BB * Rz_pi).norm(), kExact);
      // The nozzle on BB's -x and on BM's +x, L from the pivot.
      const double L = q.length_m;
      const Vec3 p_hand = nozzle_by_hand(g, s);
      EXPECT_LT((g.p_TB_pivot_m + R_TB_BB * Vec3(-L, 0, 0) - p_hand).norm(), 1e-9);
      EXPECT_LT((g.p_TB_pivot_m + R_TB_BM(g, theta, psi) * Vec3(L, 0, 0) - p_hand).norm(), 1e-9);
    }
  }
}

}  // namespace
}  // namespace aar::boom
