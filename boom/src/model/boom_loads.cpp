#include "aar/boom/model/boom_loads.hpp"

#include <algorithm>
#include <cmath>

namespace aar::boom {

GeneralisedForces spring_damper_law(const BoomTuning& t, double theta_rad, double theta_dot_radps,
                                    double psi_rad, double psi_dot_radps, double x_m,
                                    double x_dot_mps) noexcept {
  // Paper section 3.3, the three spring-dampers.
  return {-t.K_rtheta_Nm_per_rad * theta_rad - t.B_rtheta_Nms_per_rad * theta_dot_radps,
          -t.K_rpsi_Nm_per_rad * psi_rad - t.B_rpsi_Nms_per_rad * psi_dot_radps,
          -t.K_x_N_per_m * x_m - t.B_x_Ns_per_m * x_dot_mps};
}

GeneralisedForces generalised_forces(const BoomParams& p, const BoomCoordinates& q) noexcept {
  return spring_damper_law(p.tuning, q.theta_rad, q.theta_dot_radps, q.psi_rad, q.psi_dot_radps,
                           q.x_m, q.x_dot_mps);
}

double lever_length(const BoomParams& p, const BoomCoordinates& q) noexcept {
  return p.options.length_model == LengthModel::kCurrent ? q.length_m : p.options.constant_length_m;
}

Vec3 F_TR_from_generalised(const BoomParams& p, const BoomCoordinates& q,
                           const GeneralisedForces& gf) noexcept {
  if (p.options.tip_force_model == TipForceModel::kExact) {
    // J^T F = tau with J's columns L cos(psi) z_TR, L y_TR, x_TR: the massless boom's own lever
    // arms, those of its current length whatever d_b says (validation refuses a constant d_b
    // here), so that F . v = tau_theta theta_dot + tau_psi psi_dot + F_x x_dot.
    const double L = q.length_m;
    return {gf.F_x_N, gf.tau_psi_Nm / L, gf.tau_theta_Nm / (L * std::cos(q.psi_rad))};
  }
  // The paper: F_TRy = tau_psi / d_b, F_TRz = tau_theta / d_b.
  const double d_b = lever_length(p, q);
  return {gf.F_x_N, gf.tau_psi_Nm / d_b, gf.tau_theta_Nm / d_b};
}

Mat3 R_OR_TR_chain(const BoomGeometry& g, const Mat3& R_W_TB, const Mat3& R_W_OB,
                   const Mat3& R_TP_TR_) noexcept {
  return R_OR_TR_chain(geometry_rotations(g), R_W_TB, R_W_OB, R_TP_TR_);
}

Mat3 R_OR_TR_chain(const GeometryRotations& rot, const Mat3& R_W_TB, const Mat3& R_W_OB,
                   const Mat3& R_TP_TR_) noexcept {
  const Mat3 R_OR_OB = rot.R_OB_OR.transpose();  // R_OB_OR = R2'(theta_B)
  return R_OR_OB * R_W_OB.transpose() * R_W_TB * rot.R_TB_TP * R_TP_TR_;
}

Mat3 R_OR_TR_paper_route(const Mat3& R_OR_TR) noexcept {
  const EulerAngles321 e = euler_321(R_OR_TR);
  return dcm_321(e.psi, e.theta, e.phi);
}

Vec3 M_OB_paper(const BoomGeometry& g, const Vec3& F_OR) noexcept {
  return M_OB_paper(g, geometry_rotations(g), F_OR);
}

Vec3 M_OB_paper(const BoomGeometry& g, const GeometryRotations& rot, const Vec3& F_OR) noexcept {
  const Vec3 r_OR = rot.R_OB_OR.transpose() * g.p_OB_uarrsi_m;
  const double dx_loa = r_OR.z();  // arm of F_ORx about the CG's y axis
  const double dz_loa = r_OR.x();  // arm of F_ORz
  const double d = std::hypot(g.p_OB_uarrsi_m.x(), g.p_OB_uarrsi_m.z());
  return {0.0, F_OR.x() * dx_loa - F_OR.z() * dz_loa, F_OR.y() * d};
}

Vec3 M_OB_exact(const BoomGeometry& g, const Vec3& F_OB) noexcept {
  return g.p_OB_uarrsi_m.cross(F_OB);
}

BoomLoads boom_loads(const BoomParams& p, const BoomCoordinates& q, const Mat3& R_W_TB,
                     const Mat3& R_W_OB) noexcept {
  return boom_loads(p, geometry_rotations(p.geometry), q, R_W_TB, R_W_OB);
}

BoomLoads boom_loads(const BoomParams& p, const GeometryRotations& rot, const BoomCoordinates& q,
                     const Mat3& R_W_TB, const Mat3& R_W_OB) noexcept {
  BoomLoads b;
  b.coordinates = q;
  b.generalised = generalised_forces(p, q);
  b.d_b_m = lever_length(p, q);
  b.F_TR_N = F_TR_from_generalised(p, q, b.generalised);
  // The paper takes the relative attitude to 3-2-1 angles and builds [R321] (corrected) from
  // them; that matrix is the chain itself (R_OR_TR_paper_route, tested equal), so the chain is
  // used as it is: three fewer inverse and six fewer direct trigonometric functions a substep.
  b.R_OR_TR = R_OR_TR_chain(rot, R_W_TB, R_W_OB, q.R_TP_TR);
  b.F_OR_N = b.R_OR_TR * b.F_TR_N;
  b.F_OB_N = rot.R_OB_OR * b.F_OR_N;
  b.M_OB_Nm = p.options.moment_model == MomentModel::kPaper ? M_OB_paper(p.geometry, rot, b.F_OR_N)
                                                            : M_OB_exact(p.geometry, b.F_OB_N);
  return b;
}

BoomLoads latched_loads(const BoomParams& p, const TankerKinematics& t,
                        const OwnshipKinematics& o) noexcept {
  return latched_loads(p, geometry_rotations(p.geometry), t, o);
}

BoomLoads latched_loads(const BoomParams& p, const GeometryRotations& rot,
                        const TankerKinematics& t, const OwnshipKinematics& o) noexcept {
  return boom_loads(p, rot, latched_coordinates(p.geometry, rot, t, o), t.R_W_TB, o.R_W_OB);
}

double ramp(double init, double t_rmp_s, double t) noexcept {
  if (t < 0.0) return 0.0;
  if (t >= t_rmp_s) return 1.0;
  return init + (1.0 - init) * (t / t_rmp_s);
}

}  // namespace aar::boom
