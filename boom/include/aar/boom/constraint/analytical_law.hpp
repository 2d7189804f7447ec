#pragma once
/// @file analytical_law.hpp
/// The analytical boom's law (aar/boom/model, docs/boom-model.md) on the constraint boom
/// (constraint_boom.hpp). Both use the same coordinates (boom_kinematics.hpp), so the law's
/// generalised forces are the constraint boom's joint loads as they stand: with the exact tip-force
/// mapping and the current length, the nozzle force the analytical model applies is
/// F = J^-T tau, and the constraint boom, massless, passes J^-T of its joint loads to the ownship
/// (massless_tip_force_TB), the same force.
///
/// Both give their generalised forces the same meaning for the law -K q - B q_dot (restoring the
/// boom's deviation); the analytical model names them "on the ownship side" and maps them to the
/// nozzle force on the ownship, the constraint model applies them to the boom and the ownship
/// receives them through the joint.

#include "aar/boom/constraint/constraint_geometry.hpp"
#include "aar/boom/model/boom_loads.hpp"

namespace aar::boom {

/// The exact nozzle force on the ownship [N, TB] of the analytical law at this pose with the ramp
/// factor F_rmp: J_a^-T (F_rmp tau_a) with the current length (no paper simplification).
Vec3 analytical_exact_tip_force_TB(const BoomParams& p, const BoomCoordinates& q_a,
                                   double F_rmp) noexcept;
Vec3 analytical_exact_tip_force_TB(const BoomParams& p, const GeometryRotations& rot,
                                   const BoomCoordinates& q_a, double F_rmp) noexcept;

/// The analytical law as the constraint boom's joint loads (ConstraintBoom::set_law): the nine
/// parameters' spring-dampers on the coordinates q_a, times F_rmp. F_TB_exact, if given, receives
/// the nozzle force they give the ownship (analytical_exact_tip_force_TB).
JointLoads analytical_joint_loads(const BoomParams& p, const GeometryRotations& rot,
                                  const BoomCoordinates& q_a, double F_rmp,
                                  Vec3* F_TB_exact = nullptr) noexcept;

/// The shadow evaluation of one substep: the analytical model on the constraint run's own
/// coordinates and rates.
struct ShadowLoads {
  BoomCoordinates coordinates;        ///< analytical coordinates of the pose
  Vec3 F_OB_paper_N = Vec3::Zero();   ///< the analytical model as configured, F_rmp applied
  Vec3 M_OB_paper_Nm = Vec3::Zero();  ///< its moment (per moment_model), M_rmp applied
  Vec3 F_OB_exact_N = Vec3::Zero();   ///< exact massless mapping J^-T tau, F_rmp applied
  Vec3 M_OB_exact_Nm = Vec3::Zero();  ///< r x F_OB_exact about the CG
};
/// R_W_TB: tanker attitude the law saw; R_W_OB: the ownship attitude in which the loads are
/// expressed (the constraint boom reports the joint force in OB at the end of the substep).
/// q_a: the coordinates; F_TB_exact = analytical_exact_tip_force_TB(p, rot, q_a, F_rmp).
ShadowLoads shadow_loads(const BoomParams& p, const GeometryRotations& rot,
                         const BoomCoordinates& q_a, const Vec3& F_TB_exact, const Mat3& R_W_TB,
                         const Mat3& R_W_OB, double F_rmp, double M_rmp) noexcept;

}  // namespace aar::boom
