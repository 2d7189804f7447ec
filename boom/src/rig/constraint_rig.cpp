#include "aar/boom/rig/constraint_rig.hpp"

#include <cmath>

namespace aar::boom {

TankerPath tanker_path(TankerMotion motion, double V, double bank, double g) {
  switch (motion) {
    case TankerMotion::kStatic:
      return [](double) { return TankerState{}; };
    case TankerMotion::kStraight:
      return [V](double t) {
        TankerState s;
        s.p_W_m = Vec3(V * t, 0, 0);
        s.v_W_mps = Vec3(V, 0, 0);
        return s;
      };
    case TankerMotion::kTurn:
      break;
  }
  // Coordinated level turn to the right: turn rate w = g tan(bank) / V about +z_W, radius V / w.
  const double w = g * std::tan(bank) / V;
  const double R = V / w;
  return [V, w, R, bank](double t) {
    const double chi = w * t;
    TankerState s;
    s.p_W_m = Vec3(R * std::sin(chi), R * (1.0 - std::cos(chi)), 0.0);
    s.v_W_mps = V * Vec3(std::cos(chi), std::sin(chi), 0.0);
    s.a_W_mps2 = V * w * Vec3(-std::sin(chi), std::cos(chi), 0.0);
    s.R_W_TB = rotation_W_from_euler(chi, 0.0, bank);
    s.w_TB_radps = s.R_W_TB.transpose() * Vec3(0, 0, w);
    return s;
  };
}

std::vector<ExcitationStep> standard_excitation() {
  return {{1.0, Vec3(2000, 0, 0)}, {3.0, Vec3(0, 0, 1000)}, {5.0, Vec3(0, 1000, 0)}};
}

double RigStats::force_rms_rel() const {
  return sum_ref2 > 0 ? std::sqrt(sum_err2 / sum_ref2) : 0.0;
}

MassProperties ConstraintRig::ownship_mass() {
  MassProperties mp;
  mp.mass_kg = 65000;
  mp.Ixx_kgm2 = 1.0e6;
  mp.Iyy_kgm2 = 2.4e6;
  mp.Izz_kgm2 = 3.2e6;
  mp.Ixz_kgm2 = 5.0e4;
  return mp;
}

/// The ownship's prescribed loads: the hold wrench and the excitation steps.
class ConstraintRig::Driver final : public Action {
 public:
  explicit Driver(ConstraintRig& rig) : rig_(rig) {}
  void apply(const SubstepContext& ctx) override {
    RigidBody& own = *rig_.ownship_;
    const RigParams& p = rig_.params_;
    Vec3 F_W = Vec3::Zero();
    if (p.hold_wrench) {
      const TankerState ts = rig_.path_(ctx.t_s);
      // The formation acceleration as the second difference of the formation path: the exact
      // velocity change of symplectic Euler between the chords before and after t (the continuous
      // a_T + w x (w x r) differs by O(h^2) and lets the ownship creep off by ~1e-5 m/s in 20 s).
      const double h = ctx.dt_s;
      auto P = [&](double t) { return rig_.path_(t).p_W_point(rig_.p_TB_ownship_); };
      const Vec3 a_rigid = (P(ctx.t_s + h) - 2.0 * P(ctx.t_s) + P(ctx.t_s - h)) / (h * h);
      const double m = own.mass_kg();
      F_W += m * (a_rigid - Vec3(0, 0, p.gravity_mps2)) - ts.R_W_TB * rig_.F_TB_trim_;
      // Trim moment of the boom load about the CG, and the torque of the steady rotation.
      const Vec3 F_OB_trim = own.R_W_OB().transpose() * ts.R_W_TB * rig_.F_TB_trim_;
      const Vec3 w = own.w_OB();
      own.apply_moment_OB(-uarrsi_OB().cross(F_OB_trim) + w.cross(own.J_OB() * w));
    }
    for (const ExcitationStep& s : p.steps) {
      if (ctx.t_s >= s.t_s) {
        F_W += own.R_W_OB() * s.F_OB_N;
      }
    }
    own.apply_force_W(F_W);
    rig_.last_F_W_ext_ = F_W;
  }
  std::string_view name() const override { return "rig_driver"; }

