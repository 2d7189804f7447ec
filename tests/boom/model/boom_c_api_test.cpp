// Tests of the C API (aar/boom/model/boom.h): through a client written in C
// (c_client/boom_c_client.c) its error handling and the same loads as the C++ API for the same
// states; directly, what a host simulator's integrator needs (version, tuning by name, latch save
// and restore, boom strikes, pose, non-finite states refused, independent instances on two
// threads).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "aar/boom/model/analytical_boom.hpp"
#include "c_client/boom_c_client.h"
#include "support/boom_fixtures.hpp"

namespace aar::boom {
namespace {

aar_boom_body_state to_c(const Vec3& p, const Vec3& v, const Mat3& R, const Vec3& w) {
  aar_boom_body_state s{};
  for (int i = 0; i < 3; ++i) {
    s.p_W_m[i] = p[i];
    s.v_W_mps[i] = v[i];
    s.w_B_radps[i] = w[i];
    for (int j = 0; j < 3; ++j) s.R_W_B[3 * i + j] = R(i, j);
  }
  return s;
}

TEST(BoomCApi, ErrorCodesAndMessages) {
  char why[200] = "";
  EXPECT_EQ(c_client_error_checks(why, sizeof why), 0) << why;
}

TEST(BoomCApi, SameLoadsAsTheCppApi) {
  BoomParams p;
  p.tuning.K_rtheta_Nm_per_rad = 3e5;
  p.tuning.K_rpsi_Nm_per_rad = 2e5;
  TankerKinematics t;
  t.p_W_m = Vec3(100, -40, -7600);
  t.v_W_mps = Vec3(200, 30, 1);
  t.R_W_TB = Eigen::AngleAxisd(0.4, Vec3(0.1, 0.2, 1).normalized()).toRotationMatrix();
  t.w_TB_radps = Vec3(0.001, -0.002, 0.02);
  const Vec3 p_TB_u =
      p.geometry.p_TB_pivot_m + R_TB_TP(p.geometry) * p_TP_nozzle(p.geometry, 0.05, -0.07, 3.2);
  OwnshipKinematics o;
  o.R_W_OB = t.R_W_TB * Eigen::AngleAxisd(0.03, Vec3::UnitY()).toRotationMatrix();
  o.p_W_m = t.p_W_m + t.R_W_TB * p_TB_u - o.R_W_OB * p.geometry.p_OB_uarrsi_m;
  o.v_W_mps = t.v_W_mps + Vec3(0.3, -0.2, 0.1);
  o.w_OB_radps = Vec3(0.01, 0.02, -0.01);
  const aar_boom_body_state ct = to_c(t.p_W_m, t.v_W_mps, t.R_W_TB, t.w_TB_radps);
  const aar_boom_body_state co = to_c(o.p_W_m, o.v_W_mps, o.R_W_OB, o.w_OB_radps);
  for (int moments_paper : {0, 1}) {
    for (int tip_exact : {0, 1}) {
      BoomParams pp = p;
      pp.options.moment_model = moments_paper ? MomentModel::kPaper : MomentModel::kExact;
      pp.options.tip_force_model = tip_exact ? TipForceModel::kExact : TipForceModel::kPaper;
      AnalyticalBoom cpp(pp);
      cpp.start_latched(0.0);
      const BoomStep s = cpp.update(1.2, t, o);
      aar_boom_output out{};
      ASSERT_EQ(c_client_latched_loads(&ct, &co, moments_paper, tip_exact, 1.2, &out), AAR_BOOM_OK);
      // The same code behind both: identical to the last bit.
      EXPECT_EQ(out.F_rmp, s.F_rmp);
      EXPECT_EQ(out.M_rmp, s.M_rmp);
      EXPECT_EQ(out.phase, static_cast<int>(LatchPhase::kLatched));
      for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(out.F_TR_N[i], s.loads.F_TR_N[i]);
        EXPECT_EQ(out.F_OB_N[i], s.loads.F_OB_N[i]);
        EXPECT_EQ(out.M_OB_Nm[i], s.loads.M_OB_Nm[i]);
        EXPECT_EQ(out.F_OB_applied_N[i], s.F_OB_applied_N[i]);
        EXPECT_EQ(out.M_OB_applied_Nm[i], s.M_OB_applied_Nm[i]);
      }
      EXPECT_EQ(out.theta_dot_radps, s.coordinates.theta_dot_radps);
      EXPECT_GT(std::abs(out.F_OB_applied_N[1]), 10.0);  // a case with real loads
    }
  }
}

TEST(BoomCApi, StateWalkThroughEveryPhase) {
  const BoomGeometry g;
  const OwnshipKinematics o = test::ownship_with_uarrsi_at(g, p_TP_nozzle(g, 0, 0, g.nominal_x_m));
  const aar_boom_body_state ct = to_c(Vec3::Zero(), Vec3::Zero(), Mat3::Identity(), Vec3::Zero());
  const aar_boom_body_state co = to_c(o.p_W_m, o.v_W_mps, o.R_W_OB, o.w_OB_radps);
  char why[200] = "";
  EXPECT_EQ(c_client_state_walk(&ct, &co, why, sizeof why), 0) << why;
}

// The ownship's UARRSI 0.14 m from the free nozzle (0.1 m up the boom, a little low and to the
// right), inside the capture radius, the ownship moving at a few cm/s: loads in every axis once
// latched. `at(t)` gives the ownship's state at t.
struct LatchedCase {
  BoomParams p;
  aar_boom_body_state tanker{};
  aar_boom_body_state at(double t_s) const {
    const BoomGeometry& g = p.geometry;
    const Vec3 v_W(0.03, -0.02, 0.04);
    const Vec3 p_TP = p_TP_nozzle(g, 0.004, 0.006, 2.6);
    const OwnshipKinematics o = test::ownship_with_uarrsi_at(g, p_TP, v_W);
    return to_c(o.p_W_m + v_W * t_s, v_W, o.R_W_OB, Vec3(0.0, 0.01, 0.0));
  }
  LatchedCase() {
    p.tuning.K_rtheta_Nm_per_rad = 2e5;
    p.tuning.K_rpsi_Nm_per_rad = 1e5;
    tanker = to_c(Vec3::Zero(), Vec3::Zero(), Mat3::Identity(), Vec3::Zero());
  }
};

aar_boom* create(const aar_boom_params& c) {
  aar_boom* b = nullptr;
  char msg[256] = "";
  EXPECT_EQ(aar_boom_create(&c, &b, msg, sizeof msg), AAR_BOOM_OK) << msg;
  return b;
}

TEST(BoomCApi, VersionIsTheHeadersAndTheProjects) {
  int major = -1, minor = -1, patch = -1;
  const std::string v = aar_boom_version(&major, &minor, &patch);
  EXPECT_EQ(v, AAR_BOOM_VERSION_STRING);
  EXPECT_EQ(v, std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch));
  EXPECT_EQ(major, AAR_BOOM_VERSION_MAJOR);
  EXPECT_EQ(minor, AAR_BOOM_VERSION_MINOR);
  EXPECT_EQ(patch, AAR_BOOM_VERSION_PATCH);
  EXPECT_EQ(std::string(aar_boom_version(nullptr, nullptr, nullptr)), v);
  // (That the numbers are CMakeLists.txt's project(VERSION) is checked when boom_c.cpp compiles.)
}

