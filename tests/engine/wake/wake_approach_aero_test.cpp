// The wake along an approach with the ownship's aero, engines and the hold_position pilot on: the
// E-7A closes from 100 m aft of the contact position to the contact position behind the reference
// KC-30A (tests/support/wake_scene.hpp), and the wake must come in smoothly.
//
// The check, at every substep n: dF_n = F(x_n, wake_n) - F(x_n, wake_{n-1}), the change of the
// aero wrench (force and moment, OB) due to the wake alone, evaluated at the same state, controls
// and alpha-dot. Its bound from the table, derived as follows:
//  1. For each sampling point i, the field in TB changes by at most b_i =
//     WakeField::change_bound_mps(p_i,n-1, p_i,n) per component (the table's own Lipschitz bound
//     along each axis plus the fade slope), so |dv_TB_i| <= sqrt(3) b_i (Euclidean).
//  2. The sample in OB is R_OB_TB v_TB, and the ownship turns between substeps by an angle
//     dphi_n relative to the (straight-flying) tanker: |R_n v_n - R_n-1 v_n-1| <=
//     |v_n - v_n-1| + |R_n - R_n-1| |v_n-1| <= sqrt(3) b_i + dphi_n |v_TB_i,n-1| =: c_i.
//     Every OB component of the sample change is then at most c_i.
//  3. The sampler's fit is linear: the six wake inputs of the aero (v_OB_wake, w_OB_wake) are
//     m = sum_i M_i v_OB_i with 6x3 blocks M_i (read off WakeSampler::fit of unit samples), so
//     |dm_j| <= B_j = sum_i sum_k |M_i(j, k)| c_i.
//  4. Through the aero derivatives J = d(F, M)/d(v_OB_wake, w_OB_wake) at the substep's state
//     (central differences of aero_loads), |dF_k| <= sum_j |J(k, j)| B_j, to first order. The
//     changes are mm/s on 200 m/s, so the second-order remainder is below 1e-4 of the bound; the
//     check allows that relative margin plus 1e-6 N (N m) for rounding.
// A step in the wake that the table does not imply (a jump at the fade boundary, a frame or sampler
// error, a stale sample) breaks this. The test also asserts that the wake is actually felt: at the
// end the downwash is within 25 % of references.md's 4 m/s and the wrench changed by more than a
// newton on the way in.
//
// The approach: the pilot holds the UARRSI on a target point that moves from 100 m aft of the
// nozzle to the nozzle (straight aft, at the contact height) on a minimum-jerk profile over 50 s
// (peak closure 1.875 x 100 / 50 = 3.75 m/s), then holds it for 20 s. The ownship starts trimmed
// in the (faded) wake at the start point. 16,800 substeps; well under a second in Release.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "aar/aircraft/ownship.hpp"
#include "aar/aircraft/pilot.hpp"
#include "aar/core/units.hpp"
#include "aar/wake/wake_trim.hpp"
#include "support/ownship_fixture.hpp"
#include "support/wake_scene.hpp"

namespace aar {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// The fixture's wake action writes the scene's Airflow; this copies the wake part into the
// ownship's, after the ownship's atmosphere action and before its aero (the documented order).
// For the negative control it can add a downwash step of step_mps from substep step_at on.
struct CopyWake : Action {
  const Airflow* from = nullptr;
  InducedAir* to = nullptr;
  double step_mps = 0.0;
  std::int64_t step_at = 0, n = 0;
  void apply(const SubstepContext&) override {
    to->v_OB_mps = from->v_OB_wake_mps;
    to->w_OB_radps = from->w_OB_wake_radps;
    if (n++ >= step_at) {
      to->v_OB_mps.z() += step_mps;
    }
  }
  std::string_view name() const override { return "copy_wake"; }
};

Vec6 wrench(const AircraftParams& p, const OwnshipInputs& in) {
  const Wrench w = aero_loads(p, in);
  Vec6 r;
  r << w.F_OB_N, w.M_OB_Nm;
  return r;
}

// The check of the header comment, run every substep after the ownship's aero action.
class WakeStepChecker : public Action {
 public:
  WakeStepChecker(const AircraftParams& p, const Ownship& own, const test::WakeScene& scene)
      : p_(p), own_(own), scene_(scene), n_(scene.sampler->points().size()) {
    // Step 3: the fit's linear map, one unit sample at a time.
    M_.resize(n_);
    std::vector<Vec3> v(n_, Vec3::Zero());
    for (std::size_t i = 0; i < n_; ++i) {
      for (int k = 0; k < 3; ++k) {
        v.assign(n_, Vec3::Zero());
        v[i](k) = 1.0;
        const WakeLoads w = scene_.sampler->fit(v.data(), n_);
        M_[i].col(k) << w.v_OB_wake_mps, w.w_OB_wake_radps;
      }
    }
  }

