#pragma once
/// @file boom_collision.hpp
/// The boom's collision objects and boom-strike detection in a run, for either boom model.
///
/// The detection has a Bullet collision world of its own (not the World's, whose bodies it would
/// slow down in every substep with broad-phase updates of four fast-moving objects): an ownship
/// object carrying its mesh hulls, placed at the ownship body's pose at each check, and three
/// collision objects with the convex hulls of the boom mesh's parts
/// (make_hull_compound): the fixed tube (`tube`, `ruddevator_*`), the telescope (`telescope`) and
/// the nozzle head (`nozzle*`, its own object so that the strike monitor can park it while it sits
/// in the receptacle). They are not bodies: at the start of a checked substep they are put where
/// the boom model says the boom is (the analytical model from its coordinates, the constraint
/// model from its Bullet bodies) and the ownship object where its body is, so that the detection
/// sees both at the same instant. They carry CF_NO_CONTACT_RESPONSE (contacts are detected, never
/// resolved: a strike disconnects, it does not bounce) and the boom collision groups (never each
/// other). A BoomStrikeMonitor reads the contacts after a checked substep; `check` reports
/// whether a strike began. The check runs in one substep out of n (the `strike.check_rate_hz`
/// of the boom section); nothing is touched in between. And a part
/// that is provably clear of the ownship is not tested at all: at a check, its clearance (GJK
/// distance of the hulls, compound_distance) is computed, and until the relative motion of the
/// part in the ownship's frame since then (|dt| + 2 sin(angle / 2) r_max) could have used up the
/// clearance less a 5 cm safety, it is neither measured again nor tested: latched, the tube and
/// telescope sit still above the crown and cost nothing.

#include <memory>
#include <vector>

#include "aar/assets/mesh_asset.hpp"
#include "aar/assets/mesh_collision.hpp"
#include "aar/boom/host/boom_strike.hpp"
#include "aar/boom/model/boom_kinematics.hpp"
#include "aar/core/frames.hpp"
#include "aar/dynamics/rigid_body.hpp"
#include "aar/dynamics/world.hpp"
#include "aar/output/events.hpp"
#include "aar/tanker/tanker_state.hpp"

namespace aar::boom {

/// The boom's pose: the BB frame (mesh_asset.hpp; the boom's TR, boom_kinematics.hpp) in W and the
/// retraction.
struct BoomPoseW {
  Mat3 R_W_BB = Mat3::Identity();     ///< boom axes BB in W
  Vec3 p_W_pivot_m = Vec3::Zero();    ///< the pivot [m], W
  double x_m = 0.0;                   ///< telescope retraction from full extension [m], + in
  Vec3 v_W_pivot_mps = Vec3::Zero();  ///< velocity of the pivot [m/s], W
  Vec3 w_W_radps = Vec3::Zero();      ///< angular velocity of BB [rad/s], W
  double x_dot_mps = 0.0;             ///< retraction rate [m/s]
};

class BoomCollision {
 public:
  /// `boom_mesh`: the boom's parts (BB axes from the pivot, at full extension). `ownship_shape`:
  /// the ownship's hulls in the axes of its Bullet body (principal frame P). `p_OB_uarrsi_m`: the
  /// receptacle from the ownship's CG. Strikes go to `log`.
  /// `check_every_n_substeps` >= 1: the narrow phase runs (and strikes are looked for) in one
  /// substep out of n, the first included.
  BoomCollision(const MeshAsset& boom_mesh, const RigidBody& ownship,
                const MeshCompoundShape& ownship_shape, const Vec3& p_OB_uarrsi_m, EventLog* log,
                const BoomStrikeParams& params = {}, int check_every_n_substeps = 1);
  ~BoomCollision();
  BoomCollision(const BoomCollision&) = delete;
  BoomCollision& operator=(const BoomCollision&) = delete;

