#include "aar/boom/constraint/analytical_law.hpp"

namespace aar::boom {

namespace {
// The law's generalised forces on q_a, which any tip-force or length option leaves alone.
GeneralisedForces ramped_generalised_forces(const BoomParams& p, const BoomCoordinates& q_a,
                                            double F_rmp) noexcept {
  GeneralisedForces gf = generalised_forces(p, q_a);
  gf.tau_theta_Nm *= F_rmp;
  gf.tau_psi_Nm *= F_rmp;
  gf.F_x_N *= F_rmp;
  return gf;
}
}  // namespace

Vec3 analytical_exact_tip_force_TB(const BoomParams& p, const BoomCoordinates& q_a,
                                   double F_rmp) noexcept {
  return analytical_exact_tip_force_TB(p, geometry_rotations(p.geometry), q_a, F_rmp);
}

Vec3 analytical_exact_tip_force_TB(const BoomParams& p, const GeometryRotations& rot,
                                   const BoomCoordinates& q_a, double F_rmp) noexcept {
  BoomParams exact = p;
  exact.options.tip_force_model = TipForceModel::kExact;
  exact.options.length_model = LengthModel::kCurrent;
  const Vec3 F_TR = F_TR_from_generalised(exact, q_a, ramped_generalised_forces(p, q_a, F_rmp));
  return rot.R_TB_TP * (q_a.R_TP_TR * F_TR);
}

JointLoads analytical_joint_loads(const BoomParams& p, const GeometryRotations& rot,
                                  const BoomCoordinates& q_a, double F_rmp,
                                  Vec3* F_TB_exact) noexcept {
  if (F_TB_exact != nullptr) {
    *F_TB_exact = analytical_exact_tip_force_TB(p, rot, q_a, F_rmp);
  }
  const GeneralisedForces gf = ramped_generalised_forces(p, q_a, F_rmp);
  JointLoads l;
  l.tau_theta_Nm = gf.tau_theta_Nm;
  l.tau_psi_Nm = gf.tau_psi_Nm;
  l.F_x_N = gf.F_x_N;
  return l;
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
