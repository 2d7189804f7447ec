#include "aar/boom/model/boom_kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace aar::boom {

Mat3 R_TB_TP(const BoomGeometry& g) noexcept {
  // TP is TB yawed by -azimuth (its x axis, up the boom, points forward-left when the nozzle is to
  // the right) and then pitched nose-up by the elevation.
  return (dcm_2(g.nominal_elevation_rad) * dcm_3(-g.nominal_azimuth_rad)).transpose();
}

GeometryRotations geometry_rotations(const BoomGeometry& g) noexcept {
  return {R_TB_TP(g), dcm_2(g.theta_B_rad)};
}

Mat3 R_TP_TR(double theta_rad, double psi_rad) noexcept {
  // Active rotation about TP's y by +theta (dcm_2(-theta) has the rotated axes as columns), then
  // about the pitched boom's z by -psi (dcm_3(psi)).
  return dcm_2(-theta_rad) * dcm_3(psi_rad);
}

Mat3 R_TP_TR_from_sines(double sin_theta, double cos_theta, double sin_psi,
                        double cos_psi) noexcept {
  // dcm_2(-theta) * dcm_3(psi) multiplied out.
  Mat3 r;
  r << cos_theta * cos_psi, cos_theta * sin_psi, sin_theta,  //
      -sin_psi, cos_psi, 0.0,                                //
      -sin_theta * cos_psi, -sin_theta * sin_psi, cos_theta;
  return r;
}

Vec3 p_TP_nozzle(const BoomGeometry& g, double theta_rad, double psi_rad, double x_m) noexcept {
  const double L = g.full_length_m - x_m;
  return -L * R_TP_TR(theta_rad, psi_rad).col(0);
}

Mat3 R_TB_TR(const BoomGeometry& g, double theta_rad, double psi_rad) noexcept {
  return R_TB_TP(g) * R_TP_TR(theta_rad, psi_rad);
}

Vec3 p_TB_nozzle(const BoomGeometry& g, double theta_rad, double psi_rad, double x_m) noexcept {
  return g.p_TB_pivot_m + R_TB_TP(g) * p_TP_nozzle(g, theta_rad, psi_rad, x_m);
}

Mat3 nozzle_jacobian_TP(const BoomGeometry& g, double theta_rad, double psi_rad,
                        double x_m) noexcept {
  const double L = g.full_length_m - x_m;
  const Mat3 R = R_TP_TR(theta_rad, psi_rad);
  Mat3 J;
  J.col(0) = L * std::cos(psi_rad) * R.col(2);
  J.col(1) = L * R.col(1);
  J.col(2) = R.col(0);
  return J;
}

BoomCoordinates coordinates_at(const BoomGeometry& g, const GeometryRotations& rot,
                               double theta_rad, double psi_rad, double x_m, double theta_dot_radps,
                               double psi_dot_radps, double x_dot_mps) noexcept {
  BoomCoordinates q;
  q.theta_rad = theta_rad;
  q.psi_rad = psi_rad;
  q.x_m = x_m;
  q.theta_dot_radps = theta_dot_radps;
  q.psi_dot_radps = psi_dot_radps;
  q.x_dot_mps = x_dot_mps;
  q.length_m = g.full_length_m - x_m;
  q.R_TP_TR = R_TP_TR(theta_rad, psi_rad);
  q.p_TP_nozzle_m = -q.length_m * q.R_TP_TR.col(0);
  // The Jacobian's columns in TR are L cos(psi) z, L y and x (nozzle_jacobian_TP).
  q.v_TP_nozzle_mps = q.R_TP_TR * Vec3(x_dot_mps, q.length_m * psi_dot_radps,
                                       q.length_m * std::cos(psi_rad) * theta_dot_radps);
  const Vec3 p_TB = rot.R_TB_TP * q.p_TP_nozzle_m;
  q.elevation_rad = std::asin(std::clamp(p_TB.z() / q.length_m, -1.0, 1.0));
  q.azimuth_rad = std::atan2(p_TB.y(), -p_TB.x());
  return q;
}

BoomCoordinates coordinates_from_nozzle(const BoomGeometry& g, const Vec3& p_TP,
                                        const Vec3& v_TP) noexcept {
  return coordinates_from_nozzle(g, geometry_rotations(g), p_TP, v_TP);
}