// aar_boom_start_latched(t_s) as its header says: latched in steady contact, the ramp complete at
// t_s itself (F_rmpinit is 0.25, t_rmp 2 s).
TEST(BoomCApi, StartLatchedHasTheRampCompleteAtItsTime) {
  const LatchedCase k;
  aar_boom_params c;
  aar_boom_default_params(&c);
  aar_boom* b = create(c);
  ASSERT_EQ(aar_boom_start_latched(b, 5.0), AAR_BOOM_OK);
  const aar_boom_body_state o = k.at(0.0);
  aar_boom_output out{};
  ASSERT_EQ(aar_boom_advance(b, 5.0, &k.tanker, &o, 0, &out), AAR_BOOM_OK);
  EXPECT_EQ(out.phase, AAR_BOOM_LATCHED);
  EXPECT_FALSE(out.transitioned);
  EXPECT_EQ(out.F_rmp, 1.0);
  EXPECT_EQ(out.M_rmp, 1.0);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(out.F_OB_applied_N[i], out.F_OB_N[i]) << i;
  aar_boom_latch_state s{};
  ASSERT_EQ(aar_boom_save_latch(b, &s), AAR_BOOM_OK);
  EXPECT_EQ(s.t_latched_s, 5.0 - c.t_rmp);
  aar_boom_destroy(b);
}

