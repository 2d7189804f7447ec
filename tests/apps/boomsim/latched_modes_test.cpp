// The latched modes (boomsim/latched_modes.hpp) against what does not come from them: the closed
// form of a mass on the telescope's spring-damper (docs/boom-model.md, "Latched modes"), and the
// nonlinear simulation's response to the latched thrust step.
#include <gtest/gtest.h>

#include "support/test_support.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <unsupported/Eigen/LevenbergMarquardt>
#include <unsupported/Eigen/NumericalDiff>
#include <vector>

#include "aar/aircraft/aircraft_params.hpp"
#include "aar/dynamics/rigid_body.hpp"
#include "aar/scenario/scenario.hpp"
#include "aar/sim/simulation.hpp"
#include "aar/tanker/tanker_path.hpp"
#include "boomsim/latched_modes.hpp"

namespace boomsim {
namespace {

using aar::test::source_path;
using aar::test::TempDir;
using aar::test::write_file;

constexpr double kMass = 65000.0;

// The E-7A file without its mesh, its UARRSI at the CG: the boom's force passes through the CG,
// so no rotation couples with the translation along the boom.
std::string aircraft_with_uarrsi_at_cg() {
  std::string text = aar::test::read_file(source_path("assets/aircraft/e7a.yaml"));
  const auto mesh = text.find("mesh: ../meshes/e7a.glb");
  EXPECT_NE(mesh, std::string::npos);
  text.erase(mesh, std::string("mesh: ../meshes/e7a.glb").size());
  for (const char* side : {"left", "right"}) {
    const std::string line = std::string("- name: ") + side + "\n";
    const auto at = text.find(line);
    EXPECT_NE(at, std::string::npos);
    text.insert(at + line.size(), std::string("      p_OB_m: [0.29, ") +
                                      (side[0] == 'l' ? "-4.92" : "4.92") + ", 1.1]\n");
  }
  text +=
      "points:\n"
      "  p_OB_uarrsi_m: [0, 0, 0]\n"
      "  wake_sampling_OB_m:\n"
      "    nose: [20, 0, 0]\n"
      "    wingtip_left: [-2, -17, 0]\n"
      "    wingtip_right: [-2, 17, 0]\n"
      "    tail: [-20, 0, 0]\n"
      "    fin_top: [-19, 0, -8]\n";
  return text;
}

// Latched at contact with only the boom acting (aero, engines, wake, gravity off), the telescope
// relaxed at the nominal extension (nominal_x_m 0: no preload, so the start is an equilibrium)
// and stiff pivot springs: the UARRSI moves along the boom only.
aar::ScenarioSpec closed_form_scenario(const TempDir& d, double K_x, double B_x) {
  write_file(d / "e7a_uarrsi_at_cg.yaml", aircraft_with_uarrsi_at_cg());
  char boom[512];
  std::snprintf(boom, sizeof boom,
                "boom:\n  model: analytical\n  initial_state: latched\n"
                "  K_rtheta_Nm_per_rad: 1.0e9\n  K_rpsi_Nm_per_rad: 1.0e9\n"
                "  K_x_N_per_m: %.17g\n  B_x_Ns_per_m: %.17g\n"
                "  geometry: {nominal_x_m: 0}\n  envelope: {length_max_m: 17.0005}\n",
                K_x, B_x);
  write_file(d / "s.yaml",
             "name: closed_form\nsimulation: {duration_s: 1}\n"
             "tanker: {path: straight, speed_kcas: 280, altitude_ft: 25000, heading_deg: 0, "
             "mass_kg: 190000}\n"
             "ownship:\n  aircraft: e7a_uarrsi_at_cg.yaml\n  mass_kg: 65000\n"
             "  altitude_ft: 25000\n  speed_kcas: 280\n  heading_deg: 0\n"
             "  initial: {relative_to: contact}\n" +
                 std::string(boom) +
                 "forces: {aero: false, engines: false, ground_effect: false, wake: false, "
                 "gravity: false}\n");
  return aar::load_scenario((d / "s.yaml").string());
}

const LatchedMode& named(const LatchedModes& r, const std::string& name) {
  const auto it = std::find_if(r.modes.begin(), r.modes.end(),
                               [&](const LatchedMode& m) { return m.mode.name == name; });
  if (it == r.modes.end()) {
    std::string all;
    for (const LatchedMode& m : r.modes) all += " '" + m.mode.name + "'";
    ADD_FAILURE() << "no mode '" << name << "' among" << all;
    static const LatchedMode none{};
    return none;
  }
  return *it;
}

std::size_t parameter_index(const LatchedModes& r, const std::string& name) {
  for (std::size_t i = 0; i < r.parameters.size(); ++i) {
    if (r.parameters[i].name == name) return i;
  }
  ADD_FAILURE() << "no parameter " << name;
  return 0;
}

TEST(LatchedModes, SurgeIsTheMassOnTheTelescopeSpringDamper) {
  TempDir d;
  const double K = 2.0e3, B = 1.5e4;
  const LatchedModes r = latched_modes(closed_form_scenario(d, K, B), false);
  EXPECT_LT(r.linear.residual_linear_mps2.norm(), 1e-9);  // the start is an equilibrium
  const LatchedMode& s = named(r, "surge");
  ASSERT_TRUE(s.mode.oscillatory);
  std::printf("surge: closed form wn %.6f rad/s zeta %.6f; linearised wn %.6f zeta %.6f\n",
              std::sqrt(K / kMass), B / (2 * std::sqrt(K * kMass)), s.mode.wn_radps, s.mode.zeta);
  EXPECT_NEAR(s.mode.wn_radps / std::sqrt(K / kMass), 1.0, 0.01);
  EXPECT_NEAR(s.mode.zeta / (B / (2 * std::sqrt(K * kMass))), 1.0, 0.01);
  EXPECT_GT(s.share[static_cast<std::size_t>(Motion::kSurge)], 0.99);
  // Along the boom: 30 deg below the tanker's x-y plane, up the boom = forward and up.
  EXPECT_NEAR(r.linear.e_TB_along.x(), std::cos(30 * M_PI / 180), 1e-9);
  EXPECT_NEAR(r.linear.e_TB_along.z(), -std::sin(30 * M_PI / 180), 1e-9);
}

TEST(LatchedModes, SurgeFrequencySquaredIsProportionalToTheTelescopeSpringOverADecade) {
  for (const double K : {500.0, 1581.0, 5000.0}) {
    TempDir d;
    const double B = 2 * 0.3 * std::sqrt(K * kMass);  // zeta 0.3: oscillatory at every K_x
    const LatchedModes r = latched_modes(closed_form_scenario(d, K, B), false);
    const LatchedMode& s = named(r, "surge");
    EXPECT_NEAR(s.mode.wn_radps * s.mode.wn_radps * kMass / K, 1.0, 0.01) << "K_x " << K;
  }
}

TEST(LatchedModes, SensitivityToTheTelescopeSpringIsThatOfASpringMassAndTheRampMovesNothing) {
  TempDir d;
  const LatchedModes r = latched_modes(closed_form_scenario(d, 2.0e3, 1.5e4), true);
  ASSERT_EQ(r.parameters.size(), 9u);
  ASSERT_EQ(r.sensitivity.size(), r.modes.size());
  const auto surge = static_cast<std::size_t>(&named(r, "surge") - &r.modes[0]);
  const auto& row = r.sensitivity[surge];
  ASSERT_EQ(row.size(), 9u);
  // wn = sqrt(K/m): d ln wn / d ln K = 1/2; zeta = B / (2 sqrt(K m)): -1/2 for K, 1 for B.
  const std::size_t kx = parameter_index(r, "K_x"), bx = parameter_index(r, "B_x");
  EXPECT_NEAR(row[kx].wn_pct_per_pct, 0.5, 0.005);
  EXPECT_NEAR(row[kx].zeta_pct_per_pct, -0.5, 0.005);
  EXPECT_NEAR(row[bx].wn_pct_per_pct, 0.0, 0.005);
  EXPECT_NEAR(row[bx].zeta_pct_per_pct, 1.0, 0.01);
  for (const char* ramp : {"F_rmpinit", "M_rmpinit", "t_rmp"}) {
    const std::size_t k = parameter_index(r, ramp);
    EXPECT_NE(r.parameters[k].note.find("ramp"), std::string::npos) << ramp;
    for (std::size_t i = 0; i < r.modes.size(); ++i) {
      EXPECT_EQ(r.sensitivity[i][k].wn_pct_per_pct, 0.0) << ramp << " " << r.modes[i].mode.name;
      EXPECT_EQ(r.sensitivity[i][k].zeta_pct_per_pct, 0.0) << ramp << " " << r.modes[i].mode.name;
    }
  }
}

TEST(LatchedModes, TrackingFollowsTheMotionNotTheOrder) {
  LatchedMode a, b;
  a.mode = aar::mode_of("a", {-0.10, 0.50});
  b.mode = aar::mode_of("b", {-0.11, 0.51});
  a.motion = Eigen::VectorXcd::Zero(kMotionCount);
  b.motion = Eigen::VectorXcd::Zero(kMotionCount);
  a.motion(0) = 1.0;
  b.motion(3) = 1.0;
  // After the change a's eigenvalue is nearer b's old one, but it still moves what a moved.
  LatchedMode a2 = a, b2 = b;
  a2.mode = aar::mode_of("a", {-0.109, 0.509});
  b2.mode = aar::mode_of("b", {-0.101, 0.501});
  const std::vector<LatchedMode> after = {b2, a2};
  const std::vector<bool> none(2, false);
  EXPECT_EQ(track_mode(a, after, none), 1);
  EXPECT_EQ(track_mode(b, after, none), 0);
}

// The damped sinusoid c + e^(s t) (a cos(w t) + b sin(w t)) + d e^(-t / tau_e), by least squares.
struct DampedFit : Eigen::DenseFunctor<double> {
  const std::vector<double>& t;
  const std::vector<double>& y;
  DampedFit(const std::vector<double>& t_s, const std::vector<double>& y_m)
      : Eigen::DenseFunctor<double>(7, static_cast<int>(t_s.size())), t(t_s), y(y_m) {}
  int operator()(const Eigen::VectorXd& p, Eigen::VectorXd& f) const {
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double e = std::exp(p(1) * t[i]);
      f(static_cast<Eigen::Index>(i)) =
          p(0) + e * (p(3) * std::cos(p(2) * t[i]) + p(4) * std::sin(p(2) * t[i])) +
          p(5) * std::exp(-t[i] / p(6)) - y[i];
    }
    return 0;
  }
};

// The UARRSI's displacement along the boom [m] from where the linearisation has it, every 12th
// substep from t0_s to t1_s, in a nonlinear run of `spec` (aar::Simulation, as `boomsim run`
// steps it).
std::vector<double> along_boom(const aar::ScenarioSpec& spec, const LatchedLinearModel& lm,
                               double t0_s, double t1_s, std::vector<double>* t_s) {
  aar::Simulation sim(spec);
  const aar::TankerPath path(spec.tanker->path);
  const aar::Vec3 r_OB = aar::load_aircraft(spec.ownship->aircraft_path).p_OB_uarrsi_m;
  const double dt = 1.0 / spec.simulation.physics_rate_hz;
  std::vector<double> y;
  t_s->clear();
  for (std::int64_t k = 0; static_cast<double>(k) * dt < t1_s; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (t >= t0_s && k % 12 == 0) {
      const aar::RigidBodyState b = sim.body().state();
      const aar::TankerState T = path.state(t);
      const aar::Vec3 p_TB = T.R_W_TB.transpose() * (b.p_W_m + b.R_W_OB * r_OB - T.p_W_m);
      t_s->push_back(t);
      y.push_back(lm.e_TB_along.dot(p_TB - lm.p_TB_uarrsi_m));
    }
    sim.step(1);
  }
  return y;
}

// The scenario's +1 % throttle step at 5 s, with the telescope's damper lowered to 3 kN s/m so
// that the surge rings for several periods (at the scenario's 15 kN s/m, zeta 0.73, it overshoots
// by 3 % once: no period to measure). The response is the run with the step minus the run
// without it (the start's small residual drifts both alike), fitted from 2 s after the step (past
// the spools' 1.2 s lag) with a damped sinusoid, a constant and an exponential, starting 20 % off
// the prediction.
TEST(LatchedModes, ThrustStepResponseHasThePredictedSurgePeriodAndDecay) {
  const std::string f = source_path("scenarios/latched_thrust_step.yaml").string();
  const std::vector<std::string> sets = {"simulation.duration_s=80", "boom.B_x_Ns_per_m=3000"};
  std::vector<std::string> no_step = sets;
  no_step.push_back("events=[]");
  const aar::ScenarioSpec spec = aar::load_scenario(f, sets);
  const LatchedModes r = latched_modes(spec, false);
  const LatchedMode& s = named(r, "surge");
  ASSERT_TRUE(s.mode.oscillatory);
  EXPECT_LT(s.mode.zeta, 0.3);

  const double t_step = 5.0;
  std::vector<double> t, t_ref;
  const std::vector<double> with = along_boom(spec, r.linear, t_step + 2.0, 80.0, &t);
  const std::vector<double> without =
      along_boom(aar::load_scenario(f, no_step), r.linear, t_step + 2.0, 80.0, &t_ref);
  ASSERT_EQ(t.size(), t_ref.size());
  std::vector<double> y(with.size());
  for (std::size_t i = 0; i < y.size(); ++i) {
    y[i] = with[i] - without[i];
    t[i] -= t_step;
  }
  ASSERT_GT(*std::max_element(y.begin(), y.end()), 0.05);  // it surges forward, up the boom

  Eigen::VectorXd p(7);
  p << y.back(), 0.8 * s.mode.eigenvalue.real(), 1.2 * s.mode.eigenvalue.imag(), -y.back(), 0.0,
      0.0, 1.2;
  Eigen::NumericalDiff<DampedFit, Eigen::Central> fit(DampedFit(t, y));
  Eigen::LevenbergMarquardt<Eigen::NumericalDiff<DampedFit, Eigen::Central>> lm(fit);
  lm.setMaxfev(20000);
  lm.minimize(p);
  const double period = 2 * M_PI / std::abs(p(2)), decay = -p(1);
  std::printf("surge: predicted period %.3f s, decay %.5f 1/s; fitted %.3f s, %.5f 1/s\n",
              s.mode.period_s, -s.mode.eigenvalue.real(), period, decay);
  EXPECT_NEAR(period / s.mode.period_s, 1.0, 0.05);
  EXPECT_NEAR(decay / -s.mode.eigenvalue.real(), 1.0, 0.05);
}

}  // namespace
}  // namespace boomsim
