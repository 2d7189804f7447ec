#pragma once
/// @file boom_kinematics.hpp
/// The boom's generalised coordinates (theta, psi, x) and their rates from where the nozzle is.
///
/// Frames (docs/boom-model.md has the figure):
/// - TP: tanker-fixed, origin at the pivot. x points *up the nominal boom, from the nozzle towards
///   the pivot* (forward and up), y is the tanker's lateral axis turned by the nominal azimuth
///   (right), z completes (down and forward). R_TP_TB = dcm_2(elev0) * dcm_3(-azim0).
/// - TR: boom-fixed (the telescoping tube), origin at the nozzle, x up the boom towards the pivot.
///   Pitch-outer gimbal: the boom is TP turned about TP's y axis by +theta, then about the boom's
///   own z axis by -psi, so R_TP_TR = dcm_2(-theta) * dcm_3(psi) and the nozzle sits at
///   p_TP = L (-cos(theta) cos(psi), sin(psi), sin(theta) cos(psi)), L = L_full - x.
///   theta > 0: nozzle lower (more elevation); psi > 0: nozzle to the right; x > 0: boom pushed in.
/// - OR: ownship-fixed at the UARRSI, R_OB_OR = dcm_2(theta_B).
/// Rates are relative to the tanker frame (TB), so a steady turn flown in formation gives zero.

#include "aar/boom/model/boom_params.hpp"

