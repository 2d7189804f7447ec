// Acceptance of the constraint boom: the force through the spherical joint against the
// exact massless reference J^-T tau (same state, same substep), stability over rates, boom masses
// and parameters, a steady coordinated turn, energy, all on the latched rig of constraint_rig.hpp
// (free 65 t ownship, I = diag(1e6, 2.4e6, 3.2e6), Ixz 5e4, UARRSI (10.8, 0, -2.0) m; no aero).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "aar/boom/rig/constraint_rig.hpp"

namespace aar::boom {
namespace {

// The massless reference ignores the boom's inertia; the measured floor is ~0.93e-6 per kg of boom
// (RMS relative, docs/constraint-boom.md): the acceptance bound is 2e-6 per kg.
constexpr double kForceErrorPerKg = 2e-6;
// UARRSI joint drift at 240 Hz (measured 7e-9 m).
constexpr double kDrift240 = 1e-5;
// Stability: no NaN and the UARRSI drift below 1 mm.
constexpr double kDriftStable = 1e-3;

RigParams excited(double rate_hz, double mass_kg) {
  RigParams p;
  p.rate_hz = rate_hz;
  p.boom_mass_kg = mass_kg;
  p.steps = standard_excitation();
  return p;
}

TEST(ConstraintAcceptance, JointForceMatchesTheMasslessReference) {
  for (TankerMotion motion : {TankerMotion::kStatic, TankerMotion::kStraight}) {
    for (double mass : {5.0, 50.0, 500.0}) {
      RigParams p = excited(240.0, mass);
      p.motion = motion;
      ConstraintRig rig(p);
      rig.run(8.0);
      const RigStats& s = rig.stats();
      const std::string what = "mass " + std::to_string(mass) + " kg, motion " +
                               std::to_string(static_cast<int>(motion));
      ASSERT_TRUE(s.finite) << what;
      EXPECT_LT(s.force_rms_rel(), kForceErrorPerKg * mass) << what;
      EXPECT_LT(s.max_drift_m, kDrift240) << what;
      // The reference is not trivially small: the trim push-back alone is K_x x = 5 kN.
      EXPECT_GT(std::sqrt(s.sum_ref2 / static_cast<double>(s.substeps)), 4000.0) << what;
    }
  }
}

void expect_stable(const RigParams& p, const std::string& what) {
  ConstraintRig rig(p);
  rig.run(5.0);
  EXPECT_TRUE(rig.stats().finite) << what;
  EXPECT_LT(rig.stats().max_drift_m, kDriftStable) << what;
}

TEST(ConstraintAcceptance, StableOverRatesAndBoomMasses) {
  for (double rate : {60.0, 240.0, 1000.0}) {
    for (double mass : {0.5, 5.0, 50.0, 500.0, 2000.0}) {
      expect_stable(excited(rate, mass),
                    "static, " + std::to_string(rate) + " Hz, " + std::to_string(mass) + " kg");
    }
    for (double mass : {0.5, 2000.0}) {
      RigParams p = excited(rate, mass);
      p.motion = TankerMotion::kTurn;
      expect_stable(p, "turn, " + std::to_string(rate) + " Hz, " + std::to_string(mass) + " kg");
    }
  }
}

TEST(ConstraintAcceptance, StableForEachParameterAtATenthAndTenTimesItsDefault) {
  // Latched at t = 0 so that the ramp parameters matter. The pivot springs default to zero, so
  // they are scaled from 1e6 N m/rad (a stiff value: 4.8 kN/m at the nozzle). F_rmpinit 10x is
  // clamped to its range [0, 1].
  struct Knob {
    const char* name;
    double BoomTuning::*field;
    double base;
    double max;
  };
  const BoomTuning d;
  const Knob knobs[] = {
      {"K_rtheta", &BoomTuning::K_rtheta_Nm_per_rad, 1e6, 1e300},
      {"B_rtheta", &BoomTuning::B_rtheta_Nms_per_rad, d.B_rtheta_Nms_per_rad, 1e300},
      {"K_rpsi", &BoomTuning::K_rpsi_Nm_per_rad, 1e6, 1e300},
      {"B_rpsi", &BoomTuning::B_rpsi_Nms_per_rad, d.B_rpsi_Nms_per_rad, 1e300},
      {"K_x", &BoomTuning::K_x_N_per_m, d.K_x_N_per_m, 1e300},
      {"B_x", &BoomTuning::B_x_Ns_per_m, d.B_x_Ns_per_m, 1e300},
      {"F_rmpinit", &BoomTuning::F_rmpinit, d.F_rmpinit, 1.0},
      {"t_rmp", &BoomTuning::t_rmp_s, d.t_rmp_s, 1e300},
  };
  for (double rate : {60.0, 240.0, 1000.0}) {
    for (const Knob& k : knobs) {
      for (double factor : {0.1, 10.0}) {
        RigParams p = excited(rate, 800.0);
        p.latch_t_s = 0.0;
        p.tuning.*k.field = std::min(k.base * factor, k.max);
        expect_stable(p, std::string(k.name) + " x" + std::to_string(factor) + " at " +
                             std::to_string(rate) + " Hz");
        if (rate == 240.0) {
          p.motion = TankerMotion::kTurn;
          expect_stable(p, std::string(k.name) + " x" + std::to_string(factor) + " in a turn");
        }
      }
    }
  }
}

TEST(ConstraintAcceptance, SteadyTurnInFormationLooksLikeStraightFlight) {
  // Latched, ownship in formation, no excitation: in the tanker frame nothing moves, so the boom
  // rates vanish and the joint force in tanker axes equals straight flight's.
  RigParams turn;
  turn.motion = TankerMotion::kTurn;
  RigParams straight;
  straight.motion = TankerMotion::kStraight;
  ConstraintRig rig_turn(turn), rig_straight(straight);
  double max_rate = 0.0, max_rate_settled = 0.0, max_dF = 0.0, max_F = 0.0;
  Vec3 F_TB_straight = Vec3::Zero();
  rig_straight.on_substep = [&](const ConstraintBoomSubstep& s) {
    F_TB_straight = s.R_W_TB.transpose() * s.F_W_on_ownship;
  };
  rig_turn.on_substep = [&](const ConstraintBoomSubstep& s) {
    max_rate = std::max(max_rate, s.joint.q_dot().cwiseAbs().maxCoeff());
    if (s.t_start_s > 0.1) {
      max_rate_settled = std::max(max_rate_settled, s.joint.q_dot().cwiseAbs().maxCoeff());
    }
    const Vec3 F_TB = s.R_W_TB.transpose() * s.F_W_on_ownship;
    max_F = std::max(max_F, F_TB.norm());
    max_dF = std::max(max_dF, (F_TB - F_TB_straight).norm());
  };
  for (int i = 0; i < 20 * 240; ++i) {
    rig_straight.world().step_substeps(1);
    rig_turn.world().step_substeps(1);
  }
  std::printf("turn: max rate %.3e (after 0.1 s %.3e), max |dF| %.3e N of %.1f N\n", max_rate,
              max_rate_settled, max_dF, max_F);
  ASSERT_TRUE(rig_turn.stats().finite);
  EXPECT_GT(max_F, 4000.0);
  // Rates [rad/s, m/s]: a start-up transient of 1.3e-5 m/s in the second substep (the first
  // solve trims O(h^2) mismatches of the initial velocities), then below 3e-7 for 20 s. For scale:
  // rates taken against the tanker's tangent velocities instead of its chords read 4e-5, and
  // absolute (not tanker-relative) rates would read the turn rate, 2.2e-2 rad/s.
  EXPECT_LT(max_rate, 2e-5);
  EXPECT_LT(max_rate_settled, 1e-6);
  // Loads: within 2e-4 of the 5 kN load (measured 0.9 N, mostly the start-up transient).
  EXPECT_LT(max_dF, 2e-4 * max_F);
}

/// Energy of the latched system with a static tanker and no gravity [J]: kinetic (ownship and boom
/// bodies) plus spring energy of the linear law.
double energy(ConstraintRig& rig) {
  return rig.ownship_kinetic_energy_J() + rig.boom().boom_kinetic_energy_J() +
         rig.boom().spring_energy_J(rig.boom().joint_state());
}

RigParams free_oscillation(bool dampers) {
  RigParams p;
  p.gravity_mps2 = 0.0;
  p.hold_wrench = false;
  p.tuning.K_rtheta_Nm_per_rad = 1e6;
  p.tuning.K_rpsi_Nm_per_rad = 1e6;
  if (!dampers) {
    p.tuning.B_rtheta_Nms_per_rad = p.tuning.B_rpsi_Nms_per_rad = p.tuning.B_x_Ns_per_m = 0.0;
  }
  p.dv_W_ownship_mps = Vec3(0.2, 0.15, -0.1);
  p.dw_OB_ownship_radps = Vec3(0.002, -0.001, 0.001);
  return p;
}

TEST(ConstraintAcceptance, EnergyIsConservedWithoutDampers) {
  ConstraintRig rig(free_oscillation(false));
  const double E0 = energy(rig);
  double max_dev = 0.0;
  for (int i = 0; i < 60 * 4; ++i) {
    rig.run(0.25);
    max_dev = std::max(max_dev, std::abs(energy(rig) - E0));
  }
  std::printf("energy: E0 %.3f J, max deviation %.3e relative\n", E0, max_dev / E0);
  ASSERT_TRUE(rig.stats().finite);
  EXPECT_LT(max_dev, 5e-3 * E0);
}

TEST(ConstraintAcceptance, EnergyLostEqualsTheDamperWork) {
  ConstraintRig rig(free_oscillation(true));
  const BoomTuning& sd = rig.boom().params().tuning;
  const double h = rig.world().fixed_dt_s();
  auto damper_power = [&](const JointState& s) {
    return sd.B_rtheta_Nms_per_rad * s.theta_dot_radps * s.theta_dot_radps +
           sd.B_rpsi_Nms_per_rad * s.psi_dot_radps * s.psi_dot_radps +
           sd.B_x_Ns_per_m * s.x_dot_mps * s.x_dot_mps;
  };
  const double E0 = energy(rig);
  double P_prev = damper_power(rig.boom().joint_state());
  double W_damp = 0.0;  // trapezoidal integral of the damper power [J]
  rig.on_substep = [&](const ConstraintBoomSubstep&) {
    const double P = damper_power(rig.boom().joint_state());
    W_damp += 0.5 * (P + P_prev) * h;
    P_prev = P;
  };
  rig.run(20.0);
  const double lost = E0 - energy(rig);
  std::printf("damped: E0 %.3f J, lost %.3f J, damper work %.3f J\n", E0, lost, W_damp);
  ASSERT_GT(lost, 0.3 * E0);
  EXPECT_NEAR(lost, W_damp, 1e-2 * W_damp);
}

}  // namespace
}  // namespace aar::boom
