// The constraint boom's bodies in the boom's one kinematics (constraint_geometry.hpp) against hand
// calculations, finite differences and virtual work, at a zero and a non-zero nominal azimuth.
#include "aar/boom/constraint/constraint_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace aar::boom {
namespace {

// Rounding of trigonometry on metre-sized vectors.
constexpr double kExact = 1e-12;
// Central differences with step 1e-6: truncation ~1e-12 * 17 m, rounding ~1e-16/1e-6 * 17 m.
constexpr double kFiniteDiff = 1e-7;
constexpr double kDeg = std::numbers::pi / 180.0;

BoomGeometry straight() {
  return BoomGeometry{};  // pivot (-24.5, 0, 0), 30 deg, azimuth 0, 17 m
}
BoomGeometry turned() {
  BoomGeometry g;
  g.nominal_azimuth_rad = -9.0 * kDeg;
  g.nominal_elevation_rad = 25.0 * kDeg;
  return g;
}

Vec3 nozzle(const BoomGeometry& g, const Vec3& q) {
  return p_TB_nozzle(g, q.x(), q.y(), q.z());
}

TEST(ConstraintGeometry, NominalNozzleByHand) {
  // x = 2.5 m: d_b = 14.5 m at 30 deg below the horizontal, straight aft:
  // nozzle = (-24.5 - 14.5 cos30, 0, 14.5 sin30) = (-37.0574, 0, 7.25).
  const Vec3 p = nozzle(straight(), Vec3(0, 0, 2.5));
  EXPECT_NEAR(p.x(), -24.5 - 14.5 * std::sqrt(3.0) / 2.0, kExact);
  EXPECT_NEAR(p.y(), 0.0, kExact);
  EXPECT_NEAR(p.z(), 7.25, kExact);
  // Turned by a0 = -9 deg (to the left), 25 deg down: the nominal boom lies e0 below the tanker's
  // horizontal, in the vertical plane a0 from the tanker's x-z plane.
  const BoomGeometry g = turned();
  const Vec3 d = nozzle(g, Vec3(0, 0, 2.5)) - g.p_TB_pivot_m;
  const double e = 25 * kDeg, a = -9 * kDeg;
  EXPECT_LE(
      (d - 14.5 * Vec3(-std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e))).norm(),
      kExact);
  const BoomCoordinates c = coordinates_at(g, geometry_rotations(g), 0, 0, 2.5, 0, 0, 0);
  EXPECT_NEAR(c.elevation_rad, e, kExact);
  EXPECT_NEAR(c.azimuth_rad, a, kExact);
}

TEST(ConstraintGeometry, SignsOfTheCoordinates) {
  const BoomGeometry g = straight();
  const Vec3 p0 = nozzle(g, Vec3(0, 0, 2.5));
  // +theta lowers the nozzle (z_TB grows) and brings it forward (the boom swings under the pivot).
  const Vec3 pt = nozzle(g, Vec3(0.01, 0, 2.5));
  EXPECT_GT(pt.z(), p0.z());
  EXPECT_GT(pt.x(), p0.x());
  // +psi swings the nozzle to the tanker's right (+y_TB).
  EXPECT_GT(nozzle(g, Vec3(0, 0.01, 2.5)).y(), 0.0);
  // +x (pushed in) brings the nozzle towards the pivot by exactly dx.
  EXPECT_NEAR((nozzle(g, Vec3(0, 0, 3.5)) - g.p_TB_pivot_m).norm(), 13.5, kExact);
}

TEST(ConstraintGeometry, TheTubeFrameIsTheGimbal) {
  for (const BoomGeometry& g : {straight(), turned()}) {
    const double th = 0.2, ps = -0.3;
    const Mat3 R = R_TB_BM(g, th, ps);
    EXPECT_NEAR((R.transpose() * R - Mat3::Identity()).norm(), 0.0, kExact);
    EXPECT_NEAR(R.determinant(), 1.0, kExact);
    // x_BM is the boom axis, from the pivot to the nozzle.
    const Vec3 d = nozzle(g, Vec3(th, ps, 1.0)) - g.p_TB_pivot_m;
    EXPECT_NEAR((R.col(0) - d / d.norm()).norm(), 0.0, kExact);
    // Pitch-outer gimbal: the yaw axis (-z_BM) stays orthogonal to the pitch axis.
    EXPECT_NEAR(gimbal_residual(geometry_rotations(g), R), 0.0, kExact);
    // The pitch axis is fixed in the tanker, horizontal, and square to the nominal boom's
    // heading (-cos a0, sin a0, 0).
    const Vec3 p = pitch_axis_TB(g);
    const double a0 = g.nominal_azimuth_rad;
    EXPECT_NEAR((p - Vec3(std::sin(a0), std::cos(a0), 0)).norm(), 0.0, kExact);
    // A rotation about the pitch axis by d theta equals R_TB_BM(theta + d theta).
    const Mat3 Rp = Eigen::AngleAxisd(0.05, p).toRotationMatrix() * R;
    EXPECT_NEAR((Rp - R_TB_BM(g, th + 0.05, ps)).norm(), 0.0, kExact);
    // A rotation about the boom-fixed k_yaw = -z_BM by d psi equals R_TB_BM(psi + d psi).
    const Mat3 Ry = R * Eigen::AngleAxisd(0.05, -Vec3::UnitZ()).toRotationMatrix();
    EXPECT_NEAR((Ry - R_TB_BM(g, th, ps + 0.05)).norm(), 0.0, kExact);
    // BM is TR turned half a turn about z.
    const Mat3 R_TR_BM = R_TB_TR(g, th, ps).transpose() * R;
    EXPECT_NEAR((R_TR_BM - Vec3(-1, -1, 1).asDiagonal().toDenseMatrix()).norm(), 0.0, kExact);
  }
}

