// Tests of aar/aircraft/ownship.hpp: the ownship flown in a World at 240 Hz by its actions
// (controls -> atmosphere -> aero -> engines -> ground effect): hands-off trimmed flight, a
// throttle step and its spool lag, and the aero model's range events.
#include "aar/aircraft/ownship.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "aar/aircraft/atmosphere.hpp"
#include "aar/core/units.hpp"
#include "support/ownship_fixture.hpp"

namespace aar {
namespace {

// Acceptance: after 60 s hands off, altitude within 1 m and airspeed within 0.1 m/s of the start.
constexpr double kAltitudeHold_m = 1.0;
constexpr double kAirspeedHold_mps = 0.1;
// Time to 63 % of a thrust step within 2 % of the time constant (acceptance).
constexpr double kLagTimeRel = 0.02;

TEST(Ownship, HandsOffTrimmedFlightHoldsAltitudeAndSpeedFor60s) {
  test::SimOwnship sim(test::e7a(), test::default_condition());
  const double h0 = -sim.body->p_W().z(), V0 = sim.tas();
  sim.world.step_substeps(60 * 240);
  std::printf("hands off 60 s: altitude change %.3e m, airspeed change %.3e m/s\n",
              -sim.body->p_W().z() - h0, sim.tas() - V0);
  EXPECT_NEAR(-sim.body->p_W().z(), h0, kAltitudeHold_m);
  EXPECT_NEAR(sim.tas(), V0, kAirspeedHold_mps);
  // And it went 60 s worth of TAS north.
  EXPECT_NEAR(sim.body->p_W().x(), 60.0 * V0, 1.0);
  EXPECT_EQ(sim.events.count("aero_range_exceeded"), 0);
}

TEST(Ownship, ThrottleStepPitchesNoseUpSpeedsUpAndThrustLags) {
  test::SimOwnship sim(test::e7a(), test::default_condition());
  const double thr0 = sim.trim.controls.throttle, dthr = 0.1;
  sim.own->schedule.inputs.push_back(
      {ControlChannel::kThrottle, InputShape::kStep, 0.0, dthr, 0.0});
  const double V0 = sim.tas();
  const double s0 = sim.own->engines().spool[0];
  const double tau = sim.params.engine.spool_time_constant_s;
  // The spool (thrust / available thrust) passes 63.2 % of its change at t = tau; so does the
  // thrust itself, measured against the thrust the new throttle gives at the current air data
  // (the available thrust drifts by ~0.1 % as the aircraft speeds up).
  const double T0 = sim.trim.thrust_N[0];
  const double f63 = 1.0 - std::exp(-1.0);
  double t63 = -1.0, t63_thrust = -1.0, My0 = 0.0, My1 = 0.0;
  for (int i = 0; i < 20 * 240; ++i) {
    sim.world.step_substeps(1);
    const double s = sim.own->engines().spool[0];
    if (t63 < 0 && s - s0 >= f63 * dthr) {
      t63 = sim.world.time_s();
    }
    // last_thrust_N is the thrust applied over the substep that started at time_s() - dt.
    const AeroState& a = sim.own->last_air();
    const double sigma = sim.own->airflow().air.density_kgpm3 / isa_sea_level_density();
    const double T_cmd = available_thrust_N(sim.params.engine, sigma, a.mach) * (thr0 + dthr);
    if (t63_thrust < 0 && sim.own->last_thrust_N()[0] - T0 >= f63 * (T_cmd - T0)) {
      t63_thrust = sim.world.time_s() - sim.world.fixed_dt_s();
    }
    if (i == 0) {
      My0 = engine_loads(sim.params, sim.own->inputs()).M_OB_Nm.y();
    }
    if (i == 240 * 5) {
      My1 = engine_loads(sim.params, sim.own->inputs()).M_OB_Nm.y();
    }
  }
  EXPECT_NEAR(t63_thrust, tau, kLagTimeRel * tau);
  EXPECT_NEAR(t63, tau, kLagTimeRel * tau);
  EXPECT_GT(My1 - My0, 0.0);  // more thrust below the CG: nose up
  // 5 s after the step the spool is 98 % there: dM = 2 * 1.1 m * dT, dT = 0.1 * 0.98 * T_max.
  const double Tmax = sim.own->last_thrust_N()[0] / sim.own->engines().spool[0];
  EXPECT_NEAR(My1 - My0, 2 * 1.1 * dthr * (1 - std::exp(-5.0 / tau)) * Tmax, 0.02 * Tmax);
  EXPECT_GT(sim.tas(), V0 + 0.5);
  EXPECT_NEAR(sim.own->controls().throttle, thr0 + dthr, 1e-15);
}

TEST(Ownship, AeroRangeExcursionIsAnEvent) {
  test::SimOwnship sim(test::e7a(), test::default_condition());
  // A hard pull: full nose-up elevator for 3 s takes alpha past the model's 12 deg.
  sim.own->schedule.inputs.push_back(
      {ControlChannel::kElevator, InputShape::kDoublet, 0.5, -0.6, 6.0});
  sim.world.step_substeps(4 * 240);
  ASSERT_GE(sim.events.count("aero_range_exceeded", "alpha_beta_outside_model"), 1);
  EXPECT_NE(sim.events.events()[0].details.find("valid alpha [-10.0 12.0]"), std::string::npos)
      << sim.events.events()[0].details;
}

TEST(Ownship, TheAeroSeesTheInducedAirOnTopOfTheAtmosphere) {
  // A stand-in wake: a uniform 4 m/s downwash (W z) as induced air, in OB.
  test::SimOwnship sim(test::e7a(), test::default_condition());
  sim.wake.v_OB_mps = sim.body->R_W_OB().transpose() * Vec3(0, 0, 4.0);
  sim.world.step_substeps(1);
  // The relative wind tilts down by atan(4 / V): alpha drops by that angle (to rounding).
  EXPECT_NEAR(sim.own->last_air().alpha_rad, sim.trim.alpha_rad - std::atan(4.0 / sim.trim.tas_mps),
              1e-9);
  // The atmosphere left the induced air alone.
  EXPECT_EQ(sim.own->airflow().v_OB_wake_mps.norm(), 4.0);
}

TEST(Ownship, EachContributorCanBeSwitchedOff) {
  // Without the aero action the trimmed aircraft feels only gravity and thrust: over one substep
  // the vertical velocity changes by (g - T sin(theta) / m) dt (thrust along body x, pitched up).
  test::SimOwnship sim(test::e7a(), test::default_condition());
  sim.own->forces.aero = false;
  const Vec3 v0 = sim.body->v_W();
  sim.world.step_substeps(1);
  const double T = sim.trim.thrust_N[0] + sim.trim.thrust_N[1], dt = sim.world.fixed_dt_s();
  const double az = 9.80665 - T * std::sin(sim.trim.theta_rad) / 65000.0;
  EXPECT_NEAR((sim.body->v_W().z() - v0.z()) / dt, az, 1e-6);
  EXPECT_NEAR((sim.body->v_W().x() - v0.x()) / dt, T * std::cos(sim.trim.theta_rad) / 65000.0,
              1e-6);
}

TEST(Ownship, TheActionsApplyExactlyThePureTotalLoads) {
  // The architecture's promise: what the step puts on the body in a substep is ownship_loads()
  // of the substep's starting state (plus the World's gravity). Checked off trim, low over the
  // ground (ground effect on), with rates, sideslip, wind and control deflections.
  TrimSpec spec = test::default_condition();
  spec.altitude_m = 10.0;
  spec.cas_mps = 100.0;  // alpha about 8 deg, inside the model range
  spec.v_W_wind_mps = Vec3(3, -4, 0);
  test::SimOwnship sim(test::e7a(), spec);
  RigidBodyState st = sim.body->state();
  st.w_OB_radps = Vec3(0.02, -0.01, 0.03);
  st.R_W_OB = st.R_W_OB * rotation_W_from_euler(0.03, 0.0, 0.05);
  sim.body->set_state(st);
  sim.own->base_controls.elevator_rad = 0.01;
  sim.own->base_controls.aileron_rad = -0.02;
  sim.own->base_controls.rudder_rad = 0.015;
  struct Probe final : Action {
    Ownship* own = nullptr;
    bool before = true;
    OwnshipInputs* snapshot = nullptr;
    Vec3 F_W, M_OB;
    void apply(const SubstepContext&) override {
      if (before) {
        *snapshot = own->inputs();  // the state and the spool at the substep's start
      } else {
        F_W = own->body().F_W_total();
        M_OB = own->body().M_OB_total();
      }
    }
    std::string_view name() const override { return "probe"; }
  };
  OwnshipInputs in;
  Probe before, after;
  before.own = after.own = sim.own.get();
  before.snapshot = &in;
  after.before = false;
  sim.world.remove_action(sim.action.get());
  sim.world.add_action(&before);
  sim.world.add_action(sim.action.get());
  sim.world.add_action(&after);
  sim.world.step_substeps(1);
  // What the step made of them: the controls in force and the air it flew through.
  in.controls = sim.own->controls();
  in.airflow = sim.own->airflow();
  in.alpha_dot_radps = sim.own->alpha_dot_radps();  // the aero action's backward difference
  const OwnshipLoads L = ownship_loads(sim.params, in);
  EXPECT_GT(L.ground.F_OB_N.norm(), 1e3);  // ground effect is really in play
  const Vec3 F_W_expected =
      in.body.R_W_OB * L.F_OB_N + Vec3(0, 0, 9.80665 * sim.params.mass.mass_kg);
  // Rounding of the W/OB and principal-frame rotations on ~1e6 N loads.
  EXPECT_NEAR((after.F_W - F_W_expected).norm(), 0.0, 1e-6);
  EXPECT_NEAR((after.M_OB - L.M_OB_Nm).norm(), 0.0, 1e-5);
}

TEST(Ownship, GroundEffectIsInertAtAltitude) {
  test::SimOwnship on(test::e7a(), test::default_condition());
  on.world.step_substeps(240);
  EXPECT_EQ(on.own->last_ground_effect().lift_factor, 1.0);
  EXPECT_GT(on.own->last_ground_effect().h_over_b, 200.0);
}

}  // namespace
}  // namespace aar
