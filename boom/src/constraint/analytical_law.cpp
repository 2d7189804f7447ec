#include "aar/boom/constraint/analytical_law.hpp"

#include <cmath>

namespace aar::boom {

ConstraintBoomGeometry constraint_geometry_of(const BoomGeometry& g) noexcept {
  ConstraintBoomGeometry c;
  c.p_TB_pivot_m = g.p_TB_pivot_m;
  c.elevation_nominal_rad = g.nominal_elevation_rad;
  c.azimuth_nominal_rad = g.nominal_azimuth_rad;
  c.length_full_m = g.full_length_m;
  return c;
}

BoomCoordinates analytical_coordinates(const BoomGeometry& g, const JointState& s) noexcept {
  return analytical_coordinates(g, geometry_rotations(g), s);
}

BoomCoordinates analytical_coordinates(const BoomGeometry& g, const GeometryRotations& rot,
                                       const JointState& s, Mat3* J_TB) noexcept {
  const ConstraintBoomGeometry c = constraint_geometry_of(g);
  const Mat3 J = nozzle_jacobian_TB(c, s.q());
  if (J_TB != nullptr) {
    *J_TB = J;
  }
  // p_TB_nozzle(c, s.q()) from the same sines and cosines: the pivot plus d u, u = -J.col(2).
  const Vec3 u = -J.col(2);
  const Vec3 p_TB = (c.p_TB_pivot_m + (c.length_full_m - s.x_m) * u) - g.p_TB_pivot_m;
  const Vec3 v_TB = J * s.q_dot();
  const Mat3 R_TP_TB = rot.R_TB_TP.transpose();
  return coordinates_from_nozzle(g, rot, R_TP_TB * p_TB, R_TP_TB * v_TB);
}

AnalyticalPose analytical_pose(const BoomGeometry& g, const GeometryRotations& rot,
                               const JointState& s) noexcept {
  AnalyticalPose p;
  p.q_a = analytical_coordinates(g, rot, s, &p.J_TB);
  return p;
}

JointState constraint_joint_state(const BoomGeometry& g, const BoomCoordinates& q) noexcept {
  const Mat3 R = R_TB_TP(g);
  const Vec3 p_TB = g.p_TB_pivot_m + R * p_TP_nozzle(g, q.theta_rad, q.psi_rad, q.x_m);
  // Tanker-relative nozzle velocity from the analytical rates: v = J_a q_dot (J_a in TP).
  const double L = g.full_length_m - q.x_m;
  const double ct = std::cos(q.theta_rad), st = std::sin(q.theta_rad);
  const double cp = std::cos(q.psi_rad), sp = std::sin(q.psi_rad);
  Mat3 J_a;  // columns d p_TP / d(theta, psi, x) of p_TP = L (-ct cp, sp, st cp)
  J_a.col(0) = L * Vec3(st * cp, 0.0, ct * cp);
  J_a.col(1) = L * Vec3(ct * sp, cp, -st * sp);
  J_a.col(2) = -Vec3(-ct * cp, sp, st * cp);
  const Vec3 v_TB = R * (J_a * Vec3(q.theta_dot_radps, q.psi_dot_radps, q.x_dot_mps));
  return joint_state_of_point(constraint_geometry_of(g), p_TB, v_TB);
}

Vec3 analytical_exact_tip_force_TB(const BoomParams& p, const BoomCoordinates& q_a,
                                   double F_rmp) noexcept {
  return analytical_exact_tip_force_TB(p, geometry_rotations(p.geometry), q_a, F_rmp);
}

Vec3 analytical_exact_tip_force_TB(const BoomParams& p, const GeometryRotations& rot,
                                   const BoomCoordinates& q_a, double F_rmp) noexcept {
  BoomParams exact = p;
  exact.options.tip_force_model = TipForceModel::kExact;
  exact.options.length_model = LengthModel::kCurrent;
  GeneralisedForces gf = generalised_forces(exact, q_a);
  gf.tau_theta_Nm *= F_rmp;
  gf.tau_psi_Nm *= F_rmp;
  gf.F_x_N *= F_rmp;
  const Vec3 F_TR = F_TR_from_generalised(exact, q_a, gf);
  return rot.R_TB_TP * (q_a.R_TP_TR * F_TR);
}

JointLoads analytical_joint_loads(const BoomParams& p, const JointState& s, double F_rmp) noexcept {
  const GeometryRotations rot = geometry_rotations(p.geometry);
  return analytical_joint_loads(p, rot, s, analytical_coordinates(p.geometry, rot, s), F_rmp);
}

JointLoads analytical_joint_loads(const BoomParams& p, const GeometryRotations& rot,
                                  const JointState& s, const BoomCoordinates& q_a, double F_rmp,
                                  Vec3* F_TB_exact) noexcept {
  return analytical_joint_loads(p, rot, q_a,
                                nozzle_jacobian_TB(constraint_geometry_of(p.geometry), s.q()),
                                F_rmp, F_TB_exact);
}

JointLoads analytical_joint_loads(const BoomParams& p, const GeometryRotations& rot,
                                  const BoomCoordinates& q_a, const Mat3& J_TB, double F_rmp,
                                  Vec3* F_TB_exact) noexcept {
  const Vec3 F_TB = analytical_exact_tip_force_TB(p, rot, q_a, F_rmp);
  if (F_TB_exact != nullptr) {
    *F_TB_exact = F_TB;
  }
  // massless_tip_force_TB(q, loads) = J_c^-T loads, so the loads giving F are J_c^T F.
  const Vec3 tau_c = J_TB.transpose() * F_TB;
  JointLoads l;
  l.tau_theta_Nm = tau_c.x();
  l.tau_psi_Nm = tau_c.y();
  l.F_x_N = tau_c.z();
  return l;
}

ShadowLoads shadow_loads(const BoomParams& p, const JointState& s, const Mat3& R_W_TB,
                         const Mat3& R_W_OB, double F_rmp, double M_rmp) noexcept {
  const GeometryRotations rot = geometry_rotations(p.geometry);
  const BoomCoordinates q_a = analytical_coordinates(p.geometry, rot, s);
  return shadow_loads(p, rot, q_a, analytical_exact_tip_force_TB(p, rot, q_a, F_rmp), R_W_TB,
                      R_W_OB, F_rmp, M_rmp);
}

ShadowLoads shadow_loads(const BoomParams& p, const GeometryRotations& rot,
                         const BoomCoordinates& q_a, const Vec3& F_TB_exact, const Mat3& R_W_TB,
                         const Mat3& R_W_OB, double F_rmp, double M_rmp) noexcept {
  ShadowLoads out;
  out.coordinates = q_a;
  const BoomLoads paper = boom_loads(p, rot, out.coordinates, R_W_TB, R_W_OB);
  out.F_OB_paper_N = F_rmp * paper.F_OB_N;
  out.M_OB_paper_Nm = M_rmp * paper.M_OB_Nm;
  out.F_OB_exact_N = R_W_OB.transpose() * (R_W_TB * F_TB_exact);
  out.M_OB_exact_Nm = M_OB_exact(p.geometry, out.F_OB_exact_N);
  return out;
}

}  // namespace aar::boom