  /// Puts the boom's objects at `pose` (at the start of a substep that begin_substep() said is
  /// checked), with the pose's velocities (for the strike's relative speed), and runs the check.
  void place(const BoomPoseW& pose);
  /// Whether the coming substep is a checked one (and so needs place()); call once per substep,
  /// before place(). Unchecked substeps switch the detection off and cost nothing more.
  bool begin_substep();
  /// Scans the contacts of the substep that started at t_start_s; true if a strike began in it.
  bool check(double t_start_s);

  const std::vector<BoomStrike>& strikes() const { return monitor_->strikes(); }
  const BoomStrikeMonitor& monitor() const { return *monitor_; }

 private:
  void sync_ownship();

  std::unique_ptr<btCollisionConfiguration> config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btCollisionWorld> cw_;  ///< the detection's own collision world
  std::unique_ptr<btCollisionObject> ownship_object_;
  std::unique_ptr<MeshCompoundShape> tube_shape_, telescope_shape_, nozzle_shape_;
  std::unique_ptr<btCollisionObject> tube_, telescope_, nozzle_;
  std::unique_ptr<BoomStrikeMonitor> monitor_;
  int check_every_ = 1;
  long long placements_ = 0;
  const RigidBody& ownship_;
  const MeshCompoundShape& ownship_shape_;
  /// Per part (tube, telescope, nozzle): the clearance to the ownship [m] found at the last
  /// distance evaluation, the part's pose in the ownship's frame then, and the largest distance
  /// of any of its points from its frame's origin [m] (for the motion bound).
  struct Clearance {
    double clearance_m = 0.0;  ///< 0: unknown or touching (test it)
    btTransform T_own_part;
    double radius_m = 0.0;
  };
  std::vector<Clearance> clearance_;
  long long distance_evaluations_ = 0;
  bool tested_ = false;  ///< the narrow phase ran at this substep's start
  long long narrow_phase_tests_ = 0;

 public:
  /// How often the clearance was computed, and how often a part went through the narrow phase
  /// (both since construction): the cost of the detection.
  long long distance_evaluations() const { return distance_evaluations_; }
  long long narrow_phase_tests() const { return narrow_phase_tests_; }
};

/// The BB pose of the constraint boom from its tube body's transform (origin at the tube's CG,
/// axes BM, tube_length_m from the pivot) and its telescope body's (CG telescope_length_m / 2
/// short of the nozzle), with the full length L_full_m. R_BM_BB = Rz(pi): BM's x points from the
/// pivot to the nozzle, BB's x forward (constraint_geometry.hpp).
/// Velocities from the bodies' CG velocities and the tube's angular velocity (all W).
struct BoomBodiesW {
  Mat3 R_W_BM = Mat3::Identity();
  Vec3 p_W_tube_cg = Vec3::Zero(), v_W_tube_cg = Vec3::Zero(), w_W_tube = Vec3::Zero();
  Vec3 p_W_telescope_cg = Vec3::Zero(), v_W_telescope_cg = Vec3::Zero();
};
BoomPoseW pose_from_bodies(const BoomBodiesW& b, double tube_length_m, double telescope_length_m,
                           double L_full_m);

/// 2 sin(angle / 2) for the angle of the rotation between the orientations R_a and R_b: the
/// farthest a point at unit distance from the origin moves when R_b turns into R_a. From the
/// entries (|R_a - R_b|_F / sqrt(2)), without converting either to a quaternion or an angle.
double rotation_chord(const btMatrix3x3& R_a, const btMatrix3x3& R_b);

/// The BB pose of the analytical boom at coordinates q on the tanker T: R_W_BB = R_W_TB R_TB_TP
/// R_TP_TR (TR's x points from the nozzle to the pivot, as BB's does: BB = TR), so that the mesh's
/// nozzle is at the pivot plus q.p_TP_nozzle_m. Velocities: those of the tanker at the pivot, its
/// angular velocity (the boom's own rates, a few hundredths of a rad/s, left out) and q.x_dot_mps.
BoomPoseW pose_from_coordinates(const TankerState& T, const Mat3& R_TB_TP, const Vec3& p_TB_pivot_m,
                                const BoomCoordinates& q);

}  // namespace aar::boom
