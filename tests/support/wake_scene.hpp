#pragma once
// A test fixture for the wake acceptance tests that need the ownship's aero (integration):
// the reference tanker (KC-30A straight and level, FL250, 280 KCAS, heading north) as a kinematic
// body, its committed wake table, an ownship rigid body at a chosen place behind it, and the wake
// action writing an Airflow, wired in the engine's order. The aero, engine and pilot actions are
// for the caller to add (after `wake`), reading `airflow`.
//
//   aar::test::WakeScene scene(mass_properties, aar::test::reference_contact_p_TB());
//   MyAero aero(scene.airflow, *scene.ownship);   // reads scene.airflow in its apply()
//   scene.world.add_action(&aero);
//   scene.world.step_substeps(240);
//   scene.monitor: per-substep wake changes and the table's bound on them.

#include <cmath>
#include <memory>
#include <vector>

#include "aar/aircraft/airflow.hpp"
#include "aar/dynamics/mass_properties.hpp"
#include "aar/dynamics/rigid_body.hpp"
#include "aar/dynamics/world.hpp"
#include "aar/tanker/kinematic_tanker.hpp"
#include "aar/tanker/tanker_path.hpp"
#include "aar/wake/wake_field.hpp"
#include "aar/wake/wake_loads.hpp"

namespace aar::test {

/// Receiver CG at contact [m] from the tanker CG, tanker body axes (docs/references.md §4.3).
inline Vec3 reference_contact_p_TB() {
  return Vec3(-47.9, 0.0, 9.3);
}
/// The nominal contact point [m from the tanker CG, TB]: the nozzle of the boom at its pivot
/// (-24.5, 0, 0), 30 deg below the tanker's horizontal, 14.5 m long (docs/references.md §6):
/// 12.557 m aft of the pivot and 7.25 m below it.
inline Vec3 reference_nozzle_p_TB() {
  return Vec3(-24.5 - 14.5 * std::sqrt(3.0) / 2.0, 0.0, 14.5 / 2.0);
}
/// The reference tanker's path: straight and level, FL250, 280 KCAS (TAS from ISA), north.
TankerPathParams reference_tanker_path();
/// Sampling points of an E-7A / 737-700 class receiver [m from the CG, OB]: span 34.31 m, nose
/// 16.3 m ahead, tips 2 m aft, tail 17 m aft, fin top 18 m aft and 7 m up (rough geometry).
std::vector<WakeSamplePoint> reference_ownship_sample_points();

/// An action registered right after the wake action: records, every substep, the wake loads
/// written for it and how much the field at each sampling point changed since the previous
/// substep, with the bound the table implies for that change (WakeField::change_bound_mps).
class WakeStepMonitor : public Action {
 public:
  WakeStepMonitor(const WakeAction& wake, const WakeField& field, const WakeSampler& sampler,
                  const RigidBody& ownship, const KinematicTanker& tanker);
  void apply(const SubstepContext& ctx) override;
  std::string_view name() const override { return "wake_monitor"; }

  struct Sample {
    double t_s = 0;                   ///< start of the substep [s]
    WakeLoads loads;                  ///< what the wake action wrote for it
    double max_point_change_mps = 0;  ///< largest |TB component change| at any point since the last
    /// Smallest (bound - change) over the points: >= 0 when every change is within the table's
    /// bound.
    double min_slack_mps = 0;
  };
  const std::vector<Sample>& samples() const { return samples_; }

 private:
  const WakeAction& wake_;
  const WakeField& field_;
  const WakeSampler& sampler_;
  const RigidBody& ownship_;
  const KinematicTanker& tanker_;
  std::vector<Sample> samples_;
  std::vector<Vec3> last_p_TB_;
  std::vector<Vec3> last_v_TB_;
};

struct WakeScene {
  /// Ownship CG at p_TB_cg [m, TB] from the tanker CG, wings level on the tanker's heading,
  /// moving with the tanker plus v_TB_rel [m/s, TB]. with_wake = false gives free air (the wake
  /// action still runs, on a field faded to zero everywhere: all-zero table far away).
  WakeScene(const MassProperties& ownship_mp, const Vec3& p_TB_cg,
            const Vec3& v_TB_rel = Vec3::Zero(), bool with_wake = true,
            double fade_distance_m = 50.0,
            std::vector<WakeSamplePoint> points = reference_ownship_sample_points());
  ~WakeScene();

  World world;
  TankerPath path;
  std::unique_ptr<KinematicTanker> tanker;
  std::unique_ptr<WakeField> field;
  std::unique_ptr<WakeSampler> sampler;
  RigidBody* ownship = nullptr;
  /// ISA at the tanker's altitude, no wind; the wake part is written every substep.
  Airflow airflow;
  std::unique_ptr<WakeAction> wake;
  std::unique_ptr<WakeStepMonitor> monitor;
};

}  // namespace aar::test
