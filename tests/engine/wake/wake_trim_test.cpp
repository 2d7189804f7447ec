// Tests of aar/wake/wake_trim.hpp: the hook holds the receptacle on the nozzle whatever the trial
// attitude, and trimmed at the contact position in the committed KC-30A wake the ownship needs a
// different attitude and thrust than in free air, in the direction and of the size the reference
// sheet's downwash implies.
#include "aar/wake/wake_trim.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numeric>

#include "aar/core/units.hpp"
#include "aar/scenario/tanker_spec.hpp"
#include "support/ownship_fixture.hpp"
#include "support/wake_scene.hpp"

namespace aar {
namespace {

std::shared_ptr<const WakeField> reference_field() {
  return std::make_shared<const WakeField>(WakeField(
      read_wake_table(test::source_path("assets/wake/kc30a_fl250_280kcas_190t.wake").string()),
      50.0));
}

double total(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0);
}

TEST(WakeTrim, SamplePointsAreTheCgAndTheAircraftFilesPoints) {
  const AircraftParams p = test::e7a();
  const auto pts = aircraft_wake_sample_points(p);
  ASSERT_EQ(pts.size(), p.wake_sampling_OB_m.size() + 1);
  EXPECT_EQ(pts[0].name, "cg");
  EXPECT_EQ(pts[0].p_OB_m, Vec3::Zero());
  EXPECT_EQ(pts[1].name, p.wake_sampling_OB_m[0].name);
  EXPECT_EQ(pts.back().p_OB_m, p.wake_sampling_OB_m.back().p_OB_m);
}

TEST(WakeTrim, TankerPlacementPutsTheHeldPointOnTheTarget) {
  // An ownship pitched, banked and yawed arbitrarily, tanker on a north-east track.
  RigidBodyState s;
  s.p_W_m = Vec3(1000, -200, -7600);
  s.R_W_OB = rotation_W_from_euler(0.9, 0.05, 0.1);
  const Vec3 held_OB(10.8, 0, -2), target_TB(-37.06, 0.3, 7.25);
  const double heading = units::deg_to_rad(45);
  const TankerState t = tanker_holding_point(s, target_TB, held_OB, heading);
  const Vec3 p_W_held = s.p_W_m + s.R_W_OB * held_OB;
  EXPECT_NEAR((t.R_W_TB.transpose() * (p_W_held - t.p_W_m) - target_TB).norm(), 0.0, 1e-9);
  // Level on the track: TB x is north-east and horizontal.
  EXPECT_NEAR((t.R_W_TB * Vec3::UnitX() - Vec3(1, 1, 0) / std::sqrt(2.0)).norm(), 0.0, 1e-12);
}

TEST(WakeTrim, HookWritesTheSampledWakeAtTheHeldPosition) {
  const auto field = reference_field();
  const AircraftParams p = test::e7a();
  const WakeSampler sampler(aircraft_wake_sample_points(p));
  const Vec3 nozzle = test::reference_nozzle_p_TB();
  const AirflowHook hook = held_point_wake_hook(field, sampler, nozzle, p.p_OB_uarrsi_m, 0.0);
  RigidBodyState s;
  s.p_W_m = Vec3(0, 0, -7620);
  s.R_W_OB = rotation_W_from_euler(0.0, 0.06, 0.0);
  Airflow a;
  hook(s, &a);
  const WakeLoads direct =
      sampler.sample(*field, tanker_holding_point(s, nozzle, p.p_OB_uarrsi_m, 0.0), s);
  EXPECT_EQ(a.v_OB_wake_mps, direct.v_OB_wake_mps);
  EXPECT_EQ(a.w_OB_wake_radps, direct.w_OB_wake_radps);
  // The field at the CG itself (TB), for scale: the fitted value is within 5 % of it (the fit
  // spreads over the 34 m span).
  const Vec3 cg_TB = nozzle - s.R_W_OB * p.p_OB_uarrsi_m;
  const double w_cg = field->velocity_TB(cg_TB).z();
  EXPECT_NEAR(a.v_OB_wake_mps.z(), w_cg, 0.05 * std::abs(w_cg));
}

TEST(WakeTrim, AtContactTheAttitudeAndThrustRiseByTheDownwashAngle) {
  // The physics, independent of the solver. At contact the wake blows down on the receiver at
  // w_wake (references §4.4: about 4 m/s, 1.1 deg). The relative wind then comes from above at
  // eps = atan(w_wake / V). Lift is perpendicular to the relative wind, so it is tilted aft by
  // eps: for the same lift (the weight, to first order) the aerodynamic angle of attack is almost
  // unchanged, the pitch attitude (= the angle of attack to the level flight path) rises by eps,
  // and the thrust must also balance the aft lift component L sin(eps) ~ W eps.
  const AircraftParams p = test::e7a();
  const TrimSpec spec = test::default_condition();
  const WakeTrimComparison c =
      trim_free_air_and_at_contact(p, spec, reference_field(), test::reference_nozzle_p_TB());
  const double V = c.free_air.tas_mps, W = 65000 * spec.gravity_mps2;
  // The wake's vertical component in W (positive down) at the trim: OB -> W by the attitude.
  const Vec3 v_W_wake = c.in_wake.body.R_W_OB * c.wake.v_OB_wake_mps;
  const double eps = std::atan2(v_W_wake.z(), V);
  const double dtheta = c.in_wake.theta_rad - c.free_air.theta_rad;
  const double dalpha = c.in_wake.alpha_rad - c.free_air.alpha_rad;
  const double dT = total(c.in_wake.thrust_N) - total(c.free_air.thrust_N);
  const double dthrottle = c.in_wake.controls.throttle - c.free_air.controls.throttle;
  std::printf(
      "contact trim: w_wake %.3f m/s (eps %.4f deg); dtheta %.4f deg, dalpha %.4f deg, "
      "dthrust %.1f N (W eps %.1f N), dthrottle %.5f, dstab %.4f deg\n",
      v_W_wake.z(), units::rad_to_deg(eps), units::rad_to_deg(dtheta), units::rad_to_deg(dalpha),
      dT, W * std::sin(eps), dthrottle,
      units::rad_to_deg(c.in_wake.controls.stabiliser_rad - c.free_air.controls.stabiliser_rad));
  // The wake is references.md's: downwash within 25 % of 4 m/s at the contact CG.
  EXPECT_NEAR(v_W_wake.z(), 4.0, 1.0);
  // Both trims are level, symmetric and converged.
  EXPECT_TRUE(c.in_wake.converged);
  EXPECT_NEAR(c.in_wake.beta_rad, 0.0, 1e-6);
  // CG where the receptacle meets the nozzle: references §4.3 (-47.9, 0, 9.3), moved by the pitch
  // attitude (10.8 m x theta of ~0.05 rad ~ 0.55 m, mostly vertical).
  EXPECT_NEAR(c.p_TB_cg_m.x(), -47.9, 0.3);
  EXPECT_NEAR(c.p_TB_cg_m.z(), 9.3, 0.8);
  // Directions: more nose-up attitude, more thrust, more throttle.
  EXPECT_GT(dtheta, 0.0);
  EXPECT_GT(dT, 0.0);
  EXPECT_GT(dthrottle, 0.0);
  // Sizes. Attitude: eps, within 5 %; thrust: W sin(eps), within 5 %. The other effects of the
  // wake are each about 1 % of these: its along-track component (+0.16 m/s) lowers the dynamic
  // pressure by 0.15 %, its gradient's equivalent pitch rate moves the trimmed stabiliser by about
  // 0.1 deg and so the tail lift, and the extra thrust's vertical component carries some weight.
  EXPECT_NEAR(dtheta, eps, 0.05 * eps);
  EXPECT_NEAR(dT, W * std::sin(eps), 0.05 * W * std::sin(eps));
  // The angle of attack to the air changes much less than the attitude (those same small
  // effects; it rises by about 0.01 deg).
  EXPECT_LT(std::abs(dalpha), 0.05 * eps);
}

TEST(WakeTrim, FreeAirHalfIsThePlainTrim) {
  const AircraftParams p = test::e7a();
  TrimSpec spec = test::default_condition();
  const WakeTrimComparison c =
      trim_free_air_and_at_contact(p, spec, reference_field(), test::reference_nozzle_p_TB());
  const TrimResult t = trim(p, spec);
  EXPECT_EQ(c.free_air.theta_rad, t.theta_rad);
  EXPECT_EQ(c.free_air.controls.throttle, t.controls.throttle);
}

}  // namespace
}  // namespace aar