// A NaN or an infinity anywhere in the time or a body state is refused before the state machine
// runs: status AAR_BOOM_ERROR_NON_FINITE, the output untouched, the latch state unchanged, and
// the next good call gives exactly what a boom that never saw the bad one gives.
TEST(BoomCApi, NonFiniteStateIsAnErrorAndChangesNothing) {
  const LatchedCase k;
  aar_boom_params c;
  aar_boom_default_params(&c);
  c.K_rtheta = k.p.tuning.K_rtheta_Nm_per_rad;
  c.K_rpsi = k.p.tuning.K_rpsi_Nm_per_rad;
  aar_boom* b = create(c);
  aar_boom* clean = create(c);
  ASSERT_EQ(aar_boom_start_latched(b, 0.0), AAR_BOOM_OK);
  ASSERT_EQ(aar_boom_start_latched(clean, 0.0), AAR_BOOM_OK);
  const double bad_values[] = {std::nan(""), std::numeric_limits<double>::infinity(),
                               -std::numeric_limits<double>::infinity()};
  int refused = 0;
  for (const double bad : bad_values) {
    // Every double of both body states, one at a time, then the time itself.
    const int n = static_cast<int>(sizeof(aar_boom_body_state) / sizeof(double));
    for (int which = 0; which < 2 * n + 1; ++which) {
      aar_boom_body_state t = k.tanker, o = k.at(0.5);
      double t_s = 0.5;
      if (which < n) {
        reinterpret_cast<double*>(&t)[which] = bad;
      } else if (which < 2 * n) {
        reinterpret_cast<double*>(&o)[which - n] = bad;
      } else {
        t_s = bad;
      }
      aar_boom_output out;
      std::memset(&out, 0x5a, sizeof out);
      aar_boom_output sentinel;
      std::memset(&sentinel, 0x5a, sizeof sentinel);
      aar_boom_latch_state before{}, after{};
      aar_boom_save_latch(b, &before);
      EXPECT_EQ(aar_boom_advance(b, t_s, &t, &o, 0, &out), AAR_BOOM_ERROR_NON_FINITE) << which;
      EXPECT_EQ(aar_boom_evaluate(b, t_s, &t, &o, &out), AAR_BOOM_ERROR_NON_FINITE) << which;
      EXPECT_EQ(std::memcmp(&out, &sentinel, sizeof out), 0) << which;
      aar_boom_save_latch(b, &after);
      EXPECT_EQ(after.phase, AAR_BOOM_LATCHED) << which;
      EXPECT_EQ(std::memcmp(&before, &after, sizeof before), 0) << which;
      ++refused;
    }
  }
  EXPECT_EQ(refused, 3 * (2 * 18 + 1));
  EXPECT_EQ(aar_boom_start_latched(b, std::nan("")), AAR_BOOM_ERROR_NON_FINITE);
  aar_boom_output out{}, ref{};
  const aar_boom_body_state o = k.at(1.0);
  ASSERT_EQ(aar_boom_advance(b, 1.0, &k.tanker, &o, 0, &out), AAR_BOOM_OK);
  ASSERT_EQ(aar_boom_advance(clean, 1.0, &k.tanker, &o, 0, &ref), AAR_BOOM_OK);
  EXPECT_EQ(std::memcmp(&out, &ref, sizeof out), 0);
  EXPECT_EQ(out.phase, AAR_BOOM_LATCHED);
  aar_boom_destroy(b);
  aar_boom_destroy(clean);
}

