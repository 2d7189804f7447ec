#pragma once
/// @file boom_params.hpp
/// Everything that defines an analytical boom: the paper's nine tuning parameters, the geometry,
/// the envelope, the latch settings and the modelling options. Plain data, SI and radians; the
/// defaults are docs/references.md §6 (docs/boom-model.md lists each with its source).

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include "aar/boom/model/boom_frames.hpp"

namespace aar::boom {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDeg = kPi / 180.0;

/// Which boom length d_b divides the pivot torques (paper section 3.3).
enum class LengthModel {
  kCurrent,   ///< d_b = L(x) = L_full - x, the pivot-to-nozzle distance now (default)
  kConstant,  ///< the paper's constant "total length" d_b = constant_length_m (paper tip forces
              ///< only: TipForceModel::kExact with it is refused)
};
/// How the pivot torques become nozzle forces.
enum class TipForceModel {
  kPaper,  ///< F_TRy = tau_psi / d_b, F_TRz = tau_theta / d_b (default, the paper)
  kExact,  ///< massless boom, F = J^-T (tau_theta, tau_psi, F_x) with the current length L:
           ///< F_TRy = tau_psi / L, F_TRz = tau_theta / (L cos psi); needs LengthModel::kCurrent
};
/// How the nozzle force becomes a moment about the ownship CG.
enum class MomentModel {
  kPaper,  ///< the paper's lines of action: M_x = 0, yaw arm sqrt(dx^2 + dz^2)
  kExact,  ///< r x F with r = p_OB_uarrsi (default)
};

struct BoomGeometry {
  Vec3 p_TB_pivot_m{-24.5, 0.0, 0.0};          ///< boom pivot from the tanker CG [m], TB
  double nominal_elevation_rad = 30.0 * kDeg;  ///< nominal boom angle below the TB x-y plane
  double nominal_azimuth_rad = 0.0;            ///< nominal boom azimuth, + = nozzle to the right
  double full_length_m = 17.0;                 ///< pivot to nozzle at full extension (x = 0) [m]
  double telescope_travel_m = 6.0;             ///< x range [0, travel] [m]
  double nominal_x_m = 2.5;                    ///< retraction of the free boom [m]
  /// Pitch angle of OB relative to OR [rad]: R_OB_OR = dcm_2(theta_B) (the paper's R2'). OR's x
  /// axis points up the boom towards the tanker, so with the ownship level behind a level tanker
  /// and a 30 deg boom, OB is OR pitched *down* by 30 deg: theta_B = -30 deg.
  double theta_B_rad = -30.0 * kDeg;
  Vec3 p_OB_uarrsi_m{10.8, 0.0, -2.0};  ///< UARRSI from the ownship CG [m], OB
};

struct BoomEnvelope {
  double elevation_min_rad = 20.0 * kDeg;  ///< disconnect below this elevation
  double elevation_max_rad = 40.0 * kDeg;  ///< disconnect above this elevation
  double azimuth_max_rad = 15.0 * kDeg;    ///< disconnect when |azimuth| exceeds this (hard limit)
  /// Disconnect when pivot-to-nozzle is shorter [m]; in [L_full - travel, nominal length).
  double length_min_m = 11.0;
  /// Disconnect when longer [m]; in (nominal length, L_full]: the telescope reaches no further.
  double length_max_m = 17.0;
};

/// The largest values of the latch settings that make physical sense; validation_error() and the
/// scenario reader (boom_yaml.cpp) both refuse anything beyond them.
inline constexpr double kMaxCaptureRadius_m = 1.0;      ///< the nozzle in the receptacle's mouth
inline constexpr double kMaxCaptureHysteresis_m = 1.0;  ///< likewise
inline constexpr double kMaxCaptureSpeed_mps = 5.0;     ///< well beyond any contact a boom survives
/// How far the envelope's lengths may pass the boom's reach ([L_full - travel, L_full]) or a
/// constant d_b lie outside it [m]: the 1 mm within which a mesh's lengths count as agreeing.
inline constexpr double kLengthTolerance_m = 1e-3;

struct LatchParams {
  double capture_radius_m = 0.25;      ///< nozzle-to-UARRSI distance for contact [m], (0, 1]
  double capture_hysteresis_m = 0.05;  ///< contact is lost only beyond radius + this [m], [0, 1]
  /// No contact when the UARRSI moves faster than this relative to the free nozzle [m/s], (0, 5]:
  /// the magnitude of the relative velocity, whatever its direction (closing, sideways, opening).
  double max_closure_rate_mps = 1.5;
  double nozzle_load_limit_N = 1.0e5;  ///< disconnect when |applied nozzle force| exceeds [N], > 0
  double rearm_delay_s = 5.0;          ///< time in `disconnect` before contact is possible [s]
  double latch_time_s = 0.2;           ///< time in `contact` before the latches close [s]
};

struct BoomOptions {
  LengthModel length_model = LengthModel::kCurrent;
  /// d_b for LengthModel::kConstant [m], within the boom's reach [L_full - travel, L_full].
  double constant_length_m = 14.5;
  TipForceModel tip_force_model = TipForceModel::kPaper;
  MomentModel moment_model = MomentModel::kExact;
};

/// The nine tuning parameters of the paper (tables 2 and 3): the three spring-dampers and the
/// ramp. Each field is named as its scenario key, unit included. Shared by both boom models.
struct BoomTuning {
  double K_rtheta_Nm_per_rad = 0.0;     ///< pitch spring at the pivot [N m/rad], >= 0
  double B_rtheta_Nms_per_rad = 2.0e6;  ///< pitch damper at the pivot [N m s/rad], >= 0
  double K_rpsi_Nm_per_rad = 0.0;       ///< yaw spring at the pivot [N m/rad], >= 0
  double B_rpsi_Nms_per_rad = 2.0e6;    ///< yaw damper at the pivot [N m s/rad], >= 0
  double K_x_N_per_m = 2.0e3;           ///< telescope spring [N/m], >= 0
  double B_x_Ns_per_m = 1.5e4;          ///< telescope damper [N s/m], >= 0
  double F_rmpinit = 0.25;              ///< force ramp value at latch, [0, 1]
  double M_rmpinit = 0.25;              ///< moment ramp value at latch, [0, 1]
  double t_rmp_s = 2.0;                 ///< ramp duration [s], >= 0 (0: no ramp)
};

/// The boom's parameters.
struct BoomParams {
  BoomTuning tuning;
  BoomGeometry geometry;
  BoomEnvelope envelope;
  LatchParams latch;
  BoomOptions options;
};

/// One of the nine tuning parameters: its name in the paper and the C API, its scenario key (the
/// field's name in BoomTuning, the key of PluginInstance::set_parameter too), its unit, the range
/// tuning_problem accepts, and the field. SI units.
struct TuningParameter {
  std::string_view name;  ///< "K_rtheta", as in the paper and aar_boom_params
  std::string_view key;   ///< "K_rtheta_Nm_per_rad", as in the scenario's boom section
  std::string_view unit;  ///< "N m/rad" ("1" for a pure number)
  double min;             ///< the accepted range, closed (max: +infinity for no bound)
  double max;
  double BoomTuning::*field;  ///< &BoomTuning::K_rtheta_Nm_per_rad
};
inline constexpr double kNoUpperBound = std::numeric_limits<double>::infinity();
/// The nine, in the paper's order (K_rtheta, B_rtheta, K_rpsi, B_rpsi, K_x, B_x, F_rmpinit,
/// M_rmpinit, t_rmp).
inline constexpr std::array<TuningParameter, 9> kTuningParameters = {{
    {"K_rtheta", "K_rtheta_Nm_per_rad", "N m/rad", 0.0, kNoUpperBound,
     &BoomTuning::K_rtheta_Nm_per_rad},
    {"B_rtheta", "B_rtheta_Nms_per_rad", "N m s/rad", 0.0, kNoUpperBound,
     &BoomTuning::B_rtheta_Nms_per_rad},
    {"K_rpsi", "K_rpsi_Nm_per_rad", "N m/rad", 0.0, kNoUpperBound, &BoomTuning::K_rpsi_Nm_per_rad},
    {"B_rpsi", "B_rpsi_Nms_per_rad", "N m s/rad", 0.0, kNoUpperBound,
     &BoomTuning::B_rpsi_Nms_per_rad},
    {"K_x", "K_x_N_per_m", "N/m", 0.0, kNoUpperBound, &BoomTuning::K_x_N_per_m},
    {"B_x", "B_x_Ns_per_m", "N s/m", 0.0, kNoUpperBound, &BoomTuning::B_x_Ns_per_m},
    {"F_rmpinit", "F_rmpinit", "1", 0.0, 1.0, &BoomTuning::F_rmpinit},
    {"M_rmpinit", "M_rmpinit", "1", 0.0, 1.0, &BoomTuning::M_rmpinit},
    {"t_rmp", "t_rmp_s", "s", 0.0, kNoUpperBound, &BoomTuning::t_rmp_s},
}};
/// The tuning parameter with this scenario key, or null.
const TuningParameter* tuning_parameter_by_key(std::string_view key) noexcept;
/// The tuning parameter with this field name or, failing that, this scenario key; or null.
const TuningParameter* tuning_parameter_by_name_or_key(std::string_view name) noexcept;

/// A parameter value that makes no sense: the field (as named in BoomParams, e.g.
/// "latch.capture_radius_m"), the value found and what was expected.
struct ParamsProblem {
  std::string field;
  std::string found;
  std::string expected;
  std::string message() const;  ///< "<field>: found <found>, expected <expected>"
};

/// Checks the nine against their declared ranges (kTuningParameters); the first problem found
/// (the field named as in the paper, "K_x"), or nullopt.
std::optional<ParamsProblem> tuning_problem(const BoomTuning& t);
/// Checks every field; the first problem found, or nullopt when every value is valid.
std::optional<ParamsProblem> first_problem(const BoomParams& p);
/// first_problem()'s message, or "" when valid.
std::string validation_error(const BoomParams& p);

}  // namespace aar::boom
