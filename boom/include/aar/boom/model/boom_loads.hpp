#pragma once
/// @file boom_loads.hpp
/// The paper's boom loads (section 3.3) as pure functions, every stage inspectable.

#include "aar/boom/model/boom_kinematics.hpp"

namespace aar::boom {

/// Pivot torques and telescope force, the paper's spring-dampers:
/// tau_theta = -K_rtheta theta - B_rtheta theta_dot, tau_psi = -K_rpsi psi - B_rpsi psi_dot,
/// F_x = -K_x x - B_x x_dot (generalised forces on the ownship side, [N m], [N m], [N]).
struct GeneralisedForces {
  double tau_theta_Nm = 0.0;
  double tau_psi_Nm = 0.0;
  double F_x_N = 0.0;
};
/// The paper's three spring-dampers (section 3.3), the one law of both boom models:
/// tau_theta = -K_rtheta theta - B_rtheta theta_dot, tau_psi likewise, F_x = -K_x x - B_x x_dot
/// (before the ramp).
GeneralisedForces spring_damper_law(const BoomTuning& t, double theta_rad, double theta_dot_radps,
                                    double psi_rad, double psi_dot_radps, double x_m,
                                    double x_dot_mps) noexcept;
/// spring_damper_law on the analytical coordinates.
GeneralisedForces generalised_forces(const BoomParams& p, const BoomCoordinates& q) noexcept;

/// d_b [m]: the current length L(x) (default) or the paper's constant.
double lever_length(const BoomParams& p, const BoomCoordinates& q) noexcept;

/// Nozzle force on the ownship [N], TR: (F_x, tau_psi/d_b, tau_theta/d_b) (paper) or
/// (F_x, tau_psi/L, tau_theta/(L cos psi)) (exact, J^-T tau of the pitch-outer gimbal, with the
/// current length L whatever the length model).
Vec3 F_TR_from_generalised(const BoomParams& p, const BoomCoordinates& q,
                           const GeneralisedForces& gf) noexcept;

/// R_OR_TR from the frame chain R_OR_OB R_OB_W R_W_TB R_TB_TP R_TP_TR.
Mat3 R_OR_TR_chain(const BoomGeometry& g, const Mat3& R_W_TB, const Mat3& R_W_OB,
                   const Mat3& R_TP_TR) noexcept;
Mat3 R_OR_TR_chain(const GeometryRotations& rot, const Mat3& R_W_TB, const Mat3& R_W_OB,
                   const Mat3& R_TP_TR) noexcept;
/// The paper's route from the chain to [R321]: its 3-2-1 angles (psi_e, theta_e, phi_e), then
/// dcm_321 of them. The same matrix but for rounding, away from theta_e = +-90 deg where the angles
/// lose the roll-yaw split; boom_loads uses the chain itself, and the relative angles are
/// euler_321(BoomLoads::R_OR_TR) wherever they are wanted.
Mat3 R_OR_TR_paper_route(const Mat3& R_OR_TR) noexcept;

/// Moments about the CG [N m, OB] of the nozzle force, per moment_model.
/// Paper: M_x = 0, M_y = F_ORx dx_loa - F_ORz dz_loa, M_z = F_ORy sqrt(dx^2 + dz^2), with the
/// lines of action dx_loa = r_OR,z and dz_loa = r_OR,x (OR components of r = p_OB_uarrsi).
Vec3 M_OB_paper(const BoomGeometry& g, const Vec3& F_OR_N) noexcept;
Vec3 M_OB_paper(const BoomGeometry& g, const GeometryRotations& rot, const Vec3& F_OR_N) noexcept;
/// Exact: r x F_OB.
Vec3 M_OB_exact(const BoomGeometry& g, const Vec3& F_OB_N) noexcept;

/// Everything the analytical boom computes for one state (before the ramp).
struct BoomLoads {
  BoomCoordinates coordinates;
  GeneralisedForces generalised;
  double d_b_m = 0.0;
  Vec3 F_TR_N = Vec3::Zero();       ///< nozzle force on the ownship, TR
  Mat3 R_OR_TR = Mat3::Identity();  ///< the chain R_OR_TR_chain; its angles: euler_321(R_OR_TR)
  Vec3 F_OR_N = Vec3::Zero();       ///< R_OR_TR F_TR
  Vec3 F_OB_N = Vec3::Zero();       ///< R2'(theta_B) F_OR
  Vec3 M_OB_Nm = Vec3::Zero();      ///< about the CG, per moment_model
};

/// The loads for given coordinates (the nozzle wherever q says) and attitudes.
BoomLoads boom_loads(const BoomParams& p, const BoomCoordinates& q, const Mat3& R_W_TB,
                     const Mat3& R_W_OB) noexcept;
/// The same with the geometry's rotations worked out already (rot =
/// geometry_rotations(p.geometry)).
BoomLoads boom_loads(const BoomParams& p, const GeometryRotations& rot, const BoomCoordinates& q,
                     const Mat3& R_W_TB, const Mat3& R_W_OB) noexcept;
/// The loads of the latched boom (nozzle at the UARRSI).
BoomLoads latched_loads(const BoomParams& p, const TankerKinematics& tanker,
                        const OwnshipKinematics& ownship) noexcept;
BoomLoads latched_loads(const BoomParams& p, const GeometryRotations& rot,
                        const TankerKinematics& tanker, const OwnshipKinematics& ownship) noexcept;

/// Ramp coefficient (section 3.4): init at t = 0 after latch, rising linearly to 1 at t_rmp, 1
/// after; 0 before latch (t < 0). t_rmp = 0 gives 1 at once.
double ramp(double init, double t_rmp_s, double t_since_latch_s) noexcept;

}  // namespace aar::boom
