#pragma once
// Shared set-ups for the boom tests: a stationary level tanker at the W origin and an ownship
// placed so that its UARRSI sits at a chosen nozzle position of the boom.

#include "aar/boom/model/analytical_boom.hpp"

namespace aar::boom::test {

/// Tanker at rest at the W origin, TB aligned with W.
inline TankerKinematics still_tanker() {
  return {};
}

/// An ownship with attitude R_W_OB whose UARRSI is at p_TP (from the pivot, TP axes) of a
/// stationary level tanker, moving with CG velocity v_W and body rates w_OB.
inline OwnshipKinematics ownship_with_uarrsi_at(const BoomGeometry& g, const Vec3& p_TP,
                                                const Vec3& v_W = Vec3::Zero(),
                                                const Mat3& R_W_OB = Mat3::Identity(),
                                                const Vec3& w_OB = Vec3::Zero()) {
  OwnshipKinematics o;
  o.R_W_OB = R_W_OB;
  const Vec3 p_W_uarrsi = g.p_TB_pivot_m + R_TB_TP(g) * p_TP;
  o.p_W_m = p_W_uarrsi - R_W_OB * g.p_OB_uarrsi_m;
  o.v_W_mps = v_W;
  o.w_OB_radps = w_OB;
  return o;
}

/// The boom's attitude R_TB_TR (= the mesh's BB axes) with the nominal angles e [rad, below the
/// tanker's horizontal] and a [rad, + right] and zero coordinates (boom_kinematics.hpp).
inline Mat3 nominal_attitude_TB(double e, double a) {
  BoomGeometry g;
  g.nominal_elevation_rad = e;
  g.nominal_azimuth_rad = a;
  return R_TB_TR(g, 0.0, 0.0);
}
/// The nozzle from the pivot [m, TB] of that boom L [m] long.
inline Vec3 nominal_nozzle_from_pivot_TB(double e, double a, double L) {
  return nominal_attitude_TB(e, a) * Vec3(-L, 0.0, 0.0);
}

/// Parameters with all six spring/damper constants zero (set the one under test).
inline BoomParams no_springs_or_dampers() {
  BoomParams p;
  p.tuning.K_rtheta_Nm_per_rad = p.tuning.B_rtheta_Nms_per_rad = p.tuning.K_rpsi_Nm_per_rad =
      p.tuning.B_rpsi_Nms_per_rad = p.tuning.K_x_N_per_m = p.tuning.B_x_Ns_per_m = 0.0;
  return p;
}

}  // namespace aar::boom::test
