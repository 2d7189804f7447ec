#pragma once
/// @file latched_modes.hpp
/// The ownship held by the boom, linearised about its latched start, its modes named by what they
/// move, and their sensitivities to the boom's nine tuning parameters (docs/boom-model.md,
/// "Latched modes").
///
/// The system is the one a run integrates from a latched start with the controls held: the
/// flight model of aar/aircraft/flight_model.hpp with the scenario's force switches, the tanker's
/// wake sampled on the tanker as it is at t = 0, and the boom's loads from the plugin's pure query
/// PluginModel::initial_loads_OB (fully ramped), both through the hooks the Simulation trimmed the
/// start with (Simulation::start_trim_spec). The tanker flies straight and level at a constant
/// velocity, so the boom's loads and the wake depend on the ownship's position relative to it: the
/// state's position is the CG's from the tanker CG, in TB axes.

#include <Eigen/Dense>
#include <array>
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "aar/aircraft/linear_model.hpp"
#include "aar/aircraft/trim.hpp"
#include "aar/core/frames.hpp"
#include "aar/scenario/scenario.hpp"

namespace boomsim {

/// What a latched mode moves: the CG along the boom (the telescope's axis), across it in the boom's
/// vertical plane, sideways, and the ownship's pitch, roll and yaw (each angle weighed by the
/// radius of gyration about its axis: the shares are those of the mode's kinetic energy).
enum class Motion { kSurge, kHeave, kLateral, kPitch, kRoll, kYaw };
inline constexpr int kMotionCount = 6;
/// "surge", "heave", ... (the keys of the JSON's shares).
const char* motion_key(Motion m);
/// "the CG along the boom (the telescope)", ... (what the coordinate moves, for people).
const char* motion_description(Motion m);

/// The latched system linearised: dy' = A dy about y0.
struct LatchedLinearModel {
  /// State order: u v w [m/s, OB, ground-relative], p q r [rad/s], phi theta psi [rad],
  /// p_TB_cg x y z [m, the CG from the tanker CG, TB], then the engines' spools [-].
  Eigen::MatrixXd A;
  Eigen::VectorXd y0;
  std::vector<std::string> state_names;
  aar::OwnshipControls u0;  ///< the controls, held
  Eigen::MatrixXd motion;   ///< kMotionCount x n: the six motions of a state perturbation
  int first_spool = 0;      ///< index of the first spool state
  /// y' at y0 (u' v' w' [m/s^2], p' q' r' [rad/s^2]): zero at an exact equilibrium.
  aar::Vec3 residual_linear_mps2 = aar::Vec3::Zero();
  aar::Vec3 residual_angular_radps2 = aar::Vec3::Zero();
  aar::Vec3 p_TB_uarrsi_m = aar::Vec3::Zero();  ///< the UARRSI at y0, from the tanker CG, TB
  /// The boom's axes in TB: up the boom (pivot minus nominal nozzle), across it in its vertical
  /// plane (down and forward), sideways (right).
  aar::Vec3 e_TB_along = aar::Vec3::UnitX(), e_TB_across = aar::Vec3::UnitZ(),
            e_TB_lateral = aar::Vec3::UnitY();
};

/// One mode of the latched system.
struct LatchedMode {
  aar::Mode mode;                          ///< name, eigenvalue (Im >= 0), wn, zeta, period, tau
  bool engine = false;                     ///< an engine's spool lag (and what it drags along)
  std::array<double, kMotionCount> share;  ///< of the eigenvector's motion, summing to 1
  Eigen::VectorXcd motion;                 ///< the motions, unit norm (tracking across changes)
  std::vector<std::string> spools;         ///< for an engine mode, the spools it moves
};

/// d ln(wn)/d ln(p) and d ln(zeta)/d ln(p) of one mode for one tuning parameter: per cent per per
/// cent.
struct ModeSensitivity {
  double wn_pct_per_pct = 0.0;
  double zeta_pct_per_pct = 0.0;
};

/// One of the nine tuning parameters as the sensitivity saw it.
struct SensitivityParameter {
  std::string name;  ///< "K_x" (the paper's)
  std::string key;   ///< "boom.K_x_N_per_m" (the scenario's)
  std::string unit;
  double value = 0.0;
  std::string note;  ///< why it moves nothing, when it cannot
};

/// What `boomsim modes` reports for a latched start.
struct LatchedModes {
  std::string boom_model;  ///< the plugin's model_name()
  aar::TrimResult trim;    ///< the start's trim (Simulation::start_trim)
  LatchedLinearModel linear;
  std::vector<LatchedMode> modes;
  std::vector<std::string> notes;
  /// With --sensitivity: the nine parameters and, for every mode, one entry each.
  std::vector<SensitivityParameter> parameters;
  std::vector<std::vector<ModeSensitivity>> sensitivity;  ///< [mode][parameter]
  double relative_step = 0.0;                             ///< dp / p of the central differences
};

/// True when the scenario starts latched with the boom pulling (boom.initial_state: latched, a
/// model with loads, forces.boom): the system latched_modes() linearises.
bool starts_latched(const aar::ScenarioSpec& spec);

/// Linearises the latched start of `spec` and names its modes; with `sensitivity` also their
/// sensitivities to the nine tuning parameters (each perturbed by +-relative_step through the
/// scenario's own `boom.<key>` override, the start re-trimmed, the modes tracked by eigenvalue and
/// eigenvector). Throws aar::InputError for a scenario that does not start latched, or whose
/// tanker does not fly straight.
LatchedModes latched_modes(const aar::ScenarioSpec& spec, bool sensitivity);

/// The modes of a linear latched model, named (exposed for the tests).
std::vector<LatchedMode> name_latched_modes(const LatchedLinearModel& lm);

/// Index in `candidates` of the mode that is `m` after a small change: the same kind (real or
/// oscillatory), the nearest eigenvalue and the most parallel motion; -1 if none is left.
int track_mode(const LatchedMode& m, const std::vector<LatchedMode>& candidates,
               const std::vector<bool>& taken);

/// The text `boomsim modes` prints for a latched start (modes, and the sensitivity tables when
/// computed).
std::string format_latched_modes(const LatchedModes& r);

}  // namespace boomsim
