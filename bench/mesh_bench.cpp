// Cost of mesh-driven geometry: loading and hulling the meshes, and what boom-strike detection
// adds to a physics substep (ownship hull compound + boom tube and telescope, narrow phase only:
// the boom parts have no contact response).
//
//   build/mesh_bench --benchmark_min_time=0.5
#include <benchmark/benchmark.h>
#include <btBulletDynamicsCommon.h>

#include <memory>
#include <numbers>
#include <string>

#include "aar/assets/mesh_asset.hpp"
#include "aar/assets/mesh_collision.hpp"
#include "aar/boom/host/boom_mesh.hpp"
#include "aar/boom/host/boom_strike.hpp"
#include "aar/boom/model/boom_kinematics.hpp"
#include "aar/dynamics/bullet_conversions.hpp"
#include "aar/dynamics/world.hpp"

namespace {

using namespace aar;
using namespace aar::boom;

std::string asset(const std::string& name) {
  return std::string(AAR_SOURCE_DIR) + "/assets/meshes/" + name;
}

MassProperties e7a_mass() {
  MassProperties mp;
  mp.mass_kg = 65000;
  mp.Ixx_kgm2 = 1.0e6;
  mp.Iyy_kgm2 = 2.4e6;
  mp.Izz_kgm2 = 3.2e6;
  mp.Ixz_kgm2 = 5e4;
  return mp;
}

void BM_LoadOwnshipMesh(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(load_ownship_mesh(asset("e7a.glb")));
  }
}
BENCHMARK(BM_LoadOwnshipMesh)->Unit(benchmark::kMillisecond);

void BM_OwnshipHullCompound(benchmark::State& state) {
  const MeshAsset own = load_ownship_mesh(asset("e7a.glb"));
  HullParams hp;
  hp.max_vertices = static_cast<int>(state.range(0));
  int vertices = 0;
  for (auto _ : state) {
    auto s = make_hull_compound(own, {}, Mat3::Identity(), Vec3::Zero(), hp);
    vertices = s->total_hull_vertices();
    benchmark::DoNotOptimize(s);
  }
  state.counters["hull_vertices"] = vertices;
}
BENCHMARK(BM_OwnshipHullCompound)->Arg(128)->Arg(32)->Unit(benchmark::kMillisecond);

/// One substep of a world holding only the ownship (no collision): the baseline.
void BM_SubstepNoCollision(benchmark::State& state) {
  World world(WorldParams{1.0 / 240.0, 9.80665});
  world.add_body(std::make_unique<RigidBody>(e7a_mass(), RigidBodyState{}), false);
  for (auto _ : state) {
    world.step_substeps(1);
  }
}
BENCHMARK(BM_SubstepNoCollision);

/// One substep with the ownship hull compound, the boom tube and telescope and the strike monitor.
/// Arg 0: nozzle in the receptacle (normal contact: contact points, all inside the receptacle
/// radius). Arg 1: boom 3 m above the ownship's crown (bounding boxes overlap, no contact).
/// Arg 2: boom far away (broad phase only). Second arg: hull vertex limit.
void BM_SubstepWithStrikeMonitor(benchmark::State& state) {
  const MeshAsset own = load_ownship_mesh(asset("e7a.glb"));
  const MeshAsset boom = aar::boom::load_boom_mesh(asset("arbs_boom.glb"));
  const aar::boom::BoomMeshGeometry bg = aar::boom::boom_geometry(boom);
  HullParams hp;
  hp.max_vertices = static_cast<int>(state.range(1));
  World world(WorldParams{1.0 / 240.0, 0.0});
  const MassProperties mp = e7a_mass();
  const Mat3 R_P_OB = principal_axes(mp.inertia_OB()).R_OB_P.transpose();
  auto shape = make_hull_compound(own, {}, R_P_OB, Vec3::Zero(), hp);
  MeshCompoundShape* own_shape = shape.get();
  RigidBody& body =
      world.add_body(std::make_unique<RigidBody>(mp, RigidBodyState{}, std::move(shape)), true);
  set_collision_group(world.bullet(), body.bullet(), kCollisionOwnship);
  auto tube_shape =
      make_hull_compound(boom, boom_tube_parts(boom), Mat3::Identity(), Vec3::Zero(), hp);
  auto tele_shape = make_hull_compound(boom, boom_telescope_parts(boom), Mat3::Identity(),
                                       bg.p_BB_telescope_root, hp);
  auto nozzle_shape = make_hull_compound(boom, boom_nozzle_parts(boom), Mat3::Identity(),
                                         bg.p_BB_telescope_root, hp);
  btCollisionObject tube, tele, nozzle;
  tube.setCollisionShape(tube_shape.get());
  tele.setCollisionShape(tele_shape.get());
  nozzle.setCollisionShape(nozzle_shape.get());
  add_collision_object(world.bullet(), tube, kCollisionBoomTube);
  add_collision_object(world.bullet(), tele, kCollisionBoomTelescope);
  add_collision_object(world.bullet(), nozzle, kCollisionBoomTelescope);
  const double e = 30.0 * std::numbers::pi / 180.0, x = 2.5;
  const Vec3 offsets[] = {Vec3::Zero(), Vec3(0, 0, -3.0), Vec3(0, 0, -500.0)};
  const Vec3 p_W_nozzle = ownship_geometry(own).p_OB_uarrsi + offsets[state.range(0)];
  aar::boom::BoomGeometry gimbal;
  gimbal.nominal_elevation_rad = e;
  gimbal.full_length_m = bg.length_full_m;
  gimbal.p_TB_pivot_m = Vec3::Zero();
  const Vec3 pivot = p_W_nozzle - aar::boom::p_TB_nozzle(gimbal, 0.0, 0.0, x);
  const Mat3 R = aar::boom::R_TB_TR(gimbal, 0.0, 0.0);
  tube.setWorldTransform(to_bt_transform(R, pivot));
  tele.setWorldTransform(to_bt_transform(R, pivot + R * (bg.p_BB_telescope_root + Vec3(x, 0, 0))));
  nozzle.setWorldTransform(tele.getWorldTransform());
  // Fourth arg 1: the nozzle head is parked while in the receptacle; 0: always tested.
  const Vec3 tip = bg.p_BB_nozzle - bg.p_BB_telescope_root;
  const double reach = state.range(2) != 0 ? shape_reach(*nozzle_shape, tip) : -1.0;
  EventLog log;
  BoomStrikeMonitor monitor(
      world.bullet(), body.bullet(), own_shape, R_P_OB * ownship_geometry(own).p_OB_uarrsi,
      {{"tube", &tube}, {"telescope", &tele}, {"nozzle", &nozzle, tip, reach}}, &log);
  world.add_observer(&monitor);
  for (auto _ : state) {
    world.step_substeps(1);
  }
  state.counters["strikes"] = static_cast<double>(monitor.strikes().size());
  state.counters["receptacle_contacts_per_step"] =
      static_cast<double>(monitor.receptacle_contacts()) / static_cast<double>(state.iterations());
  world.remove_observer(&monitor);
  world.bullet().removeCollisionObject(&tube);
  world.bullet().removeCollisionObject(&tele);
  world.bullet().removeCollisionObject(&nozzle);
}
BENCHMARK(BM_SubstepWithStrikeMonitor)
    ->Args({0, 128, 1})
    ->Args({0, 128, 0})
    ->Args({1, 128, 1})
    ->Args({2, 128, 1})
    ->Args({0, 32, 1})
    ->Args({0, 32, 0})
    ->ArgNames({"case", "max_vertices", "park_nozzle"});

}  // namespace