  void apply(const SubstepContext&) override {
    OwnshipInputs in = own_.inputs();
    in.alpha_dot_radps = own_.alpha_dot_radps();
    const TankerState t = scene_.tanker->state();
    const RigidBodyState o = own_.body().state();
    const Mat3 R_TB_W = t.R_W_TB.transpose();
    std::vector<Vec3> p(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      p[i] = R_TB_W * (o.p_W_m + o.R_W_OB * scene_.sampler->points()[i].p_OB_m - t.p_W_m);
    }
    const Mat3 R_TB_OB = R_TB_W * o.R_W_OB;
    Vec6 m_now;
    m_now << in.airflow.v_OB_wake_mps, in.airflow.w_OB_wake_radps;
    if (have_prev_) {
      // Step 1-3: bounds on the six wake inputs.
      const double dphi = Eigen::AngleAxisd(R_TB_OB_prev_.transpose() * R_TB_OB).angle();
      Vec6 B = Vec6::Zero();
      for (std::size_t i = 0; i < n_; ++i) {
        const double c = std::sqrt(3.0) * scene_.field->change_bound_mps(p_prev_[i], p[i]) +
                         dphi * scene_.field->velocity_TB(p_prev_[i]).norm();
        B += M_[i].cwiseAbs().rowwise().sum() * c;
      }
      // Step 4: the aero derivatives at this state.
      Mat6 J;
      for (int j = 0; j < 6; ++j) {
        const double h = j < 3 ? 1e-3 : 1e-6;  // m/s, rad/s: ~1e-5 of the inputs' scales
        OwnshipInputs a = in, b = in;
        (j < 3 ? a.airflow.v_OB_wake_mps(j) : a.airflow.w_OB_wake_radps(j - 3)) += h;
        (j < 3 ? b.airflow.v_OB_wake_mps(j) : b.airflow.w_OB_wake_radps(j - 3)) -= h;
        J.col(j) = (wrench(p_, a) - wrench(p_, b)) / (2 * h);
      }
      const Vec6 bound = J.cwiseAbs() * B;
      OwnshipInputs prev = in;
      prev.airflow.v_OB_wake_mps = m_prev_.head<3>();
      prev.airflow.w_OB_wake_radps = m_prev_.tail<3>();
      const Vec6 dF = wrench(p_, in) - wrench(p_, prev);
      for (int k = 0; k < 6; ++k) {
        const double allowed = bound(k) * (1 + 1e-4) + 1e-6;
        worst_ratio_ = std::max(worst_ratio_, std::abs(dF(k)) / allowed);
        if (std::abs(dF(k)) > allowed) {
          ++violations_;
        }
      }
      max_dF_N_ = std::max(max_dF_N_, dF.head<3>().cwiseAbs().maxCoeff());
      max_bound_F_N_ = std::max(max_bound_F_N_, bound.head<3>().maxCoeff());
      max_input_bound_mps_ = std::max(max_input_bound_mps_, B.head<3>().maxCoeff());
    }
    have_prev_ = true;
    p_prev_ = p;
    R_TB_OB_prev_ = R_TB_OB;
    m_prev_ = m_now;
    ++substeps_;
  }
  std::string_view name() const override { return "wake_step_checker"; }

  int violations_ = 0;
  long substeps_ = 0;
  double worst_ratio_ = 0, max_dF_N_ = 0, max_bound_F_N_ = 0, max_input_bound_mps_ = 0;

