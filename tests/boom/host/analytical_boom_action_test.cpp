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

// The boom action on an ownship at rest behind a tanker at rest at the origin (W = TB), the
// UARRSI where the nominal boom's nozzle would be at (theta, psi, x), the state read for it at
// every substep as the Simulation does.
struct BoomOnOwnship {
  BoomOnOwnship(const BoomSpec& spec, double theta, double psi, double x, EventLog* events)
      : body(world.add_body(std::make_unique<RigidBody>(
            aar::test::e7a_reference_mass(), start(spec.params.geometry, theta, psi, x)))),
        state(&body),
        boom(&body, &state.state, &tanker, spec, events) {
    world.add_action(&state);
    world.add_action(&boom);
  }
  static RigidBodyState start(const BoomGeometry& g, double theta, double psi, double x) {
    RigidBodyState s0;
    s0.p_W_m = test::ownship_with_uarrsi_at(g, p_TP_nozzle(g, theta, psi, x)).p_W_m;
    return s0;
  }
  World world{WorldParams{1.0 / 240.0, 0.0}};
  RigidBody& body;
  aar::BodyStateReader state;
  const aar::TankerState tanker{};
  AnalyticalBoomAction boom;
};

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
  BoomOnOwnship b(spec, 0.05, 0.08, 3.0, nullptr);
  b.world.step_substeps(1);
  return {b.body.w_OB(), b.body.v_W(), b.boom.last()};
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
  EventLog events;
  BoomOnOwnship b(spec, 0, 0, spec.params.geometry.nominal_x_m, &events);
  b.world.step(1.5);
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
  EventLog events;
  BoomOnOwnship b(spec, 0.05, 0.08, 3.0, &events);
  b.world.step_substeps(2);
  BoomParams changed = spec.params;
  changed.tuning.K_x_N_per_m = 4.0e3;
  b.boom.set_params(changed);
  b.world.step_substeps(2);
  EXPECT_EQ(events.count("disconnect"), 0);
  EXPECT_EQ(b.boom.last().phase, LatchPhase::kLatched);
  EXPECT_EQ(b.boom.last().F_OB_applied_N.norm(), 0.0);
}

}  // namespace
}  // namespace aar::boom