// The C API refuses what the library refuses: the same values that make no physical sense.
TEST(BoomCApi, RefusesParameterValuesThatMakeNoPhysicalSense) {
  const double inf = std::numeric_limits<double>::infinity();
  const struct {
    const char* field;
    void (*set)(aar_boom_params*, double);
    double value;
  } cases[] = {
      {"envelope.length_max_m", [](aar_boom_params* p, double v) { p->length_max_m = v; }, 30},
      {"envelope.length_max_m", [](aar_boom_params* p, double v) { p->length_max_m = v; }, inf},
      {"latch.capture_radius_m", [](aar_boom_params* p, double v) { p->capture_radius_m = v; }, 20},
      {"latch.max_closure_rate_mps",
       [](aar_boom_params* p, double v) { p->max_closure_rate_mps = v; }, inf},
      {"options.tip_force_model",
       [](aar_boom_params* p, double) {
         p->d_b_constant = 1;
         p->tip_forces_exact = 1;
       },
       0},
  };
  for (const auto& c : cases) {
    aar_boom_params p;
    aar_boom_default_params(&p);
    c.set(&p, c.value);
    aar_boom* b = nullptr;
    char msg[256] = "";
    EXPECT_EQ(aar_boom_create(&p, &b, msg, sizeof msg), AAR_BOOM_ERROR_BAD_PARAMETER) << c.field;
    EXPECT_EQ(b, nullptr);
    EXPECT_NE(std::string(msg).find(c.field), std::string::npos) << msg;
  }
}

