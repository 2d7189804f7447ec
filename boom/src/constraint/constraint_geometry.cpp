#include "aar/boom/constraint/constraint_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace aar::boom {

namespace {
// Rz(pi): R_TR_BM, and its own inverse.
const Mat3& half_turn_z() {
  static const Mat3 r = Vec3(-1.0, -1.0, 1.0).asDiagonal();
  return r;
}
}  // namespace

JointState joint_state_of(const BoomCoordinates& q) noexcept {
  JointState s;
  s.theta_rad = q.theta_rad;
  s.psi_rad = q.psi_rad;
  s.x_m = q.x_m;
  s.theta_dot_radps = q.theta_dot_radps;
  s.psi_dot_radps = q.psi_dot_radps;
  s.x_dot_mps = q.x_dot_mps;
  return s;
}

BoomCoordinates coordinates_of(const BoomGeometry& g, const GeometryRotations& rot,
                               const JointState& s) noexcept {
  return coordinates_at(g, rot, s.theta_rad, s.psi_rad, s.x_m, s.theta_dot_radps, s.psi_dot_radps,
                        s.x_dot_mps);
}

Vec3 pitch_axis_TB(const BoomGeometry& g) noexcept {
  return R_TB_TP(g).col(1);
}

Mat3 R_TB_BM(const BoomGeometry& g, double theta_rad, double psi_rad) noexcept {
  return R_TB_TR(g, theta_rad, psi_rad) * half_turn_z();
}

Mat3 nozzle_jacobian_TB(const BoomGeometry& g, const Vec3& q) noexcept {
  return R_TB_TP(g) * nozzle_jacobian_TP(g, q.x(), q.y(), q.z());
}

Vec3 massless_tip_force_TB(const BoomGeometry& g, const Vec3& q, const JointLoads& loads) noexcept {
  const Mat3 J = nozzle_jacobian_TB(g, q);
  return J.transpose().partialPivLu().solve(loads.vec());
}

JointState joint_state_from_boom(const BoomGeometry& g, const GeometryRotations& rot, const Mat3& R,
                                 const Vec3& p_noz, const Vec3& w_rel, const Vec3& v_rel) noexcept {
  const Mat3& R_TB_TP_g = rot.R_TB_TP;
  const Vec3 u_TB = R.col(0);                      // pivot -> nozzle
  const Vec3 u_TP = R_TB_TP_g.transpose() * u_TB;  // = L^-1 p_TP_nozzle
  JointState s;
  // p_TP = L (-cos(theta) cos(psi), sin(psi), sin(theta) cos(psi)) (boom_kinematics.hpp).
  s.theta_rad = std::atan2(u_TP.z(), -u_TP.x());
  s.psi_rad = std::asin(std::clamp(u_TP.y(), -1.0, 1.0));
  s.x_m = g.full_length_m - (p_noz - g.p_TB_pivot_m).dot(u_TB);
  s.theta_dot_radps = w_rel.dot(R_TB_TP_g.col(1));
  s.psi_dot_radps = -w_rel.dot(R.col(2));
  s.x_dot_mps = -v_rel.dot(u_TB);
  return s;
}

JointState joint_state_of_point(const BoomGeometry& g, const GeometryRotations& rot,
                                const Vec3& p_TB, const Vec3& v_TB_rel) noexcept {
  const Mat3 R_TP_TB = rot.R_TB_TP.transpose();
  return joint_state_of(
      coordinates_from_nozzle(g, rot, R_TP_TB * (p_TB - g.p_TB_pivot_m), R_TP_TB * v_TB_rel));
}

double gimbal_residual(const GeometryRotations& rot, const Mat3& R) noexcept {
  return rot.R_TB_TP.col(1).dot(R.col(2));
}

}  // namespace aar::boom
