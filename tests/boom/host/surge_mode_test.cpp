// The latched surge mode in the engine: aar::World + aar::RigidBody at 240 Hz with the analytical
// boom action (aar/boom/host/analytical_boom_action.hpp). Gravity, aero and engines off; a constant
// force holds the telescope part-way in; the UARRSI is at the CG, so the mode along the boom is
// pure translation: m y'' + B_x y' + K_x y = 0. Its natural frequency and damping ratio, measured
// from the simulated motion, must be sqrt(K_x/m) and B_x / (2 sqrt(K_x m)) within 1 %.
#include <gtest/gtest.h>

#include "support/test_support.hpp"

#include <cmath>
#include <vector>

#include "aar/boom/host/analytical_boom_action.hpp"
#include "aar/dynamics/body_state_reader.hpp"
#include "aar/dynamics/constant_load.hpp"
#include "aar/dynamics/world.hpp"
#include "support/boom_fixtures.hpp"

namespace aar::boom {
namespace {

struct Measured {
  double omega_n = 0, zeta = 0;
  int extremes = 0;
  double max_lateral_rad = 0;
  std::vector<double> theta;  ///< boom pitch at every substep
};

Measured run_surge(double K_x, double B_x, double duration_s) {
  const double m = 65000;
  MassProperties mp = aar::test::e7a_reference_mass();
  mp.mass_kg = m;

  BoomSpec spec;
  spec.initial = InitialLatch::kLatched;
  BoomParams& p = spec.params;
  p.tuning.K_x_N_per_m = K_x;
  p.tuning.B_x_Ns_per_m = B_x;
  p.tuning.K_rtheta_Nm_per_rad = p.tuning.K_rpsi_Nm_per_rad =
      0;  // the paper's tuned values; the pivot dampers stay at 2e6
  p.tuning.F_rmpinit = p.tuning.M_rmpinit = 1.0;
  p.latch.nozzle_load_limit_N = 1e7;        // the stiff case holds 500 kN: no load disconnect here
  p.geometry.p_OB_uarrsi_m = Vec3::Zero();  // UARRSI at the CG: no moment, pure translation
  const BoomGeometry& g = p.geometry;

  const double x_eq = 2.5, offset = 0.05;  // held 2.5 m in, released 5 cm further in
  RigidBodyState s0;
  s0.p_W_m = g.p_TB_pivot_m + R_TB_TP(g) * p_TP_nozzle(g, 0, 0, x_eq + offset);

  World world({1.0 / 240.0, 0.0});  // gravity off
  RigidBody& body = world.add_body(std::make_unique<RigidBody>(mp, s0));
  // The holding force: K_x x_eq up the boom (towards the tanker), x_TP in OB = TB = W here.
  ConstantLoadParams hold;
  hold.F_OB_N = K_x * x_eq * R_TB_TP(g).col(0);
  ConstantLoad hold_load(&body, hold);
  aar::BodyStateReader boom_state(&body);
  const aar::TankerState boom_tanker{};
  AnalyticalBoomAction boom(&body, &boom_state.state, &boom_tanker, spec, nullptr);
  world.add_action(&boom_state);
  world.add_action(&hold_load);
  world.add_action(&boom);

  std::vector<double> y;
  Measured out;
  const auto n = static_cast<std::int64_t>(duration_s * 240);
  for (std::int64_t k = 0; k < n; ++k) {
    world.step_substeps(1);
    if (boom.last().phase != LatchPhase::kLatched) {
      ADD_FAILURE() << "disconnected at substep " << k;
      break;
    }
    y.push_back(boom.last().coordinates.x_m - x_eq);  // state at the start of substep k
    out.theta.push_back(boom.last().coordinates.theta_rad);
    out.max_lateral_rad =
        std::max({out.max_lateral_rad, std::abs(boom.last().coordinates.theta_rad),
                  std::abs(boom.last().coordinates.psi_rad)});
  }
  // Extremes of y (both signs), refined by a parabola through the three samples around each.
  std::vector<double> t_ext, a_ext;
  const double h = 1.0 / 240.0;
  for (std::size_t k = 1; k + 1 < y.size(); ++k) {
    const double d1 = y[k] - y[k - 1], d2 = y[k + 1] - y[k];
    if ((d1 > 0) != (d2 > 0) && d1 != 0) {
      const double c = 0.5 * (y[k + 1] - 2 * y[k] + y[k - 1]);
      const double b = 0.5 * (y[k + 1] - y[k - 1]);
      const double u = -b / (2 * c);
      t_ext.push_back((static_cast<double>(k) + u) * h);
      a_ext.push_back(std::abs(y[k] + b * u + c * u * u));
    }
  }
  out.extremes = static_cast<int>(t_ext.size());
  if (t_ext.size() < 3) return out;
  const std::size_t last = t_ext.size() - 1;
  const double half_period = (t_ext[last] - t_ext[0]) / static_cast<double>(last);
  const double omega_d = kPi / half_period;
  const double delta = 2.0 * std::log(a_ext[0] / a_ext[last]) / static_cast<double>(last);
  out.zeta = delta / std::sqrt(4 * kPi * kPi + delta * delta);
  out.omega_n = omega_d / std::sqrt(1 - out.zeta * out.zeta);
  return out;
}

constexpr double kModeTol = 0.01;  // the acceptance bound; the integrator error is ~1e-4 here

TEST(SurgeMode, LightlyDampedStiffTelescope) {
  const double m = 65000, K = 2e5, B = 0.1 * std::sqrt(K * m);  // zeta 0.05, period 3.58 s
  const Measured r = run_surge(K, B, 30.0);
  ASSERT_GE(r.extremes, 10);
  EXPECT_NEAR(r.omega_n / std::sqrt(K / m), 1.0, kModeTol);
  EXPECT_NEAR(r.zeta / (B / (2 * std::sqrt(K * m))), 1.0, kModeTol);
  // Pure translation along the boom, but not for ever: with K_rtheta = 0 a telescope held in
  // compression (K_x x_eq = 500 kN here) has a *negative* transverse stiffness -K_x x_eq / L (the
  // boom force turns with the boom; the holding force does not), damped only by B_rtheta / L^2.
  // Rounding seeds that mode, and it grows at the root of m s^2 + (B_r/L^2) s - K_x x_eq / L = 0.
  const double L = 14.5, b = 2e6 / (L * L), k = K * 2.5 / L;
  const double lambda = (-b + std::sqrt(b * b + 4 * m * k)) / (2 * m);  // 0.659 /s
  const auto i1 = static_cast<std::size_t>(15 * 240), i2 = static_cast<std::size_t>(28 * 240);
  ASSERT_GT(std::abs(r.theta[i1]), 1e-14);
  const double measured = std::log(std::abs(r.theta[i2] / r.theta[i1])) / 13.0;
  EXPECT_NEAR(measured / lambda, 1.0, 0.02);  // 2 %: the axial oscillation modulates the load
  EXPECT_LT(r.max_lateral_rad, 1e-6);
}

TEST(SurgeMode, ReferenceSheetDefaults) {
  // K_x 2 kN/m, B_x 15 kN s/m, 65 t: period 2 pi sqrt(m/K) = 35.8 s, zeta 0.658.
  const double m = 65000, K = 2e3, B = 1.5e4;
  const Measured r = run_surge(K, B, 110.0);
  ASSERT_GE(r.extremes, 3);
  EXPECT_NEAR(r.omega_n / std::sqrt(K / m), 1.0, kModeTol);
  EXPECT_NEAR(r.zeta / (B / (2 * std::sqrt(K * m))), 1.0, kModeTol);
  EXPECT_NEAR(2 * kPi / r.omega_n, 35.81, 0.01 * 35.81);
  // Same transverse mode, but K_x x_eq = 5 kN: lambda = 0.036 /s, still at rounding level.
  EXPECT_LT(r.max_lateral_rad, 1e-9);
}

}  // namespace
}  // namespace aar::boom
