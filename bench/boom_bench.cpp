// Cost of the analytical boom: the floor the constraint model is compared with.
//   build/boom_bench
#include <benchmark/benchmark.h>

#include "aar/boom/host/analytical_boom_action.hpp"
#include "aar/boom/model/analytical_boom.hpp"
#include "aar/dynamics/body_state_reader.hpp"
#include "aar/dynamics/world.hpp"

namespace {

using namespace aar::boom;

struct Case {
  BoomParams p;
  TankerKinematics t;
  OwnshipKinematics o;
  Case() {
    p.tuning.K_rtheta_Nm_per_rad = 1e5;
    t.v_W_mps = Vec3(208, 0, 0);
    t.w_TB_radps = Vec3(0, 0, 0.02);
    const Vec3 p_TB =
        p.geometry.p_TB_pivot_m + R_TB_TP(p.geometry) * p_TP_nozzle(p.geometry, 0.03, -0.02, 2.7);
    o.p_W_m = p_TB - p.geometry.p_OB_uarrsi_m;
    o.v_W_mps = Vec3(208.1, 0.2, -0.1);
    o.w_OB_radps = Vec3(0.01, 0.0, 0.02);
  }
};

// The pure loads: coordinates, rates, F_TR, R_OR_TR, F_OB, M_OB, with the geometry's rotations
// worked out once (as AnalyticalBoom does).
void BM_LatchedLoads(benchmark::State& state) {
  Case c;
  c.p.options.moment_model = state.range(0) ? MomentModel::kPaper : MomentModel::kExact;
  const GeometryRotations rot = geometry_rotations(c.p.geometry);
  for (auto _ : state) {
    BoomLoads b = latched_loads(c.p, rot, c.t, c.o);
    benchmark::DoNotOptimize(b);
    c.o.p_W_m.x() += 1e-9;  // a different state each time
  }
}
BENCHMARK(BM_LatchedLoads)->Arg(0)->Arg(1)->ArgName("paper_moments");

// The same through the geometry-only overload, which works the rotations out on every call.
void BM_LatchedLoadsGeometryOnly(benchmark::State& state) {
  Case c;
  for (auto _ : state) {
    BoomLoads b = latched_loads(c.p, c.t, c.o);
    benchmark::DoNotOptimize(b);
    c.o.p_W_m.x() += 1e-9;  // a different state each time
  }
}
BENCHMARK(BM_LatchedLoadsGeometryOnly);

// One full evaluation as the engine does it every substep: latch logic + ramp + loads.
void BM_AnalyticalBoomUpdate(benchmark::State& state) {
  Case c;
  AnalyticalBoom boom(c.p);
  boom.start_latched(0.0);
  double t = 0;
  BoomStep s;
  for (auto _ : state) {
    boom.update_into(&s, t, c.t, c.o);
    benchmark::DoNotOptimize(s);
    t += 1.0 / 240.0;
  }
}
BENCHMARK(BM_AnalyticalBoomUpdate);

// A Bullet substep of the ownship with the boom action (compare with world_bench's bare step).
void BM_WorldSubstepWithBoom(benchmark::State& state) {
  aar::MassProperties mp;
  mp.mass_kg = 65000;
  mp.Ixx_kgm2 = 1.0e6;
  mp.Iyy_kgm2 = 2.4e6;
  mp.Izz_kgm2 = 3.2e6;
  mp.Ixz_kgm2 = 5.0e4;
  Case c;
  BoomSpec spec;
  spec.params = c.p;
  spec.initial = InitialLatch::kLatched;
  spec.params.latch.nozzle_load_limit_N = 1e9;
  aar::World world({1.0 / 240.0, 0.0});
  aar::RigidBodyState s0;
  s0.p_W_m = c.o.p_W_m;
  aar::RigidBody& body = world.add_body(std::make_unique<aar::RigidBody>(mp, s0));
  aar::BodyStateReader action_state(&body);
  const aar::TankerState action_tanker{};
  AnalyticalBoomAction action(&body, &action_state.state, &action_tanker, spec, nullptr);
  world.add_action(&action_state);
  world.add_action(&action);
  for (auto _ : state) {
    world.step_substeps(1);
  }
}
BENCHMARK(BM_WorldSubstepWithBoom);

}  // namespace
