#include "aar/boom/host/boom_collision.hpp"

#include "aar/boom/host/boom_mesh.hpp"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <cmath>

#include "aar/dynamics/bullet_conversions.hpp"

namespace aar::boom {
namespace {

std::unique_ptr<btCollisionObject> make_object(btCollisionShape* shape) {
  auto o = std::make_unique<btCollisionObject>();
  o->setCollisionShape(shape);
  o->setCollisionFlags(o->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  o->setActivationState(DISABLE_DEACTIVATION);
  return o;
}

}  // namespace

BoomCollision::BoomCollision(const MeshAsset& boom_mesh, const RigidBody& ownship,
                             const MeshCompoundShape& ownship_shape, const Vec3& p_OB_uarrsi_m,
                             EventLog* log, const BoomStrikeParams& params,
                             int check_every_n_substeps)
    : check_every_(check_every_n_substeps < 1 ? 1 : check_every_n_substeps),
      ownship_(ownship),
      ownship_shape_(ownship_shape) {
  // Shapes in BB axes from the pivot (tube) or from the telescope's full-extension origin
  // (telescope and nozzle head, which move by x along BB x): the objects' frames are BB.
  // The tube and the telescope in slabs of at most 3 m (HullParams::max_child_length_m).
  HullParams slabs;
  slabs.max_child_length_m = 3.0;
  tube_shape_ = make_hull_compound(boom_mesh, boom_tube_parts(boom_mesh), Mat3::Identity(),
                                   Vec3::Zero(), slabs);
  telescope_shape_ = make_hull_compound(boom_mesh, boom_telescope_parts(boom_mesh),
                                        Mat3::Identity(), Vec3::Zero(), slabs);
  nozzle_shape_ = make_hull_compound(boom_mesh, boom_nozzle_parts(boom_mesh));
  tube_ = make_object(tube_shape_.get());
  telescope_ = make_object(telescope_shape_.get());
  nozzle_ = make_object(nozzle_shape_.get());
  config_ = small_collision_configuration();
  dispatcher_ = std::make_unique<btCollisionDispatcher>(config_.get());
  broadphase_ = std::make_unique<btDbvtBroadphase>();
  cw_ = std::make_unique<btCollisionWorld>(dispatcher_.get(), broadphase_.get(), config_.get());
  btCollisionWorld& bw = *cw_;
  // The ownship's stand-in: its hulls at its body's pose (set at every check). Bullet takes a
  // non-const shape but only reads it in collision queries.
  ownship_object_ = make_object(const_cast<MeshCompoundShape*>(&ownship_shape));
  sync_ownship();
  bw.addCollisionObject(ownship_object_.get(), kCollisionOwnship,
                        collision_mask(kCollisionOwnship));
  add_collision_object(bw, *tube_, kCollisionBoomTube);
  add_collision_object(bw, *telescope_, kCollisionBoomTelescope);
  add_collision_object(bw, *nozzle_, kCollisionBoomTelescope);

  const Vec3 p_BB_nozzle = boom_geometry(boom_mesh).p_BB_nozzle;
  std::vector<BoomPartObject> parts(3);
  parts[0].name = "tube";
  parts[0].object = tube_.get();
  parts[1].name = "telescope";
  parts[1].object = telescope_.get();
  parts[2].name = "nozzle";
  parts[2].object = nozzle_.get();
  parts[2].p_local_tip = p_BB_nozzle;
  parts[2].reach_m = shape_reach(*nozzle_shape_, p_BB_nozzle);
  clearance_.resize(3);
  const MeshCompoundShape* shapes[3] = {tube_shape_.get(), telescope_shape_.get(),
                                        nozzle_shape_.get()};
  for (int k = 0; k < 3; ++k) {
    clearance_[k].radius_m = shape_reach(*shapes[k], Vec3::Zero());
  }
  // The ownship's Bullet body lives in its principal frame P.
  const Vec3 p_P_uarrsi = ownship.principal().R_OB_P.transpose() * p_OB_uarrsi_m;
  monitor_ = std::make_unique<BoomStrikeMonitor>(bw, *ownship_object_, &ownship_shape, p_P_uarrsi,
                                                 std::move(parts), log, params);
}

BoomCollision::~BoomCollision() {
  cw_->removeCollisionObject(nozzle_.get());
  cw_->removeCollisionObject(telescope_.get());
  cw_->removeCollisionObject(tube_.get());
  cw_->removeCollisionObject(ownship_object_.get());
}

void BoomCollision::sync_ownship() {
  const btRigidBody& b = ownship_.bullet();
  ownship_object_->setWorldTransform(b.getWorldTransform());
  ownship_object_->setInterpolationWorldTransform(b.getWorldTransform());
  ownship_object_->setInterpolationLinearVelocity(b.getLinearVelocity());
  ownship_object_->setInterpolationAngularVelocity(b.getAngularVelocity());
}

bool BoomCollision::begin_substep() {
  // The monitor stays active: this world's collision detection runs only from place(), on a
  // checked substep with a part not provably clear, and check() reads it only then. (Switching
  // it off and on again cost six list updates in Bullet every check.)
  const bool check = placements_ % check_every_ == 0;
  ++placements_;
  return check;
}

void BoomCollision::place(const BoomPoseW& pose) {
  sync_ownship();
  const Vec3 p_W_telescope = pose.p_W_pivot_m + pose.R_W_BB * Vec3(pose.x_m, 0.0, 0.0);
  // The telescope frame's origin moves with the pivot, turns with BB and slides by x_dot.
  const Vec3 v_W_telescope = pose.v_W_pivot_mps +
                             pose.w_W_radps.cross(p_W_telescope - pose.p_W_pivot_m) +
                             pose.R_W_BB * Vec3(pose.x_dot_mps, 0.0, 0.0);
  auto put = [&](btCollisionObject& o, const Vec3& p, const Vec3& v) {
    o.setWorldTransform(to_bt_transform(pose.R_W_BB, p));
    o.setInterpolationWorldTransform(o.getWorldTransform());
    o.setInterpolationLinearVelocity(to_bt(v));
    o.setInterpolationAngularVelocity(to_bt(pose.w_W_radps));
  };
  put(*tube_, pose.p_W_pivot_m, pose.v_W_pivot_mps);
  put(*telescope_, p_W_telescope, v_W_telescope);
  put(*nozzle_, p_W_telescope, v_W_telescope);
  // The ownship and the boom are now both at the substep's start: decide the parking here.
  monitor_->park_parts_in_receptacle();
  // Which parts need the narrow phase: those not provably clear of the ownship.
  constexpr double kSafety_m = 0.05;
  const btTransform& T_W_own = ownship_object_->getWorldTransform();
  const btTransform T_own_W = T_W_own.inverse();
  btCollisionObject* objects[3] = {tube_.get(), telescope_.get(), nozzle_.get()};
  bool any_test = false;
  for (std::size_t k = 0; k < 3; ++k) {
    if (monitor_->parked(k)) continue;  // in the receptacle: nothing it touches counts
    Clearance& c = clearance_[k];
    const btTransform T_own_part = T_own_W * objects[k]->getWorldTransform();
    if (monitor_->part_striking(k)) {
      // In a strike: the narrow phase says when it ends (a distance would only repeat it).
      monitor_->set_part_active(k, true);
      ++narrow_phase_tests_;
      any_test = true;
      continue;
    }
    if (c.clearance_m > 0.0) {
      const btVector3 dt = T_own_part.getOrigin() - c.T_own_part.getOrigin();
      const double moved =
          dt.length() + rotation_chord(T_own_part.getBasis(), c.T_own_part.getBasis()) * c.radius_m;
      if (moved < c.clearance_m - kSafety_m) {
        monitor_->set_part_active(k, false);  // still provably clear
        continue;
      }
    }
    const double d =
        compound_distance(*static_cast<const btCompoundShape*>(objects[k]->getCollisionShape()),
                          objects[k]->getWorldTransform(), ownship_shape_, T_W_own);
    ++distance_evaluations_;
    c.clearance_m = d > kSafety_m ? d : 0.0;
    c.T_own_part = T_own_part;
    const bool test = d <= kSafety_m;
    if (test) {
      ++narrow_phase_tests_;
    } else {
      monitor_->mark_clear(k);
    }
    monitor_->set_part_active(k, test);
    any_test = any_test || test;
  }
  // The collision detection of this world, at the substep's start, only when a part needs it.
  tested_ = any_test;
  if (any_test) {
    cw_->performDiscreteCollisionDetection();
  }
}

bool BoomCollision::check(double t_start_s) {
  if (!tested_) {
    return false;  // no pair was tested in this substep: nothing new
  }
  tested_ = false;
  monitor_->check(t_start_s);
  return monitor_->new_strike();
}

BoomPoseW pose_from_bodies(const BoomBodiesW& b, double tube_length_m, double telescope_length_m,
                           double L_full_m) {
  BoomPoseW p;
  p.R_W_BB = b.R_W_BM * Vec3(-1.0, -1.0, 1.0).asDiagonal();  // R_BM_BB = Rz(pi)
  const Vec3 u_W = b.R_W_BM.col(0);                          // pivot -> nozzle
  p.p_W_pivot_m = b.p_W_tube_cg - 0.5 * tube_length_m * u_W;
  const double d_b = (b.p_W_telescope_cg - p.p_W_pivot_m).dot(u_W) + 0.5 * telescope_length_m;
  p.x_m = L_full_m - d_b;
  p.w_W_radps = b.w_W_tube;
  p.v_W_pivot_mps = b.v_W_tube_cg + b.w_W_tube.cross(p.p_W_pivot_m - b.p_W_tube_cg);
  // The telescope's CG relative to the tube material point it passes: -x_dot along u.
  const Vec3 v_tube_there = b.v_W_tube_cg + b.w_W_tube.cross(b.p_W_telescope_cg - b.p_W_tube_cg);
  p.x_dot_mps = -(b.v_W_telescope_cg - v_tube_there).dot(u_W);
  return p;
}

double rotation_chord(const btMatrix3x3& R_a, const btMatrix3x3& R_b) {
  // |R_a - R_b|_F^2 = 6 - 2 tr(R_a R_b^T) = 4 (1 - cos angle) = 8 sin^2(angle / 2).
  double sum2 = 0.0;
  for (int i = 0; i < 3; ++i) {
    sum2 += (R_a[i] - R_b[i]).length2();
  }
  return std::sqrt(0.5 * sum2);
}

BoomPoseW pose_from_coordinates(const TankerState& T, const Mat3& R_TB_TP, const Vec3& p_TB_pivot_m,
                                const BoomCoordinates& q) {
  BoomPoseW p;
  p.R_W_BB = T.R_W_TB * (R_TB_TP * q.R_TP_TR);
  p.p_W_pivot_m = T.p_W_point(p_TB_pivot_m);
  p.x_m = q.x_m;
  p.v_W_pivot_mps = T.v_W_point(p_TB_pivot_m);
  p.w_W_radps = T.R_W_TB * T.w_TB_radps;
  p.x_dot_mps = q.x_dot_mps;
  return p;
}

}  // namespace aar::boom