 private:
  ConstraintRig& rig_;
};

ConstraintRig::ConstraintRig(const RigParams& p) : params_(p) {
  path_ = tanker_path(p.motion, p.speed_mps, p.bank_rad, p.gravity_mps2);
  WorldParams wp;
  wp.fixed_dt_s = 1.0 / p.rate_hz;
  wp.gravity_mps2 = p.gravity_mps2;
  wp.solver = p.solver;
  wp.solver_iterations = p.solver_iterations;
  world_ = std::make_unique<World>(wp);

  ConstraintBoomParams bp;
  bp.geometry = p.geometry;
  bp.bodies = boom_bodies_with_total_mass(p.boom_mass_kg);
  bp.tuning = p.tuning;
  JointState trim;
  trim.x_m = bp.geometry.nominal_x_m;
  const Vec3 p_TB_noz = p_TB_nozzle(bp.geometry, trim.theta_rad, trim.psi_rad, trim.x_m);
  p_TB_ownship_ = p_TB_noz - uarrsi_OB();  // formation attitude = tanker attitude
  JointLoads trim_loads = linear_spring_damper(bp.tuning, trim, 1.0);
  F_TB_trim_ = massless_tip_force_TB(bp.geometry, trim.q(), trim_loads);

  RigidBodyState s0 = formation_state(0.0);
  s0.p_W_m += path_(0.0).R_W_TB * p.dp_TB_ownship_m;
  s0.v_W_mps += p.dv_W_ownship_mps;
  s0.w_OB_radps += p.dw_OB_ownship_radps;
  ownship_ = &world_->add_body(std::make_unique<RigidBody>(ownship_mass(), s0));
  driver_ = std::make_unique<Driver>(*this);
  world_->add_action(driver_.get());
  boom_ = std::make_unique<ConstraintBoom>(*world_, bp, path_, *ownship_, uarrsi_OB(), trim);
  if (p.latched) {
    boom_->latch(p.latch_t_s);
  }
  boom_->set_substep_callback([this](const ConstraintBoomSubstep& s) {
    ++stats_.substeps;
    if (s.latched) {
      const Vec3 F_ref_W =
          s.R_W_TB * massless_tip_force_TB(boom_->params().geometry, s.joint.q(), s.loads);
      const double e2 = (s.F_W_on_ownship - F_ref_W).squaredNorm();
      stats_.sum_err2 += e2;
      stats_.sum_ref2 += F_ref_W.squaredNorm();
      stats_.max_err_N = std::max(stats_.max_err_N, std::sqrt(e2));
      stats_.max_drift_m = std::max(stats_.max_drift_m, s.drift_m);
      if (!std::isfinite(e2) || !std::isfinite(s.drift_m)) {
        stats_.finite = false;
      }
    }
    if (!std::isfinite(s.joint.theta_rad + s.joint.psi_rad + s.joint.x_m)) {
      stats_.finite = false;
    }
    if (on_substep) {
      on_substep(s);
    }
  });
}

ConstraintRig::~ConstraintRig() {
  boom_.reset();
  world_->remove_action(driver_.get());
}

RigidBodyState ConstraintRig::formation_state(double t) const {
  const TankerState ts = path_(t);
  RigidBodyState s;
  s.p_W_m = ts.p_W_point(p_TB_ownship_);
  // The chord over the substep before: with symplectic Euler and the exact formation
  // acceleration, the ownship then stays on the formation path to O(h^2) (the tangent velocity
  // would put it a h / 2 off and set the latched system oscillating).
  const double h = 1.0 / params_.rate_hz;
  s.v_W_mps = (s.p_W_m - path_(t - h).p_W_point(p_TB_ownship_)) / h;
  s.R_W_OB = ts.R_W_TB;
  s.w_OB_radps = ts.w_TB_radps;
  return s;
}

double ConstraintRig::ownship_kinetic_energy_J() const {
  const Vec3 v = ownship_->v_W();
  const Vec3 w = ownship_->w_OB();
  return 0.5 * ownship_->mass_kg() * v.squaredNorm() + 0.5 * w.dot(ownship_->J_OB() * w);
}

void ConstraintRig::run(double duration_s) {
  const auto n = static_cast<std::int64_t>(std::llround(duration_s * params_.rate_hz));
  world_->step_substeps(n);
}

}  // namespace aar::boom
