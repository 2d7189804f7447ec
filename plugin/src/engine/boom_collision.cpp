#include "aar/boom/boom_collision.hpp"

#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletDynamics/Dynamics/btDiscreteDynamicsWorld.h>

#include "aar/bullet_conversions.hpp"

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

BoomCollision::BoomCollision(World& world, const MeshAsset& boom_mesh, const RigidBody& ownship,
                             const MeshCompoundShape& ownship_shape, const Vec3& p_OB_uarrsi_m,
                             EventLog* log, const BoomStrikeParams& params,
                             int check_every_n_substeps)
    : world_(world), check_every_(check_every_n_substeps < 1 ? 1 : check_every_n_substeps) {
  // Shapes in BB axes from the pivot (tube) or from the telescope's full-extension origin
  // (telescope and nozzle head, which move by x along BB x): the objects' frames are BB.
  tube_shape_ = make_hull_compound(boom_mesh, boom_tube_parts(boom_mesh));
  telescope_shape_ = make_hull_compound(boom_mesh, boom_telescope_parts(boom_mesh));
  nozzle_shape_ = make_hull_compound(boom_mesh, boom_nozzle_parts(boom_mesh));
  tube_ = make_object(tube_shape_.get());
  telescope_ = make_object(telescope_shape_.get());
  nozzle_ = make_object(nozzle_shape_.get());
  btCollisionWorld& bw = world_.bullet();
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
  // The ownship's Bullet body lives in its principal frame P.
  const Vec3 p_P_uarrsi = ownship.principal().R_OB_P.transpose() * p_OB_uarrsi_m;
  monitor_ = std::make_unique<BoomStrikeMonitor>(bw, ownship.bullet(), &ownship_shape, p_P_uarrsi,
                                                 std::move(parts), log, params);
}

BoomCollision::~BoomCollision() {
  btCollisionWorld& bw = world_.bullet();
  bw.removeCollisionObject(nozzle_.get());
  bw.removeCollisionObject(telescope_.get());
  bw.removeCollisionObject(tube_.get());
}

void BoomCollision::place(const BoomPoseW& pose) {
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
  monitor_->set_active(placements_ % check_every_ == 0);
  ++placements_;
  monitor_->park_parts_in_receptacle();
}

bool BoomCollision::check(double t_start_s) {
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

}  // namespace aar::boom
