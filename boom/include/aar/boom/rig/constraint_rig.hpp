#pragma once
/// @file constraint_rig.hpp
/// A latched test rig for the constraint boom, shared by its tests, the convergence table
/// (build/constraint_convergence) and the benchmark: a kinematic tanker (static, straight and
/// level, or in a coordinated turn), the boom at its trim, and a free 65 t ownship (no aero, no
/// engines) latched at the nozzle, driven by a prescribed "hold" wrench (its weight and the
/// formation acceleration, and the trim boom load) plus step excitations in OB.
/// Each substep it compares the force through the spherical joint with the exact massless
/// reference J^-T tau for the same state and loads (constraint_geometry.hpp).

#include <memory>
#include <vector>

#include "aar/boom/constraint/constraint_boom.hpp"
#include "aar/dynamics/world.hpp"

namespace aar::boom {

enum class TankerMotion {
  kStatic,    ///< at rest at the origin (a uniformly moving frame is inertial)
  kStraight,  ///< straight and level north at speed_mps
  kTurn,      ///< coordinated level turn to the right at speed_mps and bank_rad
};

/// Prescribed tanker path starting at the origin heading north at t = 0.
TankerPath tanker_path(TankerMotion motion, double speed_mps, double bank_rad, double g_mps2);

/// A step force on the ownship in OB [N] switched on at t_s.
struct ExcitationStep {
  double t_s = 0.0;
  Vec3 F_OB_N = Vec3::Zero();
};

struct RigParams {
  double rate_hz = 240.0;       ///< internal physics rate [Hz]
  double boom_mass_kg = 800.0;  ///< total boom mass (tube 5/8, telescope 3/8) [kg]
  BoomGeometry geometry;        ///< where the boom is mounted and its nominal angles
  BoomTuning tuning;
  TankerMotion motion = TankerMotion::kStatic;
  double speed_mps = 208.1;
  double bank_rad = 0.4363323129985824;  ///< 25 deg
  double gravity_mps2 = 9.80665;
  /// Hold the ownship in formation (weight, formation acceleration, trim boom load, gyroscopic
  /// torque of the formation rotation). Off: no external load at all (energy tests).
  bool hold_wrench = true;
  std::vector<ExcitationStep> steps;
  Vec3 dv_W_ownship_mps = Vec3::Zero();  ///< initial velocity perturbation of the ownship [m/s], W
  Vec3 dw_OB_ownship_radps = Vec3::Zero();       ///< initial body-rate perturbation [rad/s]
  SolverKind solver = SolverKind::kMlcpDantzig;  ///< kSequentialImpulse only for comparison
  int solver_iterations = 10;                    ///< PGS iterations (MLCP is direct)
  bool latched = true;                           ///< start latched
  double latch_t_s =
      -1e9;  ///< latch time for the ramp when latched at the start [s] (default: ramp complete)
  Vec3 dp_TB_ownship_m =
      Vec3::Zero();  ///< initial position offset of the ownship from formation [m], TB
};

/// Surge, heave and sway steps (2 kN at 1 s, 1 kN down at 3 s, 1 kN right at 5 s).
std::vector<ExcitationStep> standard_excitation();

struct RigStats {
  std::int64_t substeps = 0;
  double sum_err2 = 0.0;  ///< sum of |F_joint - F_ref|^2 [N^2]
  double sum_ref2 = 0.0;  ///< sum of |F_ref|^2 [N^2]
  double max_err_N = 0.0;
  double max_drift_m = 0.0;
  bool finite = true;
  /// RMS relative force error sqrt(sum_err2 / sum_ref2).
  double force_rms_rel() const;
};

class ConstraintRig {
 public:
  explicit ConstraintRig(const RigParams& p);
  ~ConstraintRig();
  /// Runs for duration_s of simulated time, accumulating stats.
  void run(double duration_s);

  const RigStats& stats() const { return stats_; }
  World& world() { return *world_; }
  ConstraintBoom& boom() { return *boom_; }
  RigidBody& ownship() { return *ownship_; }
  const RigParams& params() const { return params_; }
  /// The ownship's nominal formation state at t (UARRSI at the nominal nozzle; velocity: the chord
  /// of the formation path over the substep before t).
  RigidBodyState formation_state(double t_s) const;
  /// Kinetic energy of the ownship [J], W.
  double ownship_kinetic_energy_J() const;
  /// Extra per-substep hook for tests (after the rig's own bookkeeping).
  std::function<void(const ConstraintBoomSubstep&)> on_substep;
  /// External force [N, W] the rig applied to the ownship in the last substep (hold + steps).
  const Vec3& last_F_W_external() const { return last_F_W_ext_; }

  static Vec3 uarrsi_OB() { return Vec3(10.8, 0.0, -2.0); }
  static MassProperties ownship_mass();

 private:
  class Driver;
  RigParams params_;
  TankerPath path_;
  std::unique_ptr<World> world_;
  RigidBody* ownship_ = nullptr;
  std::unique_ptr<ConstraintBoom> boom_;
  std::unique_ptr<Driver> driver_;
  Vec3 p_TB_ownship_;  ///< formation position of the ownship CG [m], TB
  Vec3 F_TB_trim_;     ///< boom load on the ownship at trim [N], TB
  Vec3 last_F_W_ext_ = Vec3::Zero();
  RigStats stats_;
};

}  // namespace aar::boom