 private:
  const AircraftParams& p_;
  const Ownship& own_;
  const test::WakeScene& scene_;
  std::size_t n_;
  std::vector<Eigen::Matrix<double, 6, 3>> M_;
  bool have_prev_ = false;
  std::vector<Vec3> p_prev_;
  Mat3 R_TB_OB_prev_ = Mat3::Identity();
  Vec6 m_prev_ = Vec6::Zero();
};

// Minimum-jerk fraction s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 and its rate over duration T.
double min_jerk(double t, double T) {
  const double x = std::clamp(t / T, 0.0, 1.0);
  return x * x * x * (10 - 15 * x + 6 * x * x);
}
double min_jerk_rate(double t, double T) {
  const double x = std::clamp(t / T, 0.0, 1.0);
  return 30 * x * x * (1 - x) * (1 - x) / T;
}

struct Approach {
  TrimResult start_trim;
  std::int64_t substeps = 0;
  int violations = 0;
  double worst_ratio = 0, max_dF_N = 0, max_bound_F_N = 0, max_input_bound_mps = 0;
  double w_start_mps = 0, w_end_mps = 0;  // downwash in W (down positive) at the CG
  Vec3 error_R_m = Vec3::Zero();          // pilot's final UARRSI error
  double throttle_end = 0, theta_end_rad = 0;
  std::size_t events = 0;
};

// Flies the approach of the header comment; `step_mps` != 0 adds a downwash step to what the
// aero sees from substep `step_at` on (negative control).
Approach fly_approach(double step_mps = 0.0, std::int64_t step_at = 0) {
  const AircraftParams p = test::e7a();
  const Vec3 nozzle = test::reference_nozzle_p_TB();
  const Vec3 start = nozzle + Vec3(-100, 0, 0);
  const double T_approach = 50, T_hold = 20;

  const Vec3 cg0 = start - p.p_OB_uarrsi_m;
  test::WakeScene scene(p.mass, cg0, Vec3::Zero(), true, 50.0, aircraft_wake_sample_points(p));
  const std::shared_ptr<const WakeField> field(scene.field.get(), [](const WakeField*) {});

  // Trimmed in the wake at the start point (the faded edge of the table), on the tanker's track.
  TrimSpec spec = test::default_condition();
  spec.airflow_hook = held_point_wake_hook(field, *scene.sampler, start, p.p_OB_uarrsi_m, 0.0);
  Approach out;
  const TrimResult tr = out.start_trim = trim(p, spec);
  const TankerState t0 = scene.path.state(0);
  RigidBodyState s0;
  s0.R_W_OB = tr.body.R_W_OB;
  s0.p_W_m = t0.p_W_point(start) - s0.R_W_OB * p.p_OB_uarrsi_m;
  s0.v_W_mps = t0.v_W_mps;
  scene.ownship->set_state(s0);

  EventLog events;
  Ownship own(p, scene.ownship, &events);
  own.base_controls = tr.controls;
  own.engines() = tr.engines;
  const TankerPath& path = scene.path;
  HoldPositionPilot pilot(
      HoldPositionGains{}, tr.controls, tr.theta_rad,
      [&](double t) {
        const TankerState ts = path.state(t);
        const Vec3 p_TB = start + (nozzle - start) * min_jerk(t, T_approach);
        const Vec3 v_TB = (nozzle - start) * min_jerk_rate(t, T_approach);
        PilotTarget g;
        g.p_W_m = ts.p_W_point(p_TB);
        g.v_W_mps = ts.v_W_point(p_TB) + ts.R_W_TB * v_TB;
        g.heading_rad = path.params().heading_rad;
        return g;
      },
      p.p_OB_uarrsi_m);
  own.pilot = &pilot;
  InducedAir induced;
  OwnshipAction action(&own, &induced);
  CopyWake copy;
  copy.from = &scene.airflow;
  copy.to = &induced;
  copy.step_mps = step_mps;
  copy.step_at = step_at;
  WakeStepChecker checker(p, own, scene);
  scene.world.add_action(&copy);
  scene.world.add_action(&action);
  scene.world.add_action(&checker);

  const auto n =
      static_cast<std::int64_t>(std::lround((T_approach + T_hold) / scene.world.fixed_dt_s()));
  scene.world.step_substeps(n);
  scene.world.remove_action(&checker);
  scene.world.remove_action(&action);
  scene.world.remove_action(&copy);

  const auto& s = scene.monitor->samples();
  out.substeps = checker.substeps_;
  out.violations = checker.violations_;
  out.worst_ratio = checker.worst_ratio_;
  out.max_dF_N = checker.max_dF_N_;
  out.max_bound_F_N = checker.max_bound_F_N_;
  out.max_input_bound_mps = checker.max_input_bound_mps_;
  out.w_start_mps = (s0.R_W_OB * s.front().loads.v_OB_wake_mps).z();
  out.w_end_mps = (scene.ownship->state().R_W_OB * s.back().loads.v_OB_wake_mps).z();
  out.error_R_m = pilot.error_R_m();
  out.throttle_end = own.controls().throttle;
  out.theta_end_rad = euler_321_from_dcm(scene.ownship->state().R_W_OB.transpose()).theta;
  out.events = events.events().size();
  EXPECT_EQ(out.substeps, n);
  return out;
}

TEST(WakeApproachAero, FromAHundredMetresAftTheWakeComesInSmoothly) {
  const Approach a = fly_approach();
  std::printf(
      "approach: %ld substeps, wake-caused aero force change per substep up to %.3f N, its bound "
      "up to %.3f N, worst ratio to the bound (force and moment) %.4f; wake input bound up to "
      "%.2e m/s per substep\n"
      "  downwash at the start %.3f m/s, at the end %.3f m/s; final UARRSI error (R) %.3f %.3f "
      "%.3f m; throttle %.5f (start trim %.5f), theta %.4f deg (start trim %.4f)\n",
      static_cast<long>(a.substeps), a.max_dF_N, a.max_bound_F_N, a.worst_ratio,
      a.max_input_bound_mps, a.w_start_mps, a.w_end_mps, a.error_R_m.x(), a.error_R_m.y(),
      a.error_R_m.z(), a.throttle_end, a.start_trim.controls.throttle,
      units::rad_to_deg(a.theta_end_rad), units::rad_to_deg(a.start_trim.theta_rad));
  EXPECT_EQ(a.violations, 0) << "worst ratio " << a.worst_ratio;
  // Not vacuous: the approach got there, the wake is felt, and it grew on the way in.
  EXPECT_LT(a.error_R_m.norm(), 1.0);
  EXPECT_NEAR(a.w_end_mps, 4.0, 1.0);
  EXPECT_LT(a.w_start_mps, 0.8 * a.w_end_mps);
  EXPECT_GT(a.max_dF_N, 1.0);
  EXPECT_EQ(a.events, 0u);
  // Tied to the contact trim (tests/engine/wake/wake_trim_test.cpp): after the 20 s hold the pilot
  // flies the in-wake trim's attitude and throttle, not the start's: within 0.1 deg (the start
  // trim is 0.4 deg off) and 20 % of the throttle change from the start trim.
  const WakeTrimComparison c = trim_free_air_and_at_contact(
      test::e7a(), test::default_condition(),
      std::make_shared<const WakeField>(WakeField(
          read_wake_table(test::source_path("assets/wake/kc30a_fl250_280kcas_190t.wake").string()),
          50.0)),
      test::reference_nozzle_p_TB());
  std::printf("  contact trim: throttle %.5f, theta %.4f deg\n", c.in_wake.controls.throttle,
              units::rad_to_deg(c.in_wake.theta_rad));
  EXPECT_NEAR(a.theta_end_rad, c.in_wake.theta_rad, units::deg_to_rad(0.1));
  EXPECT_NEAR(a.throttle_end, c.in_wake.controls.throttle,
              0.2 * std::abs(c.in_wake.controls.throttle - a.start_trim.controls.throttle));
}

TEST(WakeApproachAero, NegativeControlADownwashStepThatTheTableDoesNotImplyIsCaught) {
  // 5 cm/s of downwash added at once half-way in (t = 25 s): about 50 times the largest substep
  // change of the real wake here (1 mm/s, 32 N), and more than its bound (at most 4e-2 m/s).
  const Approach a = fly_approach(0.05, 6000);
  EXPECT_GE(a.violations, 1);
}

}  // namespace
}  // namespace aar