// The nine tuning parameters by name on a live, latched boom: read, changed (by field name or
// scenario key), refused when unknown or out of range, and the latch state and ramp kept.
TEST(BoomCApi, TuningParametersByNameOnALiveBoom) {
  aar_boom_params c;
  aar_boom_default_params(&c);
  aar_boom* b = create(c);
  const double defaults[] = {c.K_rtheta, c.B_rtheta,  c.K_rpsi,    c.B_rpsi, c.K_x,
                             c.B_x,      c.F_rmpinit, c.M_rmpinit, c.t_rmp};
  for (int i = 0; i < 9; ++i) {
    const char* name = aar_boom_param_name(i);
    ASSERT_NE(name, nullptr) << i;
    double v = -1;
    EXPECT_EQ(aar_boom_get_param(b, name, &v), AAR_BOOM_OK) << name;
    EXPECT_EQ(v, defaults[i]) << name;
  }
  EXPECT_EQ(aar_boom_param_name(9), nullptr);
  EXPECT_EQ(aar_boom_param_name(-1), nullptr);
  EXPECT_STREQ(aar_boom_param_name(4), "K_x");

  const LatchedCase k;
  aar_boom_output before{}, after{};
  ASSERT_EQ(aar_boom_start_latched(b, 0.0), AAR_BOOM_OK);
  // Half way up a restarted ramp: set F_rmpinit, then latch afresh through the state.
  aar_boom_latch_state s{AAR_BOOM_LATCHED, 0.0, 0.0};
  ASSERT_EQ(aar_boom_restore_latch(b, &s), AAR_BOOM_OK);
  const aar_boom_body_state o = k.at(1.0);
  ASSERT_EQ(aar_boom_advance(b, 1.0, &k.tanker, &o, 0, &before), AAR_BOOM_OK);
  char msg[256] = "";
  EXPECT_EQ(aar_boom_set_param(b, "K_x", 2 * c.K_x, msg, sizeof msg), AAR_BOOM_OK) << msg;
  EXPECT_EQ(aar_boom_set_param(b, "B_x_Ns_per_m", 0.0, msg, sizeof msg), AAR_BOOM_OK) << msg;
  double v = 0;
  EXPECT_EQ(aar_boom_get_param(b, "K_x_N_per_m", &v), AAR_BOOM_OK);
  EXPECT_EQ(v, 2 * c.K_x);
  EXPECT_EQ(aar_boom_get_param(b, "B_x", &v), AAR_BOOM_OK);
  EXPECT_EQ(v, 0.0);
  aar_boom_params now;
  ASSERT_EQ(aar_boom_get_params(b, &now), AAR_BOOM_OK);
  EXPECT_EQ(now.K_x, 2 * c.K_x);
  EXPECT_EQ(now.B_rtheta, c.B_rtheta);
  ASSERT_EQ(aar_boom_evaluate(b, 1.0, &k.tanker, &o, &after), AAR_BOOM_OK);
  EXPECT_EQ(after.phase, AAR_BOOM_LATCHED);
  EXPECT_EQ(after.F_rmp, before.F_rmp);  // the ramp carries on: 0.625 at 1 s of 2
  EXPECT_EQ(after.F_rmp, 0.625);
  EXPECT_DOUBLE_EQ(after.F_x_N, -2 * c.K_x * after.x_m);  // the new spring, no damper
  EXPECT_NE(after.F_x_N, before.F_x_N);

  EXPECT_EQ(aar_boom_set_param(b, "K_xx", 1.0, msg, sizeof msg), AAR_BOOM_ERROR_UNKNOWN_NAME);
  EXPECT_NE(std::string(msg).find("K_xx"), std::string::npos) << msg;
  EXPECT_EQ(aar_boom_get_param(b, "geometry.full_length_m", &v), AAR_BOOM_ERROR_UNKNOWN_NAME);
  EXPECT_EQ(aar_boom_set_param(b, "F_rmpinit", 1.5, msg, sizeof msg), AAR_BOOM_ERROR_BAD_PARAMETER);
  EXPECT_NE(std::string(msg).find("F_rmpinit: found 1.5"), std::string::npos) << msg;
  EXPECT_EQ(aar_boom_set_param(b, "K_x", std::nan(""), msg, sizeof msg),
            AAR_BOOM_ERROR_BAD_PARAMETER);
  EXPECT_EQ(aar_boom_get_param(b, "K_x", &v), AAR_BOOM_OK);
  EXPECT_EQ(v, 2 * c.K_x);  // unchanged by the refused values
  EXPECT_EQ(aar_boom_get_param(b, "F_rmpinit", &v), AAR_BOOM_OK);
  EXPECT_EQ(v, c.F_rmpinit);
  EXPECT_EQ(aar_boom_phase_of(b), AAR_BOOM_LATCHED);
  EXPECT_EQ(aar_boom_get_param(nullptr, "K_x", &v), AAR_BOOM_ERROR_NULL_ARGUMENT);
  EXPECT_EQ(aar_boom_set_param(b, nullptr, 1.0, nullptr, 0), AAR_BOOM_ERROR_NULL_ARGUMENT);
  aar_boom_destroy(b);
}

