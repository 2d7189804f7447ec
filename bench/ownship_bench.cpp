// Cost per substep of the ownship's force contributors (aero + engines + ground effect): the pure
// load function alone, the three actions applied to a body, and a full World substep with and
// without the ownship's actions. Run: build/ownship_bench
#include <benchmark/benchmark.h>

#include "aar/aircraft/flight_model.hpp"
#include "aar/aircraft/ownship.hpp"
#include "aar/aircraft/trim.hpp"
#include "aar/core/units.hpp"
#include "aar/dynamics/world.hpp"

namespace {

const aar::AircraftParams& params() {
  static const aar::AircraftParams p =
      aar::load_aircraft(std::string(AAR_SOURCE_DIR) + "/assets/aircraft/e7a.yaml");
  return p;
}

aar::TrimSpec condition() {
  aar::TrimSpec s;
  s.altitude_m = aar::units::flight_level_to_m(250);
  s.cas_mps = aar::units::kt_to_mps(280);
  s.mass_kg = 65000;
  return s;
}

const aar::TrimResult& trimmed() {
  static const aar::TrimResult t = aar::trim(params(), condition());
  return t;
}

// ownship_loads(): aero + engines + ground effect as pure functions (what trim and linearisation
// call, and what the three actions evaluate between them).
void BM_OwnshipLoadsPure(benchmark::State& state) {
  aar::OwnshipInputs in;
  in.body = trimmed().body;
  in.controls = trimmed().controls;
  in.engines = trimmed().engines;
  aar::fill_atmosphere(in.body.p_W_m, aar::Vec3::Zero(), &in.airflow);
  in.height_agl_m = 7620;
  for (auto _ : state) {
    benchmark::DoNotOptimize(aar::ownship_loads(params(), in));
    in.body.w_OB_radps.x() += 1e-12;
  }
}
BENCHMARK(BM_OwnshipLoadsPure);

// A World substep with the ownship's step (controls, atmosphere, aero, engines, ground effect),
// and the same world with no actions: the difference is the ownship's cost.
void BM_WorldSubstep(benchmark::State& state, bool with_ownship) {
  aar::World world({1.0 / 240.0, 9.80665});
  aar::RigidBody& body = world.add_body(
      std::make_unique<aar::RigidBody>(aar::with_mass(params(), 65000).mass, trimmed().body));
  aar::Ownship own(params(), &body);
  own.base_controls = trimmed().controls;
  own.engines() = trimmed().engines;
  aar::OwnshipAction action(&own);
  if (with_ownship) {
    world.add_action(&action);
  }
  for (auto _ : state) {
    world.step_substeps(1);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_WorldSubstep, with_ownship_actions, true);
BENCHMARK_CAPTURE(BM_WorldSubstep, body_only, false);

// The ownship's step alone (controls, atmosphere, aero, engines, ground effect) on a fixed state,
// without the world step.
void BM_OwnshipStep(benchmark::State& state) {
  aar::World world({1.0 / 240.0, 9.80665});
  aar::RigidBody& body = world.add_body(
      std::make_unique<aar::RigidBody>(aar::with_mass(params(), 65000).mass, trimmed().body));
  aar::Ownship own(params(), &body);
  own.base_controls = trimmed().controls;
  own.engines() = trimmed().engines;
  const aar::SubstepContext ctx{0.0, 1.0 / 240.0, 0};
  const aar::RigidBodyState s = body.state();
  for (auto _ : state) {
    benchmark::DoNotOptimize(own.step(ctx, s));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_OwnshipStep);

void BM_Trim(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(aar::trim(params(), condition()));
  }
}
BENCHMARK(BM_Trim)->Unit(benchmark::kMillisecond);

}  // namespace
