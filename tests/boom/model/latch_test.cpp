// Tests of aar/boom/model/latch.hpp and the latch logic of aar/boom/model/analytical_boom.hpp:
// every transition, every disconnect cause, no chatter on the capture radius, zero load unless
// latched.
#include "aar/boom/model/latch.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "aar/boom/model/analytical_boom.hpp"
#include "aar/output/binary_time_history.hpp"
#include "support/boom_fixtures.hpp"

namespace aar::boom {
namespace {

using test::ownship_with_uarrsi_at;
using test::still_tanker;

const LatchParams kLatch;      // capture 0.25 m, hysteresis 0.05 m, closure 1.5 m/s, latch 0.2 s
const BoomEnvelope kEnvelope;  // 20..40 deg, |az| 15 deg, 11..17 m

LatchInputs nominal_inputs(double t) {
  LatchInputs in;
  in.t_s = t;
  in.nozzle_distance_m = 0.1;
  in.closure_rate_mps = 0.3;
  in.relative_speed_mps = 0.3;
  in.elevation_rad = 30 * kDeg;
  in.azimuth_rad = 0.0;
  in.length_m = 14.5;
  in.nozzle_load_N = 5000;
  return in;
}

LatchState latched_at(double t) {
  LatchState s;
  s.phase = LatchPhase::kLatched;
  s.t_entered_s = s.t_latched_s = t;
  return s;
}

TEST(Latch, FreeToContactToLatched) {
  LatchState s;
  LatchInputs in = nominal_inputs(1.0);
  in.nozzle_distance_m = 0.3;  // outside the capture radius
  EXPECT_FALSE(advance_latch(kLatch, kEnvelope, &s, in));
  in.nozzle_distance_m = 0.2;
  in.relative_speed_mps = 2.0;  // too fast
  EXPECT_FALSE(advance_latch(kLatch, kEnvelope, &s, in));
  in.relative_speed_mps = 0.3;
  auto tr = advance_latch(kLatch, kEnvelope, &s, in);
  ASSERT_TRUE(tr);
  EXPECT_EQ(tr->from, LatchPhase::kFree);
  EXPECT_EQ(tr->to, LatchPhase::kContact);
  EXPECT_EQ(tr->cause, LatchCause::kCapture);
  EXPECT_EQ(tr->t_s, 1.0);
  in.t_s = 1.19;  // before the latch time
  EXPECT_FALSE(advance_latch(kLatch, kEnvelope, &s, in));
  in.t_s = 1.25;  // (1.2 - 1.0 rounds below 0.2: a latch closes one step late, never early)
  tr = advance_latch(kLatch, kEnvelope, &s, in);
  ASSERT_TRUE(tr);
  EXPECT_EQ(tr->to, LatchPhase::kLatched);
  EXPECT_EQ(tr->cause, LatchCause::kLatchClosed);
  EXPECT_EQ(s.t_latched_s, 1.25);
}

TEST(Latch, ContactLostBeyondRadiusPlusHysteresis) {
  LatchState s;
  ASSERT_TRUE(advance_latch(kLatch, kEnvelope, &s, nominal_inputs(0.0)));
  LatchInputs in = nominal_inputs(0.05);
  in.nozzle_distance_m = 0.29;  // beyond the radius, inside radius + hysteresis: stays
  EXPECT_FALSE(advance_latch(kLatch, kEnvelope, &s, in));
  in.nozzle_distance_m = 0.31;
  const auto tr = advance_latch(kLatch, kEnvelope, &s, in);
  ASSERT_TRUE(tr);
  EXPECT_EQ(tr->to, LatchPhase::kFree);
  EXPECT_EQ(tr->cause, LatchCause::kLostContact);
}

TEST(Latch, ContactDoesNotChatterOnTheCaptureRadius) {
  // The nozzle sits on the capture radius with +-1 um of noise for 10 s at 240 Hz; latching is
  // disabled (long latch time) so only free/contact can alternate. One transition, no more.
  LatchParams lp = kLatch;
  lp.latch_time_s = 1e6;
  auto transitions = [&](const LatchParams& params) {
    LatchState s;
    int n = 0;
    for (int i = 0; i < 2400; ++i) {
      LatchInputs in = nominal_inputs(i / 240.0);
      in.nozzle_distance_m = params.capture_radius_m + ((i % 2) ? 1e-6 : -1e-6);
      n += advance_latch(params, kEnvelope, &s, in) ? 1 : 0;
    }
    return n;
  };
  EXPECT_EQ(transitions(lp), 1);
  // Teeth: without hysteresis the same input chatters at every step.
  lp.capture_hysteresis_m = 0.0;
  EXPECT_GT(transitions(lp), 1000);
}

// The capture test bounds the relative speed's magnitude: a receptacle passing sideways or moving
// away fast is refused like one ramming the nozzle, whatever the signed closure rate says.
TEST(Latch, CaptureBoundsTheRelativeSpeedInEveryDirection) {
  for (double closure : {3.0, 0.0, -3.0}) {  // ramming, passing sideways, moving away
    LatchState s;
    LatchInputs in = nominal_inputs(0.0);
    in.relative_speed_mps = 3.0;
    in.closure_rate_mps = closure;
    EXPECT_FALSE(advance_latch(kLatch, kEnvelope, &s, in)) << closure;
    in.relative_speed_mps = 1.0;  // within the 1.5 m/s bound, moving away or not
    in.closure_rate_mps = closure / 3.0;
    EXPECT_TRUE(advance_latch(kLatch, kEnvelope, &s, in)) << closure;
  }
}

TEST(Latch, CaptureKinematicsOfARelativeMotion) {
  const CaptureKinematics c = capture_kinematics(Vec3(0.3, 0, 0.4), Vec3(-1, 2, 2));
  EXPECT_DOUBLE_EQ(c.distance_m, 0.5);
  EXPECT_DOUBLE_EQ(c.closure_rate_mps, -(0.3 * -1 + 0.4 * 2) / 0.5);  // opening at 1 m/s
  EXPECT_DOUBLE_EQ(c.relative_speed_mps, 3.0);
  EXPECT_EQ(capture_kinematics(Vec3::Zero(), Vec3(1, 0, 0)).closure_rate_mps, 0.0);
}

struct CauseCase {
  const char* name;
  void (*perturb)(LatchInputs*);
  LatchCause cause;
};

TEST(Latch, EveryDisconnectCause) {
  const CauseCase cases[] = {
      {"elevation high", [](LatchInputs* in) { in->elevation_rad = 40.5 * kDeg; },
       LatchCause::kElevationLimit},
      {"elevation low", [](LatchInputs* in) { in->elevation_rad = 19.5 * kDeg; },
       LatchCause::kElevationLimit},
      {"azimuth right", [](LatchInputs* in) { in->azimuth_rad = 15.5 * kDeg; },
       LatchCause::kAzimuthLimit},
      {"azimuth left", [](LatchInputs* in) { in->azimuth_rad = -15.5 * kDeg; },
       LatchCause::kAzimuthLimit},
      {"too short", [](LatchInputs* in) { in->length_m = 10.9; }, LatchCause::kExtensionLimit},
      {"too long", [](LatchInputs* in) { in->length_m = 17.1; }, LatchCause::kExtensionLimit},
      {"load", [](LatchInputs* in) { in->nozzle_load_N = 1.01e5; }, LatchCause::kNozzleLoad},
      {"boom strike", [](LatchInputs* in) { in->boom_strike = true; }, LatchCause::kBoomStrike},
      {"command", [](LatchInputs* in) { in->disconnect_command = true; }, LatchCause::kCommand},
  };
  for (const auto& c : cases) {
    LatchState s = latched_at(0.0);
    EXPECT_FALSE(advance_latch(kLatch, kEnvelope, &s, nominal_inputs(1.0))) << c.name;
    LatchInputs in = nominal_inputs(2.0);
    c.perturb(&in);
    const auto tr = advance_latch(kLatch, kEnvelope, &s, in);
    ASSERT_TRUE(tr) << c.name;
    EXPECT_EQ(tr->from, LatchPhase::kLatched) << c.name;
    EXPECT_EQ(tr->to, LatchPhase::kDisconnect) << c.name;
    EXPECT_EQ(tr->cause, c.cause) << c.name;
    EXPECT_EQ(tr->t_s, 2.0) << c.name;
  }
}

TEST(Latch, CommandInContactAndRearmAfterTheDelay) {
  LatchState s;
  ASSERT_TRUE(advance_latch(kLatch, kEnvelope, &s, nominal_inputs(0.0)));
  LatchInputs in = nominal_inputs(0.1);
  in.disconnect_command = true;
  auto tr = advance_latch(kLatch, kEnvelope, &s, in);
  ASSERT_TRUE(tr);
  EXPECT_EQ(tr->from, LatchPhase::kContact);
  EXPECT_EQ(tr->cause, LatchCause::kCommand);
  // Inside the capture radius, but no contact during the rearm delay.
  EXPECT_FALSE(advance_latch(kLatch, kEnvelope, &s, nominal_inputs(0.1 + 4.99)));
  tr = advance_latch(kLatch, kEnvelope, &s, nominal_inputs(0.1 + 5.0));
  ASSERT_TRUE(tr);
  EXPECT_EQ(tr->to, LatchPhase::kFree);
  EXPECT_EQ(tr->cause, LatchCause::kRearmed);
  tr = advance_latch(kLatch, kEnvelope, &s, nominal_inputs(5.2));
  ASSERT_TRUE(tr);
  EXPECT_EQ(tr->to, LatchPhase::kContact);
}

TEST(Latch, BoomStrikeInContactDisconnectsAndOutranksACommand) {
  LatchState s;
  ASSERT_TRUE(advance_latch(kLatch, kEnvelope, &s, nominal_inputs(0.0)));  // free -> contact
  LatchInputs in = nominal_inputs(0.1);
  in.boom_strike = true;
  in.disconnect_command = true;
  const auto tr = advance_latch(kLatch, kEnvelope, &s, in);
  ASSERT_TRUE(tr);
  EXPECT_EQ(tr->from, LatchPhase::kContact);
  EXPECT_EQ(tr->to, LatchPhase::kDisconnect);
  EXPECT_EQ(tr->cause, LatchCause::kBoomStrike);
  // A strike while free changes nothing (the event is the monitor's; nothing to disconnect).
  LatchState free_state;
  LatchInputs far = nominal_inputs(0.0);
  far.nozzle_distance_m = 5.0;
  far.boom_strike = true;
  EXPECT_FALSE(advance_latch(kLatch, kEnvelope, &free_state, far));
}

TEST(Latch, NamesAreTheEventWords) {
  EXPECT_EQ(cause_name(LatchCause::kBoomStrike), "boom_strike");
  EXPECT_EQ(phase_name(LatchPhase::kDisconnect), "disconnect");
  EXPECT_EQ(cause_name(LatchCause::kElevationLimit), "elevation_limit");
  EXPECT_EQ(cause_name(LatchCause::kExtensionLimit), "extension_limit");
  EXPECT_EQ(cause_name(LatchCause::kNozzleLoad), "nozzle_load");
}

TEST(Latch, TheStateColumnsCodesAreThePhasesInOrder) {
  // The binary time history's fixed codes of the `state` column are the phases' names, in the
  // enum's order, every phase with one.
  const LatchPhase phases[] = {LatchPhase::kFree, LatchPhase::kContact, LatchPhase::kLatched,
                               LatchPhase::kDisconnect};
  ASSERT_EQ(aar::kLatchStateCodes.size(), std::size(phases));
  for (std::size_t i = 0; i < std::size(phases); ++i) {
    EXPECT_EQ(static_cast<std::size_t>(phases[i]), i);
    EXPECT_EQ(aar::kLatchStateCodes[i], phase_name(phases[i]));
  }
}

// ---- through AnalyticalBoom: geometry drives the causes, loads only when latched -------------
TEST(AnalyticalBoom, ZeroLoadUnlessLatchedAndRampedWhenLatched) {
  BoomParams p;
  p.tuning.K_rtheta_Nm_per_rad = 1e5;
  const BoomGeometry& g = p.geometry;
  // UARRSI 0.1 m below the free nozzle, closing slowly (moving up at 0.2 m/s).
  const Vec3 p_nom = p_TP_nozzle(g, 0, 0, g.nominal_x_m);
  const Vec3 down_TP = R_TB_TP(g).transpose() * Vec3(0, 0, 0.1);
  const OwnshipKinematics o = ownship_with_uarrsi_at(g, p_nom + down_TP, Vec3(0, 0, -0.2));
  AnalyticalBoom b(p);
  BoomStep s = b.update(0.0, still_tanker(), o);  // -> contact
  ASSERT_EQ(s.phase, LatchPhase::kContact);
  EXPECT_NEAR(s.nozzle_distance_m, 0.1, 1e-12);
  EXPECT_NEAR(s.closure_rate_mps, 0.2, 1e-12);
  EXPECT_EQ(s.F_OB_applied_N, Vec3::Zero());
  EXPECT_GT(s.loads.F_OB_N.norm(), 100.0);  // what latching would give: not zero
  s = b.update(0.2, still_tanker(), o);     // -> latched
  ASSERT_EQ(s.phase, LatchPhase::kLatched);
  // Ramp: F_rmpinit at latch, (F_rmpinit + 1)/2 at t_rmp/2, 1 from t_rmp on; likewise M.
  EXPECT_EQ(s.F_rmp, 0.25);
  EXPECT_EQ(s.M_rmp, 0.25);
  EXPECT_LT((s.F_OB_applied_N - 0.25 * s.loads.F_OB_N).norm(), 1e-12 * s.loads.F_OB_N.norm());
  s = b.update(1.2, still_tanker(), o);
  EXPECT_DOUBLE_EQ(s.F_rmp, 0.625);
  EXPECT_DOUBLE_EQ(s.M_rmp, 0.625);
  EXPECT_LT((s.M_OB_applied_Nm - 0.625 * s.loads.M_OB_Nm).norm(), 1e-12 * s.loads.M_OB_Nm.norm());
  s = b.update(2.2, still_tanker(), o);
  EXPECT_EQ(s.F_rmp, 1.0);
  s = b.update(9.0, still_tanker(), o);
  EXPECT_EQ(s.M_rmp, 1.0);
  EXPECT_EQ(s.F_OB_applied_N, s.loads.F_OB_N);
  s = b.update(9.1, still_tanker(), o, /*disconnect_command=*/true);
  ASSERT_EQ(s.phase, LatchPhase::kDisconnect);
  EXPECT_EQ(s.F_OB_applied_N, Vec3::Zero());
  EXPECT_EQ(s.M_OB_applied_Nm, Vec3::Zero());
  EXPECT_EQ(s.F_rmp, 0.0);
}

// update_into() reuses the caller's BoomStep: every field must be written on every call, or a
// value of an earlier phase (the ramp, the applied loads, the last transition) would leak into
// the next. Two booms fly the same free -> contact -> latched -> disconnect -> free sequence, one
// returning a fresh BoomStep each time, the other writing one BoomStep over and over.
TEST(AnalyticalBoom, UpdateIntoAReusedStepEqualsAFreshUpdate) {
  BoomParams p;
  p.latch.rearm_delay_s = 1.0;
  const BoomGeometry& g = p.geometry;
  const Vec3 p_nom = p_TP_nozzle(g, 0, 0, g.nominal_x_m);
  const OwnshipKinematics near = ownship_with_uarrsi_at(g, p_nom + Vec3(0.02, 0.05, 0.1));
  const OwnshipKinematics far = ownship_with_uarrsi_at(g, p_nom + Vec3(0.0, 1.5, 0.0));
  AnalyticalBoom fresh(p), reused(p);
  BoomStep out;
  int transitions = 0;
  for (int i = 0; i <= 700; ++i) {
    const double t = 0.01 * i;
    const OwnshipKinematics& o = t < 5.0 || t > 6.5 ? near : far;  // leaves at 5 s: the envelope
    const bool command = i == 300;                                 // disconnect at 3 s
    const BoomStep a = fresh.update(t, still_tanker(), o, command);
    reused.update_into(&out, t, still_tanker(), o, command);
    ASSERT_EQ(a.phase, out.phase) << t;
    ASSERT_EQ(a.transition.has_value(), out.transition.has_value()) << t;
    if (a.transition) {
      ++transitions;
      EXPECT_EQ(a.transition->cause, out.transition->cause);
    }
    EXPECT_EQ(a.F_rmp, out.F_rmp) << t;
    EXPECT_EQ(a.M_rmp, out.M_rmp) << t;
    EXPECT_EQ(a.F_OB_applied_N, out.F_OB_applied_N) << t;
    EXPECT_EQ(a.M_OB_applied_Nm, out.M_OB_applied_Nm) << t;
    EXPECT_EQ(a.coordinates.p_TP_nozzle_m, out.coordinates.p_TP_nozzle_m) << t;
    EXPECT_EQ(a.nozzle_distance_m, out.nozzle_distance_m) << t;
    EXPECT_EQ(a.loads.F_OB_N, out.loads.F_OB_N) << t;
  }
  // capture, latch, command, rearm, capture, latch, and the envelope (azimuth) at 5 s.
  EXPECT_GE(transitions, 6);
}

TEST(AnalyticalBoom, GeometryReachesEachEnvelopeCause) {
  BoomParams p;
  const BoomGeometry& g = p.geometry;
  struct Case {
    double theta, psi, x;
    LatchCause cause;
  } cases[] = {{11 * kDeg, 0, 2.5, LatchCause::kElevationLimit},
               {-11 * kDeg, 0, 2.5, LatchCause::kElevationLimit},
               {0, 16 * kDeg, 2.5, LatchCause::kAzimuthLimit},
               {0, 0, 6.1 - 0.0, LatchCause::kExtensionLimit},  // L = 10.9 m
               {0, 0, -0.1, LatchCause::kExtensionLimit}};      // L = 17.1 m: pulled out
  for (const auto& c : cases) {
    AnalyticalBoom b(p);
    b.start_latched(0.0);
    const BoomStep s = b.update(1.0, still_tanker(),
                                ownship_with_uarrsi_at(g, p_TP_nozzle(g, c.theta, c.psi, c.x)));
    ASSERT_TRUE(s.transition);
    EXPECT_EQ(s.transition->cause, c.cause) << c.theta << " " << c.psi << " " << c.x;
  }
  // Nozzle load over the limit.
  p.latch.nozzle_load_limit_N = 1000;  // below K_x x = 5000 N
  p.tuning.F_rmpinit = 1.0;
  AnalyticalBoom b(p);
  b.start_latched(0.0);
  const BoomStep s =
      b.update(0.5, still_tanker(), ownship_with_uarrsi_at(g, p_TP_nozzle(g, 0, 0, 2.5)));
  ASSERT_TRUE(s.transition);
  EXPECT_EQ(s.transition->cause, LatchCause::kNozzleLoad);
}

// A pass at 2, 3 or 5 m/s through the free nozzle, sideways, upwards or moving away from it, with
// the settings under which a bound on the signed closure rate alone would let it latch: a large
// hysteresis (the contact outlasts the latch time) or no latch time at all. 240 Hz for 1 s.
TEST(AnalyticalBoom, AFastPassInAnyDirectionNeverLatches) {
  struct Settings {
    double hysteresis_m, latch_time_s;
  };
  for (const Settings set : {Settings{0.5, 0.2}, Settings{0.05, 0.0}}) {
    BoomParams p;
    p.latch.capture_hysteresis_m = set.hysteresis_m;
    p.latch.latch_time_s = set.latch_time_s;
    const BoomGeometry& g = p.geometry;
    const Vec3 p_nom = p_TP_nozzle(g, 0, 0, g.nominal_x_m);
    const Vec3 u_TP_away = p_nom.normalized();  // down the boom, away from the pivot
    auto latches = [&](const Vec3& dir_TP, double speed_mps, double t_at_nozzle_s) {
      AnalyticalBoom b(p);
      const Vec3 v_W = R_TB_TP(g) * dir_TP * speed_mps;  // TB is W: the tanker is still and level
      for (int i = 0; i <= 240; ++i) {
        const double t = i / 240.0;
        const Vec3 at = p_nom + dir_TP * speed_mps * (t - t_at_nozzle_s);
        const BoomStep s = b.update(t, still_tanker(), ownship_with_uarrsi_at(g, at, v_W));
        if (s.phase == LatchPhase::kLatched) return true;
      }
      return false;
    };
    const Vec3 sideways = Vec3::UnitY(), up = -Vec3::UnitZ();
    for (double speed_mps : {2.0, 3.0, 5.0}) {
      EXPECT_FALSE(latches(sideways, speed_mps, 0.5)) << set.hysteresis_m << " " << speed_mps;
      EXPECT_FALSE(latches(up, speed_mps, 0.5)) << set.hysteresis_m << " " << speed_mps;
      // From the nozzle, away from it.
      EXPECT_FALSE(latches(u_TP_away, speed_mps, 0.0)) << set.hysteresis_m << " " << speed_mps;
    }
    // Teeth: the same passes at 1 m/s, within the bound, are captured and latch.
    EXPECT_TRUE(latches(sideways, 1.0, 0.5)) << set.hysteresis_m;
    EXPECT_TRUE(latches(u_TP_away, 1.0, 0.0)) << set.hysteresis_m;
  }
}

// start_latched(t) begins in steady contact: the ramp is complete at t itself.
TEST(AnalyticalBoom, StartLatchedHasTheRampCompleteAtItsTime) {
  BoomParams p;  // F_rmpinit = M_rmpinit = 0.25, t_rmp = 2 s
  p.tuning.K_rpsi_Nm_per_rad = 1e5;
  const BoomGeometry& g = p.geometry;
  AnalyticalBoom b(p);
  b.start_latched(10.0);
  const OwnshipKinematics o = ownship_with_uarrsi_at(g, p_TP_nozzle(g, 0.01, 0.02, 3.0));
  const BoomStep s = b.update(10.0, still_tanker(), o);
  EXPECT_FALSE(s.transition);
  ASSERT_EQ(s.phase, LatchPhase::kLatched);
  EXPECT_EQ(s.F_rmp, 1.0);
  EXPECT_EQ(s.M_rmp, 1.0);
  EXPECT_EQ(s.F_OB_applied_N, s.loads.F_OB_N);
  EXPECT_EQ(s.M_OB_applied_Nm, s.loads.M_OB_Nm);
  EXPECT_GT(s.F_OB_applied_N.norm(), 100.0);
  EXPECT_EQ(b.latch().t_latched_s, 10.0 - p.tuning.t_rmp_s);
}

// Values that make no physical sense are refused, each naming its field.
TEST(AnalyticalBoom, RefusesValuesThatMakeNoPhysicalSense) {
  const double inf = std::numeric_limits<double>::infinity();
  const struct {
    const char* expected_text;
    void (*set)(BoomParams*, double);
    double value;
  } cases[] = {
      {"envelope.length_max_m: found 30",
       [](BoomParams* p, double v) { p->envelope.length_max_m = v; }, 30},
      {"envelope.length_max_m: found inf",
       [](BoomParams* p, double v) { p->envelope.length_max_m = v; }, inf},
      {"envelope.length_min_m: found 5",
       [](BoomParams* p, double v) { p->envelope.length_min_m = v; }, 5},
      {"latch.capture_radius_m: found 20",
       [](BoomParams* p, double v) { p->latch.capture_radius_m = v; }, 20},
      {"latch.capture_hysteresis_m: found inf",
       [](BoomParams* p, double v) { p->latch.capture_hysteresis_m = v; }, inf},
      {"latch.max_closure_rate_mps: found inf",
       [](BoomParams* p, double v) { p->latch.max_closure_rate_mps = v; }, inf},
      {"latch.nozzle_load_limit_N: found inf",
       [](BoomParams* p, double v) { p->latch.nozzle_load_limit_N = v; }, inf},
      {"options.constant_length_m: found 30",
       [](BoomParams* p, double v) {
         p->options.length_model = LengthModel::kConstant;
         p->options.constant_length_m = v;
       },
       30},
      {"options.tip_force_model: found exact with a constant d_b",
       [](BoomParams* p, double) {
         p->options.length_model = LengthModel::kConstant;
         p->options.tip_force_model = TipForceModel::kExact;
       },
       0},
  };
  for (const auto& c : cases) {
    BoomParams p;
    c.set(&p, c.value);
    EXPECT_NE(validation_error(p).find(c.expected_text), std::string::npos) << validation_error(p);
    EXPECT_THROW(AnalyticalBoom{p}, std::invalid_argument) << c.expected_text;
  }
  // The limits themselves are accepted.
  BoomParams p;
  p.envelope.length_max_m = p.geometry.full_length_m;
  p.envelope.length_min_m = p.geometry.full_length_m - p.geometry.telescope_travel_m;
  p.latch.capture_radius_m = kMaxCaptureRadius_m;
  p.latch.max_closure_rate_mps = kMaxCaptureSpeed_mps;
  EXPECT_EQ(validation_error(p), "");
}

TEST(AnalyticalBoom, RefusesBadParameters) {
  BoomParams p;
  p.tuning.B_x_Ns_per_m = -1;
  try {
    AnalyticalBoom b(p);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("B_x: found -1, expected a finite number >= 0"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace aar::boom