// A trainer's rewind: save the latch state, fly on through a disconnect, restore it, and the boom
// carries on exactly as one that never disconnected.
// Each of the nine fields of aar_boom_params reaches the parameter of its own name, and comes back
// in the same field: distinct values, so a swapped pair fails.
TEST(BoomCApi, EachTuningFieldIsTheParameterOfItsName) {
  aar_boom_params p;
  aar_boom_default_params(&p);
  p.K_rtheta = 1.0e5;
  p.B_rtheta = 2.1e6;
  p.K_rpsi = 3.0e5;
  p.B_rpsi = 2.4e6;
  p.K_x = 5.0e3;
  p.B_x = 1.6e4;
  p.F_rmpinit = 0.7;
  p.M_rmpinit = 0.8;
  p.t_rmp = 0.9;
  aar_boom* b = nullptr;
  char msg[200] = "";
  ASSERT_EQ(aar_boom_create(&p, &b, msg, sizeof msg), AAR_BOOM_OK) << msg;
  const std::pair<const char*, double> want[] = {
      {"K_rtheta", 1.0e5}, {"B_rtheta", 2.1e6}, {"K_rpsi", 3.0e5},
      {"B_rpsi", 2.4e6},   {"K_x", 5.0e3},      {"B_x", 1.6e4},
      {"F_rmpinit", 0.7},  {"M_rmpinit", 0.8},  {"t_rmp", 0.9}};
  for (const auto& [name, value] : want) {
    double got = 0.0;
    ASSERT_EQ(aar_boom_get_param(b, name, &got), AAR_BOOM_OK) << name;
    EXPECT_EQ(got, value) << name;
  }
  aar_boom_params back;
  ASSERT_EQ(aar_boom_get_params(b, &back), AAR_BOOM_OK);
  EXPECT_EQ(back.K_rtheta, p.K_rtheta);
  EXPECT_EQ(back.B_rpsi, p.B_rpsi);
  EXPECT_EQ(back.K_x, p.K_x);
  EXPECT_EQ(back.t_rmp, p.t_rmp);
  aar_boom_destroy(b);
}

TEST(BoomCApi, SavedLatchStateRewindsTheBoom) {
  const LatchedCase k;
  aar_boom_params c;
  aar_boom_default_params(&c);
  aar_boom* b = create(c);
  aar_boom* never = create(c);
  const aar_boom_body_state o0 = k.at(0.0);
  aar_boom_output out{}, ref{};
  // free -> contact -> latched on both.
  for (aar_boom* x : {b, never}) {
    ASSERT_EQ(aar_boom_advance(x, 0.0, &k.tanker, &o0, 0, &out), AAR_BOOM_OK);
    ASSERT_EQ(aar_boom_advance(x, 0.25, &k.tanker, &o0, 0, &out), AAR_BOOM_OK);
    ASSERT_EQ(out.phase, AAR_BOOM_LATCHED);
  }
  aar_boom_latch_state saved{};
  ASSERT_EQ(aar_boom_save_latch(b, &saved), AAR_BOOM_OK);
  EXPECT_EQ(saved.phase, AAR_BOOM_LATCHED);
  EXPECT_EQ(saved.t_latched_s, 0.25);
  ASSERT_EQ(aar_boom_advance(b, 0.5, &k.tanker, &o0, 1, &out), AAR_BOOM_OK);
  ASSERT_EQ(out.phase, AAR_BOOM_DISCONNECT);
  ASSERT_EQ(aar_boom_restore_latch(b, &saved), AAR_BOOM_OK);
  EXPECT_EQ(aar_boom_phase_of(b), AAR_BOOM_LATCHED);
  const aar_boom_body_state o = k.at(1.0);
  ASSERT_EQ(aar_boom_advance(b, 1.0, &k.tanker, &o, 0, &out), AAR_BOOM_OK);
  ASSERT_EQ(aar_boom_advance(never, 1.0, &k.tanker, &o, 0, &ref), AAR_BOOM_OK);
  EXPECT_EQ(std::memcmp(&out, &ref, sizeof out), 0);
  EXPECT_GT(std::abs(out.F_OB_applied_N[2]), 10.0);
  // Nonsense states are refused and change nothing.
  aar_boom_latch_state bad = saved;
  bad.phase = 7;
  EXPECT_EQ(aar_boom_restore_latch(b, &bad), AAR_BOOM_ERROR_BAD_PARAMETER);
  bad = saved;
  bad.t_latched_s = std::nan("");
  EXPECT_EQ(aar_boom_restore_latch(b, &bad), AAR_BOOM_ERROR_BAD_PARAMETER);
  EXPECT_EQ(aar_boom_phase_of(b), AAR_BOOM_LATCHED);
  aar_boom_destroy(b);
  aar_boom_destroy(never);
}

