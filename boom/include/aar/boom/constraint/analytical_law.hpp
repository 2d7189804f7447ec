#pragma once
/// @file analytical_law.hpp
/// The analytical boom (aar/boom/*.hpp, docs/boom-model.md) on the constraint boom
/// (constraint_boom.hpp): the ONE place where the two sign conventions meet.
///
/// The analytical coordinates (theta_a, psi_a, x_a) are defined in the tanker-fixed frame TP
/// (R_TP_TB = dcm_2(e0) dcm_3(-a0)): pitch about TP's y axis, then yaw about the boom's own z axis
/// (R_TP_TR = dcm_2(-theta) dcm_3(psi)). The constraint coordinates (theta_c, psi_c, x_c) pitch
/// about the tanker's y_TB axis, then yaw about -z_BM (constraint_geometry.hpp). Both read
/// "+theta nozzle down, +psi nozzle right, +x pushed in"; with a zero nominal azimuth they are the
/// same numbers, otherwise they differ (TP's pitch axis is turned by a0). So the mapping here goes
/// through the physical nozzle: constraint coordinates -> nozzle position and tanker-relative
/// velocity in TB -> analytical coordinates (coordinates_from_nozzle), and generalised forces go
/// back through the nozzle force, tau_c = J_c^T F with F = J_a^-T tau_a (virtual work), which is
/// exact for any nominal azimuth.
///
/// Both conventions give their generalised forces the same meaning for the law -K q - B q_dot
/// (restoring the boom's deviation); the analytical model names them "on the ownship side" and
/// maps them to the nozzle force F = J^-T tau on the ownship, the constraint model applies them to
/// the boom and the ownship receives J^-T tau through the joint when the boom is massless.

#include "aar/boom/constraint/constraint_geometry.hpp"
#include "aar/boom/model/boom_loads.hpp"

namespace aar::boom {

/// The constraint boom's geometry for the analytical geometry (same pivot, nominal angles and
/// full length).
ConstraintBoomGeometry constraint_geometry_of(const BoomGeometry& g) noexcept;

/// Analytical coordinates and rates of the physical boom pose given in constraint coordinates.
BoomCoordinates analytical_coordinates(const BoomGeometry& g, const JointState& s) noexcept;
/// The same with the geometry's rotations worked out already (rot = geometry_rotations(g)): the
/// same numbers, without their sines and cosines. Likewise every overload below taking `rot`.
/// J_TB, if given, receives the constraint boom's nozzle Jacobian at s that the mapping works
/// from, nozzle_jacobian_TB(constraint_geometry_of(g), s.q()) (the same numbers).
BoomCoordinates analytical_coordinates(const BoomGeometry& g, const GeometryRotations& rot,
                                       const JointState& s, Mat3* J_TB = nullptr) noexcept;

/// What analytical_coordinates(g, rot, s, &J_TB) gives for one state: the pose the law, the
/// envelope and the shadow of a substep all use.
struct AnalyticalPose {
  BoomCoordinates q_a;           ///< analytical coordinates and rates of the pose
  Mat3 J_TB = Mat3::Identity();  ///< nozzle_jacobian_TB(constraint_geometry_of(g), s.q())
};
AnalyticalPose analytical_pose(const BoomGeometry& g, const GeometryRotations& rot,
                               const JointState& s) noexcept;

/// Constraint coordinates and rates of the physical boom pose given in analytical coordinates.
JointState constraint_joint_state(const BoomGeometry& g, const BoomCoordinates& q) noexcept;

/// The exact nozzle force on the ownship [N, TB] of the analytical law at this pose with the ramp
/// factor F_rmp: J_a^-T (F_rmp tau_a) with the current length (no paper simplification).
Vec3 analytical_exact_tip_force_TB(const BoomParams& p, const BoomCoordinates& q_a,
                                   double F_rmp) noexcept;
Vec3 analytical_exact_tip_force_TB(const BoomParams& p, const GeometryRotations& rot,
                                   const BoomCoordinates& q_a, double F_rmp) noexcept;

/// The analytical law as the constraint boom's joint loads (ConstraintBoom::set_law): the nine
/// parameters' spring-dampers on the analytical coordinates of pose s, times F_rmp, mapped to
/// generalised forces on the constraint coordinates (tau_c = J_c^T J_a^-T tau_a).
JointLoads analytical_joint_loads(const BoomParams& p, const JointState& s, double F_rmp) noexcept;
/// The same with q_a = analytical_coordinates(p.geometry, s) already at hand (the same numbers);
/// F_TB_exact, if given, receives the nozzle force it maps (analytical_exact_tip_force_TB).
JointLoads analytical_joint_loads(const BoomParams& p, const GeometryRotations& rot,
                                  const JointState& s, const BoomCoordinates& q_a, double F_rmp,
                                  Vec3* F_TB_exact = nullptr) noexcept;
/// The same with the nozzle Jacobian at s at hand as well,
/// J_TB = nozzle_jacobian_TB(constraint_geometry_of(p.geometry), s.q()) (the same numbers).
JointLoads analytical_joint_loads(const BoomParams& p, const GeometryRotations& rot,
                                  const BoomCoordinates& q_a, const Mat3& J_TB, double F_rmp,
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
ShadowLoads shadow_loads(const BoomParams& p, const JointState& s, const Mat3& R_W_TB,
                         const Mat3& R_W_OB, double F_rmp, double M_rmp) noexcept;
/// The same from q_a = analytical_coordinates(p.geometry, s) and
/// F_TB_exact = analytical_exact_tip_force_TB(p, q_a, F_rmp) already at hand (the same numbers).
ShadowLoads shadow_loads(const BoomParams& p, const GeometryRotations& rot,
                         const BoomCoordinates& q_a, const Vec3& F_TB_exact, const Mat3& R_W_TB,
                         const Mat3& R_W_OB, double F_rmp, double M_rmp) noexcept;

}  // namespace aar::boom
