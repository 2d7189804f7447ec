// Cost per internal step of the latched constraint boom (Bullet bodies and joints on the MLCP
// solver), next to the ownship alone in the same kind of world, so that the boom's own cost is the
// difference. Prototype target: 4.1 us per step for the boom alone, within 2x.
// Run: build/constraint_boom_bench
#include <benchmark/benchmark.h>

#include "aar/boom/rig/constraint_rig.hpp"
#include "aar/dynamics/constant_load.hpp"
#include "aar/dynamics/world.hpp"

namespace {

void BM_ConstraintBoomLatched(benchmark::State& state) {
  aar::boom::RigParams p;
  p.steps = aar::boom::standard_excitation();
  p.motion = state.range(0) ? aar::boom::TankerMotion::kTurn : aar::boom::TankerMotion::kStraight;
  aar::boom::ConstraintRig rig(p);
  rig.run(1.5);  // past the surge step
  for (auto _ : state) {
    rig.world().step_substeps(1);
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(state.range(0) ? "turn" : "straight");
}
BENCHMARK(BM_ConstraintBoomLatched)->Arg(0)->Arg(1);

void BM_ConstraintBoomFree(benchmark::State& state) {
  aar::boom::RigParams p;
  p.latched = false;
  aar::boom::ConstraintRig rig(p);
  for (auto _ : state) {
    rig.world().step_substeps(1);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ConstraintBoomFree);

// The same ownship alone in an MLCP world with one constant-load action: the floor to subtract.
void BM_OwnshipOnlyMlcp(benchmark::State& state) {
  aar::WorldParams wp;
  wp.solver = aar::SolverKind::kMlcpDantzig;
  aar::World world(wp);
  aar::RigidBodyState s0;
  s0.v_W_mps = aar::Vec3(208.1, 0, 0);
  aar::RigidBody& b = world.add_body(
      std::make_unique<aar::RigidBody>(aar::boom::ConstraintRig::ownship_mass(), s0));
  aar::ConstantLoad load(&b,
                         {aar::Vec3(0, 0, -637432.25), aar::Vec3::Zero(), aar::Vec3(2e3, 0, 0)});
  world.add_action(&load);
  for (auto _ : state) {
    world.step_substeps(1);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_OwnshipOnlyMlcp);

}  // namespace
