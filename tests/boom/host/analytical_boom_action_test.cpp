// Tests of aar/boom/host/analytical_boom_action.hpp: the moment the ownship really gets is the
// model's (paper or exact), the force goes through the CG, events carry time and cause.
#include "aar/boom/host/analytical_boom_action.hpp"
#include "aar/dynamics/body_state_reader.hpp"

#include <gtest/gtest.h>

#include "support/test_support.hpp"

#include "aar/dynamics/world.hpp"
#include "support/boom_fixtures.hpp"

namespace aar::boom {
namespace {

// One substep from rest, off the nominal point so all three springs load. Returns the change of
// body rates and of CG velocity, and the boom step used.
struct Kick {
  Vec3 dw_OB, dv_W;
  BoomStep step;
};
Kick one_substep(MomentModel model) {
  BoomSpec spec;
  spec.initial = InitialLatch::kLatched;
  spec.params.tuning.K_rtheta_Nm_per_rad = 4e5;
  spec.params.tuning.K_rpsi_Nm_per_rad = 6e5;
  spec.params.options.moment_model = model;
  const BoomGeometry& g = spec.params.geometry;
  const OwnshipKinematics o = test::ownship_with_uarrsi_at(g, p_TP_nozzle(g, 0.05, 0.08, 3.0));
  RigidBodyState s0;
  s0.p_W_m = o.p_W_m;
  World world({1.0 / 240.0, 0.0});
  RigidBody& body =
      world.add_body(std::make_unique<RigidBody>(aar::test::e7a_reference_mass(), s0));
  aar::BodyStateReader boom_state(&body);
  const aar::TankerState boom_tanker{};
  AnalyticalBoomAction boom(&body, &boom_state.state, &boom_tanker, spec, nullptr);
  world.add_action(&boom_state);
  world.add_action(&boom);
  world.step_substeps(1);
  return {body.w_OB(), body.v_W(), boom.last()};
}

TEST(AnalyticalBoomAction, OwnshipGetsThePaperMomentWhenAskedFor) {
  const double h = 1.0 / 240.0;
  for (MomentModel model : {MomentModel::kPaper, MomentModel::kExact}) {
    const Kick k = one_substep(model);
    const Mat3 J = aar::test::e7a_reference_mass().inertia_OB();
    // From rest: dw = h J^-1 M (the gyroscopic term is O(h^2) here), dv = h F / m.
    const Vec3 M_expected = k.step.M_rmp * (model == MomentModel::kPaper
                                                ? M_OB_paper(BoomGeometry{}, k.step.loads.F_OR_N)
                                                : M_OB_exact(BoomGeometry{}, k.step.loads.F_OB_N));
    EXPECT_LT((J * k.dw_OB / h - M_expected).norm(), 1e-6 * M_expected.norm());
    EXPECT_LT((k.dv_W * 65000 / h - k.step.F_OB_applied_N).norm(),
              1e-9 * k.step.F_OB_applied_N.norm());
  }
  // And the two really differ on the ownship (roll: the paper has none).
  const Kick paper = one_substep(MomentModel::kPaper);
  const Kick exact = one_substep(MomentModel::kExact);
  EXPECT_GT(
      std::abs((aar::test::e7a_reference_mass().inertia_OB() * (exact.dw_OB - paper.dw_OB)).x()),
      10 / 240.0);
}

TEST(AnalyticalBoomAction, EventsCarryTimeAndCause) {
  BoomSpec spec;
  spec.disconnect_at_s = {1.0};
  const BoomGeometry& g = spec.params.geometry;
  const OwnshipKinematics o = test::ownship_with_uarrsi_at(g, p_TP_nozzle(g, 0, 0, g.nominal_x_m));
  RigidBodyState s0;
  s0.p_W_m = o.p_W_m;
  World world({1.0 / 240.0, 0.0});
  RigidBody& body =
      world.add_body(std::make_unique<RigidBody>(aar::test::e7a_reference_mass(), s0));
  EventLog events;
  aar::BodyStateReader boom_state(&body);
  const aar::TankerState boom_tanker{};
  AnalyticalBoomAction boom(&body, &boom_state.state, &boom_tanker, spec, &events);
  world.add_action(&boom_state);
  world.add_action(&boom);
  world.step(1.5);
  ASSERT_EQ(events.events().size(), 3u);
  EXPECT_EQ(events.events()[0].event, "contact");
  EXPECT_EQ(events.events()[0].cause, "capture");
  EXPECT_EQ(events.events()[0].t_s, 0.0);
  EXPECT_EQ(events.events()[1].event, "latched");
  EXPECT_EQ(events.events()[1].cause, "latch_closed");
  EXPECT_NEAR(events.events()[1].t_s, 0.2, 1.0 / 240.0 + 1e-12);
  EXPECT_EQ(events.events()[2].event, "disconnect");
  EXPECT_EQ(events.events()[2].cause, "command");
  EXPECT_NEAR(events.events()[2].t_s, 1.0, 1e-9);
  EXPECT_NE(events.events()[2].details.find("from latched"), std::string::npos);
}

// model: none computes no loads, so the nozzle-load limit never disconnects it: not at the start,
// and not after a run-time parameter change either (which hands in the section's limit again).
TEST(AnalyticalBoomAction, ModelNoneNeverDisconnectsOnNozzleLoadEvenAfterAParameterChange) {
  BoomSpec spec;
  spec.model = BoomModel::kNone;
  spec.initial = InitialLatch::kLatched;
  spec.params.latch.nozzle_load_limit_N = 1.0;  // far below what the spring would carry
  const BoomGeometry& g = spec.params.geometry;
  const OwnshipKinematics o = test::ownship_with_uarrsi_at(g, p_TP_nozzle(g, 0.05, 0.08, 3.0));
  RigidBodyState s0;
  s0.p_W_m = o.p_W_m;
  World world({1.0 / 240.0, 0.0});
  RigidBody& body =
      world.add_body(std::make_unique<RigidBody>(aar::test::e7a_reference_mass(), s0));
  EventLog events;
  aar::BodyStateReader boom_state(&body);
  const aar::TankerState boom_tanker{};
  AnalyticalBoomAction boom(&body, &boom_state.state, &boom_tanker, spec, &events);
  world.add_action(&boom_state);
  world.add_action(&boom);
  world.step_substeps(2);
  BoomParams changed = spec.params;
  changed.tuning.K_x_N_per_m = 4.0e3;
  boom.set_params(changed);
  world.step_substeps(2);
  EXPECT_EQ(events.count("disconnect"), 0);
  EXPECT_EQ(boom.last().phase, LatchPhase::kLatched);
  EXPECT_EQ(boom.last().F_OB_applied_N.norm(), 0.0);
}

}  // namespace
}  // namespace aar::boom