BoomCoordinates coordinates_from_nozzle(const BoomGeometry& g, const GeometryRotations& rot,
                                        const Vec3& p_TP, const Vec3& v_TP) noexcept {
  BoomCoordinates q;
  const double L = p_TP.norm();
  q.length_m = L;
  q.x_m = g.full_length_m - L;
  // p_TP = L (-c(theta) c(psi), s(psi), s(theta) c(psi)).
  const double sin_psi = std::clamp(p_TP.y() / L, -1.0, 1.0);
  q.psi_rad = std::asin(sin_psi);
  q.theta_rad = std::atan2(p_TP.z(), -p_TP.x());
  // The attitude from the same components, not from the angles again: with h = L cos(psi), the
  // nozzle's distance from TP's y axis, cos(theta) = -x/h, sin(theta) = z/h, cos(psi) = h/L.
  // Identical to R_TP_TR(theta, psi) but for rounding (tests: BoomKinematics.*). The boom along
  // TP's y axis (h = 0, psi = +-90 deg, far outside any envelope) takes the angles' route.
  const double h = std::sqrt(p_TP.x() * p_TP.x() + p_TP.z() * p_TP.z());
  const double L_cos_psi = h > 0.0 ? h : L * std::cos(q.psi_rad);
  q.R_TP_TR = h > 0.0 ? R_TP_TR_from_sines(p_TP.z() / h, -p_TP.x() / h, sin_psi, h / L)
                      : R_TP_TR(q.theta_rad, q.psi_rad);
  q.p_TP_nozzle_m = p_TP;
  q.v_TP_nozzle_mps = v_TP;
  // In TR components the Jacobian d p / d(theta, psi, x) has columns L cos(psi) z, L y and x,
  // so the rates are read off the TR components of the relative velocity.
  const Vec3 v_TR = q.R_TP_TR.transpose() * v_TP;
  q.theta_dot_radps = v_TR.z() / L_cos_psi;
  q.psi_dot_radps = v_TR.y() / L;
  q.x_dot_mps = v_TR.x();
  const Vec3 p_TB = rot.R_TB_TP * p_TP;
  q.elevation_rad = std::asin(std::clamp(p_TB.z() / L, -1.0, 1.0));
  q.azimuth_rad = std::atan2(p_TB.y(), -p_TB.x());
  return q;
}

UarrsiRelative uarrsi_relative(const BoomGeometry& g, const TankerKinematics& t,
                               const OwnshipKinematics& o) noexcept {
  return uarrsi_relative(g, geometry_rotations(g), t, o);
}

UarrsiRelative uarrsi_relative(const BoomGeometry& g, const GeometryRotations& rot,
                               const TankerKinematics& t, const OwnshipKinematics& o) noexcept {
  const Mat3 R_TB_W = t.R_W_TB.transpose();
  const Vec3 p_W_u = o.p_W_m + o.R_W_OB * g.p_OB_uarrsi_m;
  const Vec3 v_W_u = o.v_W_mps + o.R_W_OB * o.w_OB_radps.cross(g.p_OB_uarrsi_m);
  const Vec3 p_TB_u = R_TB_W * (p_W_u - t.p_W_m);
  // Velocity seen in the rotating tanker frame: remove the transport term w_TB x r.
  const Vec3 v_TB_u = R_TB_W * (v_W_u - t.v_W_mps) - t.w_TB_radps.cross(p_TB_u);
  const Mat3 R_TP_TB = rot.R_TB_TP.transpose();
  return {R_TP_TB * (p_TB_u - g.p_TB_pivot_m), R_TP_TB * v_TB_u};
}

BoomCoordinates latched_coordinates(const BoomGeometry& g, const TankerKinematics& t,
                                    const OwnshipKinematics& o) noexcept {
  return latched_coordinates(g, geometry_rotations(g), t, o);
}

BoomCoordinates latched_coordinates(const BoomGeometry& g, const GeometryRotations& rot,
                                    const TankerKinematics& t,
                                    const OwnshipKinematics& o) noexcept {
  const UarrsiRelative u = uarrsi_relative(g, rot, t, o);
  return coordinates_from_nozzle(g, rot, u.p_TP_m, u.v_TP_mps);
}

BoomCoordinates free_coordinates(const BoomGeometry& g) noexcept {
  return coordinates_from_nozzle(g, p_TP_nozzle(g, 0.0, 0.0, g.nominal_x_m), Vec3::Zero());
}

BoomPose boom_pose(const BoomGeometry& g, const GeometryRotations& rot, const BoomCoordinates& q,
                   const TankerKinematics& t) noexcept {
  BoomPose b;
  b.p_TB_pivot_m = g.p_TB_pivot_m;
  b.R_TB_TR = rot.R_TB_TP * q.R_TP_TR;
  b.p_TB_nozzle_m = g.p_TB_pivot_m + rot.R_TB_TP * q.p_TP_nozzle_m;
  b.p_TB_contact_m = g.p_TB_pivot_m + rot.R_TB_TP * p_TP_nozzle(g, 0.0, 0.0, g.nominal_x_m);
  b.p_W_pivot_m = t.p_W_m + t.R_W_TB * b.p_TB_pivot_m;
  b.R_W_TR = t.R_W_TB * b.R_TB_TR;
  b.p_W_nozzle_m = t.p_W_m + t.R_W_TB * b.p_TB_nozzle_m;
  b.p_W_contact_m = t.p_W_m + t.R_W_TB * b.p_TB_contact_m;
  return b;
}

}  // namespace aar::boom
