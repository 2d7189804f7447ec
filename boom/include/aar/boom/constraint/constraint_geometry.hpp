#pragma once
/// @file constraint_geometry.hpp
/// The constraint boom's bodies in the boom's one kinematics (boom_kinematics.hpp): its joint
/// coordinates are the boom coordinates (theta, psi, x) both models use, and this header adds only
/// what the Bullet bodies need on top of them. Pure Eigen, no Bullet.
///
/// - The gimbal pitches about TP's y axis, fixed in the tanker (in TB: R_TB_TP y, the tanker's own
///   lateral axis when the nominal azimuth is zero); +theta is a right-handed rotation about it,
///   which lowers the nozzle. It then yaws about the boom's z axis by -psi (+psi swings the nozzle
///   to the right), then the telescope retracts by x (+ pushed in): R_TB_TR = R_TB_TP R_TP_TR.
/// - The tube body's axes BM are TR turned half a turn about z: x_BM points from the pivot to the
///   nozzle (the Bullet bodies lie along their own +x), y_BM = -y_TR, z_BM = z_TR. So the yaw axis
///   about which +psi turns the boom is k_yaw = -z_BM.
/// - Rates are derivatives in the tanker frame (relative to the tanker), so a turning tanker with
///   a boom fixed in it gives zero rates.

#include "aar/boom/model/boom_kinematics.hpp"

namespace aar::boom {

/// Joint coordinates and their rates relative to the tanker frame: the boom coordinates of
/// boom_kinematics.hpp without their derived fields.
struct JointState {
  double theta_rad = 0.0;        ///< pitch from nominal, + nozzle down [rad]
  double psi_rad = 0.0;          ///< yaw from nominal, + nozzle right [rad]
  double x_m = 0.0;              ///< retraction from full extension, + pushed in [m]
  double theta_dot_radps = 0.0;  ///< [rad/s]
  double psi_dot_radps = 0.0;    ///< [rad/s]
  double x_dot_mps = 0.0;        ///< [m/s]

  Vec3 q() const { return Vec3(theta_rad, psi_rad, x_m); }
  Vec3 q_dot() const { return Vec3(theta_dot_radps, psi_dot_radps, x_dot_mps); }
};

/// The joint state of boom coordinates q.
JointState joint_state_of(const BoomCoordinates& q) noexcept;
/// The boom coordinates of joint state s, every derived field filled (coordinates_at).
BoomCoordinates coordinates_of(const BoomGeometry& g, const GeometryRotations& rot,
                               const JointState& s) noexcept;

/// Generalised forces on the boom's joint coordinates (what the spring-dampers exert on the boom).
struct JointLoads {
  double tau_theta_Nm = 0.0;  ///< on theta: torque about the pitch axis on the tube [N m]
  double tau_psi_Nm = 0.0;    ///< on psi: torque about k_yaw on the tube [N m]
  double F_x_N = 0.0;         ///< on x: force on the telescope along -x_BM (inwards) [N]

  Vec3 vec() const { return Vec3(tau_theta_Nm, tau_psi_Nm, F_x_N); }
};

/// The gimbal's pitch axis, fixed in the tanker: TP's y in TB.
Vec3 pitch_axis_TB(const BoomGeometry& g) noexcept;

/// Orientation of the tube's axes BM at joint angles theta, psi: R_TB_TR(g, theta, psi) Rz(pi).
Mat3 R_TB_BM(const BoomGeometry& g, double theta_rad, double psi_rad) noexcept;

/// J = d p_TB_nozzle / d(theta, psi, x) [m/rad, m/rad, -], columns in TB: R_TB_TP times
/// nozzle_jacobian_TP.
Mat3 nozzle_jacobian_TB(const BoomGeometry& g, const Vec3& q) noexcept;

/// The exact massless mapping: the force [N, TB] the ownship receives at the nozzle when the
/// joint loads `loads` act on a massless boom at q, F = J^-T (tau_theta, tau_psi, F_x)
/// (virtual work: a massless boom is in equilibrium, J^T F_on_boom + loads = 0, and the ownship
/// gets -F_on_boom).
Vec3 massless_tip_force_TB(const BoomGeometry& g, const Vec3& q, const JointLoads& loads) noexcept;

/// Joint coordinates of a boom whose tube is at R_TB_BM_now and whose nozzle is at
/// p_TB_nozzle_now [m, from the tanker CG]: angles from the direction of x_BM, x from the nozzle's
/// distance along x_BM. Rates from the angular velocity of BM relative to the tanker, w_TB_rel
/// [rad/s, TB], and the nozzle velocity relative to the tanker frame, v_TB_rel_nozzle [m/s, TB]:
/// theta_dot = w . pitch axis, psi_dot = w . k_yaw (orthogonal in a gimbal), x_dot = -v . x_BM.
/// rot = geometry_rotations(g), worked out once by the caller (every substep reads the state).
JointState joint_state_from_boom(const BoomGeometry& g, const GeometryRotations& rot,
                                 const Mat3& R_TB_BM_now, const Vec3& p_TB_nozzle_now,
                                 const Vec3& w_TB_rel, const Vec3& v_TB_rel_nozzle) noexcept;

/// Joint coordinates that put the nozzle at the point p_TB [m, from the tanker CG] moving at
/// v_TB_rel [m/s, TB] relative to the tanker frame (coordinates_from_nozzle; used to fly the
/// nozzle to the UARRSI).
JointState joint_state_of_point(const BoomGeometry& g, const GeometryRotations& rot,
                                const Vec3& p_TB, const Vec3& v_TB_rel) noexcept;

/// Gimbal residual: pitch axis . z_BM, zero for a pitch-outer gimbal (the yaw axis stays
/// orthogonal to the pitch axis). A diagnostic for the Bullet joint.
double gimbal_residual(const GeometryRotations& rot, const Mat3& R_TB_BM_now) noexcept;

}  // namespace aar::boom