TEST(ConstraintGeometry, JacobianMatchesFiniteDifferences) {
  for (const BoomGeometry& g : {straight(), turned()}) {
    const Vec3 q(0.1, 0.2, 1.5);
    const Mat3 J = nozzle_jacobian_TB(g, q);
    const double h = 1e-6;
    for (int i = 0; i < 3; ++i) {
      Vec3 dq = Vec3::Zero();
      dq[i] = h;
      const Vec3 col = (nozzle(g, q + dq) - nozzle(g, q - dq)) / (2 * h);
      EXPECT_NEAR((col - J.col(i)).norm(), 0.0, kFiniteDiff) << "column " << i;
    }
    // Pitch lever arm of a pitch-outer gimbal: d_b cos(psi).
    EXPECT_NEAR(J.col(0).norm(), (17.0 - 1.5) * std::cos(0.2), kExact);
  }
}

TEST(ConstraintGeometry, MasslessForceDoesTheVirtualWork) {
  // The ownship's force F at the nozzle does work F . J dq on the boom... as a reaction: for any
  // virtual dq, the loads' work tau . dq equals F . (J dq).
  for (const BoomGeometry& g : {straight(), turned()}) {
    const Vec3 q(-0.05, 0.15, 2.0);
    const JointLoads loads{1.2e4, -3.0e4, -5.0e3};
    const Vec3 F = massless_tip_force_TB(g, q, loads);
    const Mat3 J = nozzle_jacobian_TB(g, q);
    for (const Vec3& dq : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(0.3, -0.2, 0.7)}) {
      EXPECT_NEAR(F.dot(J * dq), loads.vec().dot(dq), 1e-9 * loads.vec().norm());
    }
  }
  // Hand check at psi = 0: a pure tau_theta gives tau/d_b along z_BM (down-forward), the paper's
  // F_TRz = tau_theta / d_b; a pure F_x = -K x < 0 pushes the ownship along +u, away from the
  // tanker.
  const BoomGeometry g = straight();
  const Vec3 q0(0, 0, 2.5);
  const Vec3 Ft = massless_tip_force_TB(g, q0, {1.45e4, 0, 0});
  EXPECT_NEAR((Ft - 1000.0 * R_TB_BM(g, 0, 0).col(2)).norm(), 0.0, 1e-9);
  const Vec3 Fx = massless_tip_force_TB(g, q0, {0, 0, -5000.0});
  const Vec3 u = Vec3(-std::cos(30 * kDeg), 0, std::sin(30 * kDeg));
  EXPECT_NEAR((Fx - 5000.0 * u).norm(), 0.0, 1e-9);
}

TEST(ConstraintGeometry, CoordinatesFromTheBoomFrameInvertTheKinematics) {
  for (const BoomGeometry& g : {straight(), turned()}) {
    const Vec3 q(0.12, -0.25, 3.0);
    const Vec3 qd(0.3, -0.2, 0.4);
    // Independent rates: finite differences of the frame (angular velocity from the rotation over
    // a small step) and of the nozzle position.
    const double h = 1e-6;
    const Mat3 R0 = R_TB_BM(g, q.x() - h * qd.x(), q.y() - h * qd.y());
    const Mat3 R1 = R_TB_BM(g, q.x() + h * qd.x(), q.y() + h * qd.y());
    const Eigen::AngleAxisd aa(R1 * R0.transpose());
    const Vec3 w = aa.axis() * aa.angle() / (2 * h);
    const Vec3 v = (nozzle(g, q + h * qd) - nozzle(g, q - h * qd)) / (2 * h);
    const JointState s = joint_state_from_boom(g, geometry_rotations(g), R_TB_BM(g, q.x(), q.y()),
                                               nozzle(g, q), w, v);
    EXPECT_NEAR(s.theta_rad, q.x(), kExact);
    EXPECT_NEAR(s.psi_rad, q.y(), kExact);
    EXPECT_NEAR(s.x_m, q.z(), kExact);
    EXPECT_NEAR(s.theta_dot_radps, qd.x(), kFiniteDiff);
    EXPECT_NEAR(s.psi_dot_radps, qd.y(), kFiniteDiff);
    EXPECT_NEAR(s.x_dot_mps, qd.z(), kFiniteDiff);
    // The inverse kinematics of a point gives the same state.
    const JointState sp = joint_state_of_point(g, geometry_rotations(g), nozzle(g, q), v);
    EXPECT_NEAR((sp.q() - q).norm(), 0.0, kExact);
    EXPECT_NEAR((sp.q_dot() - qd).norm(), 0.0, kFiniteDiff);
    // And the forward map of that state gives back the point and its velocity.
    const BoomCoordinates c = coordinates_of(g, geometry_rotations(g), sp);
    EXPECT_NEAR((g.p_TB_pivot_m + R_TB_TP(g) * c.p_TP_nozzle_m - nozzle(g, q)).norm(), 0.0, kExact);
    EXPECT_NEAR((R_TB_TP(g) * c.v_TP_nozzle_mps - v).norm(), 0.0, kFiniteDiff);
  }
}

}  // namespace
}  // namespace aar::boom