namespace aar::boom {

/// The tanker's kinematic state (a plain copy of what the engine's aar::TankerState holds).
struct TankerKinematics {
  Vec3 p_W_m = Vec3::Zero();       ///< tanker CG [m], W
  Vec3 v_W_mps = Vec3::Zero();     ///< tanker CG velocity [m/s], W
  Mat3 R_W_TB = Mat3::Identity();  ///< attitude
  Vec3 w_TB_radps = Vec3::Zero();  ///< angular velocity of TB relative to W [rad/s], TB axes
};

/// The ownship's kinematic state.
struct OwnshipKinematics {
  Vec3 p_W_m = Vec3::Zero();       ///< CG [m], W
  Vec3 v_W_mps = Vec3::Zero();     ///< CG velocity [m/s], W
  Mat3 R_W_OB = Mat3::Identity();  ///< attitude
  Vec3 w_OB_radps = Vec3::Zero();  ///< body rates [rad/s], OB
};

struct BoomCoordinates {
  double theta_rad = 0.0;  ///< boom pitch from nominal [rad], + nozzle down
  double psi_rad = 0.0;    ///< boom yaw from nominal [rad], + nozzle right
  double x_m = 0.0;        ///< retraction from full extension [m], + pushed in
  double theta_dot_radps = 0.0;
  double psi_dot_radps = 0.0;
  double x_dot_mps = 0.0;
  double length_m = 0.0;                ///< pivot to nozzle, L = L_full - x [m]
  double elevation_rad = 0.0;           ///< boom angle below the TB x-y plane [rad]
  double azimuth_rad = 0.0;             ///< boom azimuth in TB, + nozzle right [rad]
  Vec3 p_TP_nozzle_m = Vec3::Zero();    ///< nozzle from the pivot [m], TP
  Vec3 v_TP_nozzle_mps = Vec3::Zero();  ///< nozzle velocity relative to the tanker [m/s], TP
  Mat3 R_TP_TR = Mat3::Identity();      ///< boom attitude
};

/// R_TB_TP of the nominal boom frame.
Mat3 R_TB_TP(const BoomGeometry& g) noexcept;

/// The geometry's constant rotations, worked out once: R_TB_TP costs two sine-cosine pairs and a
/// product, R_OB_OR one pair, and a latched substep needs them five times. Every function below
/// that takes only a BoomGeometry works them out itself; its overload taking GeometryRotations as
/// well gives the same result bit for bit (same values, same operations), and is what
/// AnalyticalBoom calls every substep.
struct GeometryRotations {
  Mat3 R_TB_TP = Mat3::Identity();  ///< R_TB_TP(g)
  Mat3 R_OB_OR = Mat3::Identity();  ///< dcm_2(theta_B), the paper's R2'
};
GeometryRotations geometry_rotations(const BoomGeometry& g) noexcept;
/// R_TP_TR of the boom at (theta, psi): dcm_2(-theta) * dcm_3(psi).
Mat3 R_TP_TR(double theta_rad, double psi_rad) noexcept;
/// The same from the angles' sines and cosines (no trigonometry).
Mat3 R_TP_TR_from_sines(double sin_theta, double cos_theta, double sin_psi,
                        double cos_psi) noexcept;
/// Nozzle position from the pivot [m, TP] for given coordinates (the forward map).
Vec3 p_TP_nozzle(const BoomGeometry& g, double theta_rad, double psi_rad, double x_m) noexcept;
/// The boom's one forward map, which both boom models use: its attitude R_TB_TR = R_TB_TP(g)
/// R_TP_TR(theta, psi) at the coordinates (theta, psi).
Mat3 R_TB_TR(const BoomGeometry& g, double theta_rad, double psi_rad) noexcept;
/// Nozzle position from the tanker CG [m, TB]: p_TB_pivot + R_TB_TP p_TP_nozzle.
Vec3 p_TB_nozzle(const BoomGeometry& g, double theta_rad, double psi_rad, double x_m) noexcept;
/// J = d p_TP_nozzle / d(theta, psi, x) [m/rad, m/rad, -], columns in TP: L cos(psi) z_TR,
/// L y_TR and x_TR (L = L_full - x).
Mat3 nozzle_jacobian_TP(const BoomGeometry& g, double theta_rad, double psi_rad,
                        double x_m) noexcept;
/// The coordinates at (theta, psi, x) with their rates, every derived field filled from them
/// (the forward map; coordinates_from_nozzle is its inverse).
BoomCoordinates coordinates_at(const BoomGeometry& g, const GeometryRotations& rot,
                               double theta_rad, double psi_rad, double x_m, double theta_dot_radps,
                               double psi_dot_radps, double x_dot_mps) noexcept;
/// Coordinates and rates from the nozzle's position and tanker-relative velocity in TP.
BoomCoordinates coordinates_from_nozzle(const BoomGeometry& g, const Vec3& p_TP_nozzle_m,
                                        const Vec3& v_TP_nozzle_mps) noexcept;
BoomCoordinates coordinates_from_nozzle(const BoomGeometry& g, const GeometryRotations& rot,
                                        const Vec3& p_TP_nozzle_m,
                                        const Vec3& v_TP_nozzle_mps) noexcept;

/// The ownship UARRSI's position from the pivot [m, TP] and its velocity relative to the tanker
/// frame [m/s, TP] (transport term w_TB x r removed).
struct UarrsiRelative {
  Vec3 p_TP_m = Vec3::Zero();
  Vec3 v_TP_mps = Vec3::Zero();
};
UarrsiRelative uarrsi_relative(const BoomGeometry& g, const TankerKinematics& tanker,
                               const OwnshipKinematics& ownship) noexcept;
UarrsiRelative uarrsi_relative(const BoomGeometry& g, const GeometryRotations& rot,
                               const TankerKinematics& tanker,
                               const OwnshipKinematics& ownship) noexcept;

/// Coordinates with the nozzle at the ownship UARRSI (the latched boom).
BoomCoordinates latched_coordinates(const BoomGeometry& g, const TankerKinematics& tanker,
                                    const OwnshipKinematics& ownship) noexcept;
BoomCoordinates latched_coordinates(const BoomGeometry& g, const GeometryRotations& rot,
                                    const TankerKinematics& tanker,
                                    const OwnshipKinematics& ownship) noexcept;
/// Coordinates of the free boom, held at its nominal position (theta = psi = 0, x = nominal_x).
BoomCoordinates free_coordinates(const BoomGeometry& g) noexcept;

/// Where the boom is, for drawing it or checking clearances: in the tanker's body axes from its
/// CG (TB) and in W.
struct BoomPose {
  Vec3 p_TB_pivot_m = Vec3::Zero();    ///< the pivot [m], TB
  Mat3 R_TB_TR = Mat3::Identity();     ///< the boom's attitude (TR x up the boom, to the pivot)
  Vec3 p_TB_nozzle_m = Vec3::Zero();   ///< the nozzle [m], TB
  Vec3 p_TB_contact_m = Vec3::Zero();  ///< the contact point: the free boom's nominal nozzle, TB
  Vec3 p_W_pivot_m = Vec3::Zero();     ///< the same in W [m]
  Mat3 R_W_TR = Mat3::Identity();
  Vec3 p_W_nozzle_m = Vec3::Zero();
  Vec3 p_W_contact_m = Vec3::Zero();
};
/// The pose of the boom at coordinates q (the nozzle at q.p_TP_nozzle_m, the attitude
/// q.R_TP_TR) on this tanker.
BoomPose boom_pose(const BoomGeometry& g, const GeometryRotations& rot, const BoomCoordinates& q,
                   const TankerKinematics& tanker) noexcept;

}  // namespace aar::boom