// A boom strike the host detects, through aar_boom_advance_ex: in contact and when latched it
// disconnects with cause boom_strike; without requests advance_ex is advance.
TEST(BoomCApi, AdvanceExTakesABoomStrike) {
  const LatchedCase k;
  aar_boom_params c;
  aar_boom_default_params(&c);
  const aar_boom_body_state o = k.at(0.0);
  aar_boom_commands strike{0, 1};
  aar_boom_output out{}, ref{};
  for (int latched = 0; latched < 2; ++latched) {
    aar_boom* b = create(c);
    ASSERT_EQ(aar_boom_advance_ex(b, 0.0, &k.tanker, &o, nullptr, &out), AAR_BOOM_OK);
    ASSERT_EQ(out.phase, AAR_BOOM_CONTACT);
    if (latched) {
      ASSERT_EQ(aar_boom_advance_ex(b, 0.25, &k.tanker, &o, nullptr, &out), AAR_BOOM_OK);
      ASSERT_EQ(out.phase, AAR_BOOM_LATCHED);
    }
    ASSERT_EQ(aar_boom_advance_ex(b, 0.3, &k.tanker, &o, &strike, &out), AAR_BOOM_OK);
    EXPECT_EQ(out.phase, AAR_BOOM_DISCONNECT) << latched;
    EXPECT_TRUE(out.transitioned);
    EXPECT_EQ(out.transition_cause, AAR_BOOM_CAUSE_BOOM_STRIKE);
    EXPECT_STREQ(aar_boom_cause_name(out.transition_cause), "boom_strike");
    aar_boom_destroy(b);
  }
  aar_boom* a = create(c);
  aar_boom* b = create(c);
  const aar_boom_commands none{0, 0};
  for (double t : {0.0, 0.1, 0.25, 0.5}) {
    ASSERT_EQ(aar_boom_advance(a, t, &k.tanker, &o, 0, &ref), AAR_BOOM_OK);
    ASSERT_EQ(aar_boom_advance_ex(b, t, &k.tanker, &o, &none, &out), AAR_BOOM_OK);
    EXPECT_EQ(std::memcmp(&out, &ref, sizeof out), 0) << t;
  }
  aar_boom_destroy(a);
  aar_boom_destroy(b);
}

// The pose: latched, the nozzle is the ownship's UARRSI (worked out here from its state) and the
// boom's x axis points from it to the pivot; free, the nozzle is the contact point, the nominal
// nozzle (-37.057, 0, 7.25) m in TB for the defaults; W follows the tanker's attitude.
TEST(BoomCApi, PoseOfTheLatchedAndTheFreeBoom) {
  aar_boom_params c;
  aar_boom_default_params(&c);
  aar_boom* b = create(c);
  const Mat3 R_W_TB = Eigen::AngleAxisd(0.7, Vec3(0.1, 0.2, 1).normalized()).toRotationMatrix();
  const Vec3 p_W_tanker(500, -200, -7600);
  const aar_boom_body_state t = to_c(p_W_tanker, Vec3(200, 20, 0), R_W_TB, Vec3(0, 0, 0.01));
  const BoomGeometry g;
  const Vec3 p_TB_uarrsi = g.p_TB_pivot_m + R_TB_TP(g) * p_TP_nozzle(g, 0.05, -0.08, 3.5);
  const Mat3 R_W_OB = R_W_TB * Eigen::AngleAxisd(0.05, Vec3::UnitY()).toRotationMatrix();
  const Vec3 p_W_uarrsi = p_W_tanker + R_W_TB * p_TB_uarrsi;
  const aar_boom_body_state o =
      to_c(p_W_uarrsi - R_W_OB * g.p_OB_uarrsi_m, Vec3(200, 20, 0), R_W_OB, Vec3::Zero());
  aar_boom_pose pose{};
  ASSERT_EQ(aar_boom_pose_of(b, &t, &o, &pose), AAR_BOOM_OK);  // free
  const Vec3 contact_TB(-37.057, 0, 7.25);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(pose.p_TB_contact_m[i], contact_TB[i], 1e-3) << i;
    EXPECT_EQ(pose.p_TB_nozzle_m[i], pose.p_TB_contact_m[i]) << i;
    EXPECT_EQ(pose.p_TB_pivot_m[i], g.p_TB_pivot_m[i]) << i;
  }
  EXPECT_NEAR(pose.length_m, 14.5, 1e-12);
  const Vec3 contact_W = p_W_tanker + R_W_TB * contact_TB;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(pose.p_W_contact_m[i], contact_W[i], 1e-3) << i;

  ASSERT_EQ(aar_boom_start_latched(b, 0.0), AAR_BOOM_OK);
  ASSERT_EQ(aar_boom_pose_of(b, &t, &o, &pose), AAR_BOOM_OK);
  Mat3 R_W_TR;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R_W_TR(i, j) = pose.R_W_TR[3 * i + j];
  const Vec3 nozzle_W(pose.p_W_nozzle_m[0], pose.p_W_nozzle_m[1], pose.p_W_nozzle_m[2]);
  const Vec3 pivot_W(pose.p_W_pivot_m[0], pose.p_W_pivot_m[1], pose.p_W_pivot_m[2]);
  EXPECT_LT((nozzle_W - p_W_uarrsi).norm(), 1e-9);
  EXPECT_NEAR(pose.length_m, 17.0 - 3.5, 1e-9);
  EXPECT_LT((R_W_TR.col(0) - (pivot_W - nozzle_W) / pose.length_m).norm(), 1e-12);
  EXPECT_LT((R_W_TR.transpose() * R_W_TR - Mat3::Identity()).norm(), 1e-12);
  const aar_boom_body_state nan_state =
      to_c(Vec3(std::nan(""), 0, 0), Vec3::Zero(), R_W_OB, Vec3::Zero());
  EXPECT_EQ(aar_boom_pose_of(b, &t, &nan_state, &pose), AAR_BOOM_ERROR_NON_FINITE);
  aar_boom_destroy(b);
}

// The header's thread-safety statement: instances are independent. Two threads each fly their own
// boom (different tunings) through capture, latch, a retune and a disconnect, 20000 steps; each
// run gives bit for bit what the same run gives alone on this thread.
TEST(BoomCApi, InstancesOnTwoThreadsAreIndependent) {
  const LatchedCase k;
  auto fly = [&k](double K_x, std::vector<aar_boom_output>* outs) {
    aar_boom_params c;
    aar_boom_default_params(&c);
    c.K_x = K_x;
    c.K_rtheta = 1e5;
    aar_boom* b = nullptr;
    if (aar_boom_create(&c, &b, nullptr, 0) != AAR_BOOM_OK) return;
    outs->resize(20000);
    for (int i = 0; i < 20000; ++i) {
      const double t = i / 240.0;
      const aar_boom_body_state o = k.at(std::fmod(t, 3.0));
      if (i == 9000) aar_boom_set_param(b, "B_x", 3e4, nullptr, 0);
      aar_boom_advance(b, t, &k.tanker, &o, i == 15000, &(*outs)[static_cast<size_t>(i)]);
    }
    aar_boom_destroy(b);
  };
  std::vector<aar_boom_output> alone_a, alone_b, a, b;
  fly(2e3, &alone_a);
  fly(5e3, &alone_b);
  std::thread ta(fly, 2e3, &a);
  std::thread tb(fly, 5e3, &b);
  ta.join();
  tb.join();
  ASSERT_EQ(a.size(), 20000u);
  ASSERT_EQ(b.size(), 20000u);
  EXPECT_EQ(std::memcmp(a.data(), alone_a.data(), a.size() * sizeof a[0]), 0);
  EXPECT_EQ(std::memcmp(b.data(), alone_b.data(), b.size() * sizeof b[0]), 0);
  EXPECT_NE(std::memcmp(a.data(), b.data(), a.size() * sizeof a[0]), 0);  // different runs
  int transitions = 0;
  for (const aar_boom_output& o : a) transitions += o.transitioned;
  EXPECT_GE(transitions, 3);  // capture, latch, the commanded disconnect (and more)
}

}  // namespace
}  // namespace aar::boom
