// The constraint boom's Bullet side: the joints move the way the coordinate convention says, the
// gimbal is pitch-outer (also on a turning tanker), the rates are derivatives of the coordinates,
// the joint force read from btJointFeedback is what the ownship receives, and latch / disconnect
// create and remove the joint without a spike.
#include "aar/boom/constraint/constraint_boom.hpp"

#include <BulletDynamics/Dynamics/btDiscreteDynamicsWorld.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/MLCPSolvers/btMLCPSolver.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "aar/boom/rig/constraint_rig.hpp"
#include "aar/dynamics/bullet_conversions.hpp"

namespace aar::boom {
namespace {

RigParams free_boom(TankerMotion motion = TankerMotion::kStatic) {
  RigParams p;
  p.latched = false;
  p.motion = motion;
  p.hold_wrench = true;
  return p;
}

/// A hold command: the pose, at rest.
JointState hold_at(double theta_rad, double psi_rad, double x_m) {
  JointState s;
  s.theta_rad = theta_rad;
  s.psi_rad = psi_rad;
  s.x_m = x_m;
  return s;
}

/// Nozzle and tube orientation read from the Bullet bodies, in the tanker frame.
struct BulletBoomPose {
  Vec3 p_TB_nozzle;
  Mat3 R_TB_tube;
};
BulletBoomPose bullet_pose(ConstraintRig& rig) {
  // The tanker's pose at the world's time from the path (the kinematic body is only moved to it at
  // the start of the next substep).
  const RigParams& p = rig.params();
  const TankerState ts =
      tanker_path(p.motion, p.speed_mps, p.bank_rad, p.gravity_mps2)(rig.world().time_s());
  ConstraintBoom& b = rig.boom();
  const Mat3 R_W_tube = to_eigen_matrix(b.tube_body().getCenterOfMassTransform().getBasis());
  return {ts.R_W_TB.transpose() * (b.p_W_nozzle() - ts.p_W_m), ts.R_W_TB.transpose() * R_W_tube};
}

// The hold controller settles (wn = 3 rad/s, zeta = 1) to within e^-(3*4)*(1+12) ~ 1e-4 of the
// step in 4 s.
constexpr double kSettled = 1e-4;
// The Bullet joints hold their constraint to the solver's accuracy (measured ~1e-9 m).
constexpr double kJointTol = 1e-6;

TEST(ConstraintBoom, HoldCommandsMoveTheNozzleAsTheConventionSays) {
  struct Case {
    JointState cmd;
    const char* what;
  };
  JointState down, right, in;
  down.theta_rad = 0.05;
  down.x_m = 2.5;
  right.psi_rad = 0.05;
  right.x_m = 2.5;
  in.x_m = 3.5;
  for (const Case& c : {Case{down, "theta"}, Case{right, "psi"}, Case{in, "x"}}) {
    ConstraintRig rig(free_boom());
    const Vec3 p0 = bullet_pose(rig).p_TB_nozzle;
    rig.boom().set_command(c.cmd);
    rig.run(4.0);
    const JointState s = rig.boom().joint_state();
    EXPECT_NEAR(s.theta_rad, c.cmd.theta_rad, kSettled) << c.what;
    EXPECT_NEAR(s.psi_rad, c.cmd.psi_rad, kSettled) << c.what;
    EXPECT_NEAR(s.x_m, c.cmd.x_m, kSettled) << c.what;
    const BulletBoomPose pose = bullet_pose(rig);
    // Where the Bullet bodies put the nozzle is where the convention says for the coordinates read.
    EXPECT_NEAR((pose.p_TB_nozzle -
                 p_TB_nozzle(rig.boom().params().geometry, s.theta_rad, s.psi_rad, s.x_m))
                    .norm(),
                0.0, kJointTol)
        << c.what;
    const Vec3 dp = pose.p_TB_nozzle - p0;
    if (c.cmd.theta_rad > 0) {
      EXPECT_GT(dp.z(), 0.5) << "+theta must lower the nozzle (14.5 m * 0.05 * cos 30)";
    }
    if (c.cmd.psi_rad > 0) {
      EXPECT_GT(dp.y(), 0.5) << "+psi must swing the nozzle right";
    }
    if (c.cmd.x_m > 3) {
      EXPECT_NEAR((pose.p_TB_nozzle - rig.boom().params().geometry.p_TB_pivot_m).norm(), 13.5,
                  kSettled)
          << "+x must push the telescope in";
    }
  }
}

// A boom turned 9 deg to the left: the Bullet gimbal pitches about the turned boom's own lateral
// axis, so the commanded coordinates put the bodies where the one kinematics says.
TEST(ConstraintBoom, HoldCommandsOnABoomTurnedToTheSide) {
  RigParams p = free_boom();
  p.geometry.nominal_azimuth_rad = -9.0 * kPi / 180.0;
  ConstraintRig rig(p);
  const BoomGeometry& g = rig.boom().params().geometry;
  ASSERT_EQ(g.nominal_azimuth_rad, p.geometry.nominal_azimuth_rad);
  const JointState cmd = hold_at(0.05, 0.04, 3.0);
  rig.boom().set_command(cmd);
  double max_residual = 0.0;
  rig.on_substep = [&](const ConstraintBoomSubstep& s) {
    max_residual = std::max(max_residual, std::abs(s.gimbal_residual));
  };
  rig.run(4.0);
  const JointState s = rig.boom().joint_state();
  EXPECT_NEAR(s.theta_rad, cmd.theta_rad, kSettled);
  EXPECT_NEAR(s.psi_rad, cmd.psi_rad, kSettled);
  EXPECT_NEAR(s.x_m, cmd.x_m, kSettled);
  const BulletBoomPose pose = bullet_pose(rig);
  EXPECT_NEAR((pose.p_TB_nozzle - p_TB_nozzle(g, s.theta_rad, s.psi_rad, s.x_m)).norm(), 0.0,
              kJointTol);
  EXPECT_NEAR((pose.R_TB_tube - R_TB_BM(g, s.theta_rad, s.psi_rad)).norm(), 0.0, kJointTol);
  EXPECT_LT(max_residual, kJointTol);
  // The nozzle is left of the tanker's centre line, as a boom turned left puts it.
  EXPECT_LT(pose.p_TB_nozzle.y(), -1.0);
}

TEST(ConstraintBoom, GimbalIsPitchOuterOnATurningTanker) {
  ConstraintRig rig(free_boom(TankerMotion::kTurn));
  rig.boom().set_command(hold_at(0.3, 0.4, 1.0));
  double max_residual = 0.0;
  rig.on_substep = [&](const ConstraintBoomSubstep& s) {
    max_residual = std::max(max_residual, std::abs(s.gimbal_residual));
  };
  rig.run(6.0);
  const JointState s = rig.boom().joint_state();
  EXPECT_NEAR(s.theta_rad, 0.3, kSettled);
  EXPECT_NEAR(s.psi_rad, 0.4, kSettled);
  // The whole tube orientation is R_TB_BM(theta, psi) of a pitch-outer gimbal; a yaw-outer gimbal
  // would differ by ~theta*psi = 0.12 here.
  const BulletBoomPose pose = bullet_pose(rig);
  EXPECT_NEAR(
      (pose.R_TB_tube - R_TB_BM(rig.boom().params().geometry, s.theta_rad, s.psi_rad)).norm(), 0.0,
      kJointTol);
  // While it swings at up to 0.5 rad/s the locked roll row lags by a few microradians.
  EXPECT_LT(max_residual, 1e-5);
}

TEST(ConstraintBoom, RatesAreTheDerivativesOfTheCoordinates) {
  ConstraintRig rig(free_boom(TankerMotion::kTurn));
  rig.boom().set_command(hold_at(0.2, -0.2, 1.0));
  std::vector<JointState> states;
  rig.on_substep = [&](const ConstraintBoomSubstep& s) { states.push_back(s.joint); };
  rig.run(2.0);
  // Symplectic Euler moves positions with the new velocities: (q[n+1] - q[n]) / h is the rate at
  // n+1 up to the chord-versus-tangent difference of the rotating nozzle, h |w|^2 d_b / 2
  // ~ 1e-2 m/s at 0.5 rad/s (measured 1.4e-3 of the largest rate); a sign or index error is O(1).
  const double h = rig.world().fixed_dt_s();
  double max_err = 0.0, max_rate = 0.0;
  for (std::size_t n = 1; n + 1 < states.size(); ++n) {
    const Vec3 fd = (states[n + 1].q() - states[n].q()) / h;
    max_err = std::max(max_err, (fd - states[n + 1].q_dot()).cwiseAbs().maxCoeff());
    max_rate = std::max(max_rate, states[n].q_dot().cwiseAbs().maxCoeff());
  }
  EXPECT_GT(max_rate, 0.1);
  EXPECT_LT(max_err, 5e-3 * max_rate);
}

TEST(ConstraintBoom, JointForceIsWhatTheOwnshipReceives) {
  // Independent of btJointFeedback: the ownship's momentum change over each substep is
  // h (F_external + m g + F_joint) (the gyroscopic torque acts on the rotation only).
  RigParams p;
  p.steps = standard_excitation();
  ConstraintRig rig(p);
  Vec3 v_prev = rig.ownship().v_W();
  const double m = rig.ownship().mass_kg();
  const double h = rig.world().fixed_dt_s();
  double max_err = 0.0, max_F = 0.0;
  rig.on_substep = [&](const ConstraintBoomSubstep& s) {
    const Vec3 v = rig.ownship().v_W();
    const Vec3 F_total = m * (v - v_prev) / h;
    const Vec3 F_expected =
        rig.last_F_W_external() + m * Vec3(0, 0, p.gravity_mps2) + s.F_W_on_ownship;
    max_err = std::max(max_err, (F_total - F_expected).norm());
    max_F = std::max(max_F, s.F_W_on_ownship.norm());
    v_prev = v;
  };
  rig.run(7.0);
  EXPECT_GT(max_F, 4000.0);  // the trim push-back K_x x = 5 kN is there
  // Rounding: m g h ~ 2.7e3 N s per step against v of ~1e-2 m/s: ~1e-9 N.
  EXPECT_LT(max_err, 1e-6);
}

TEST(ConstraintBoom, LatchAndDisconnectWithoutASpike) {
  // The ownship starts 0.3 m aft and 0.2 m below formation, closing under the rig's trim push
  // (5 kN, 0.08 m/s^2); the hold controller flies the nozzle to the UARRSI; latch at 2 cm.
  RigParams p = free_boom();
  p.dp_TB_ownship_m = Vec3(-0.3, 0.1, 0.2);
  ConstraintRig rig(p);
  ConstraintBoom& boom = rig.boom();
  const BoomTuning& sd = boom.params().tuning;
  const BoomGeometry& g = boom.params().geometry;
  double t_latch = -1.0, t_disc = -1.0;
  double max_excess_N = 0.0, max_ramp_N = 0.0, max_after_disc_N = 0.0, max_rate_after = 0.0;
  double rate_at_disc = 0.0, max_a_ownship = 0.0;
  Vec3 v_prev = rig.ownship().v_W();
  rig.on_substep = [&](const ConstraintBoomSubstep& s) {
    const double t_end = s.t_start_s + rig.world().fixed_dt_s();
    if (t_latch < 0) {
      v_prev = rig.ownship().v_W();
      if (boom.nozzle_to_uarrsi_m() < 0.02) {
        boom.latch(t_end);
        t_latch = t_end;
      } else {
        boom.set_command(boom.uarrsi_coordinates());
      }
      return;
    }
    if (t_disc < 0 && s.latched) {
      // What the ramp allows: the massless force of the ramped law in the same state.
      const Vec3 F_ramped = s.R_W_TB * massless_tip_force_TB(g, s.joint.q(), s.loads);
      max_ramp_N = std::max(max_ramp_N, F_ramped.norm());
      const Vec3 v = rig.ownship().v_W();
      if (s.t_start_s < t_latch + 0.5) {
        max_excess_N = std::max(max_excess_N, s.F_W_on_ownship.norm() - F_ramped.norm());
        max_a_ownship = std::max(max_a_ownship, ((v - v_prev) / rig.world().fixed_dt_s()).norm());
      }
      v_prev = v;
      if (t_end >= t_latch + sd.t_rmp_s + 0.5) {
        boom.disconnect();
        t_disc = t_end;
        rate_at_disc = s.joint.q_dot().cwiseAbs().maxCoeff();
      }
      return;
    }
    if (t_disc > 0) {
      max_after_disc_N = std::max(max_after_disc_N, s.F_W_on_ownship.norm());
      max_rate_after = std::max(max_rate_after, s.joint.q_dot().cwiseAbs().maxCoeff());
    }
  };
  rig.run(6.0);
  ASSERT_GT(t_latch, 0.0) << "the nozzle never reached the UARRSI";
  ASSERT_GT(t_disc, 0.0);
  EXPECT_FALSE(boom.latched());
  // Over the first 0.5 s after latch the joint force exceeds the ramped massless force by no more
  // than the inertia of the boom carried along by the ownship (boom mass times the ownship's
  // largest acceleration, ~0.07 m/s^2 * 800 kg = 56 N) plus 1 N; an impact of the telescope at the
  // 0.07 m/s closure-rate mismatch the hold controller leaves would add ~5 kN.
  const double m_boom = boom.params().bodies.tube_mass_kg + boom.params().bodies.telescope_mass_kg;
  std::printf("latch: excess %.2f N, ownship acceleration %.4f m/s^2\n", max_excess_N,
              max_a_ownship);
  EXPECT_GT(max_a_ownship, 0.01);
  EXPECT_LT(max_excess_N, m_boom * max_a_ownship + 1.0) << "spike at latch";
  EXPECT_GT(max_ramp_N, 4000.0);
  // After disconnect no force goes through the (removed) joint and the boom does not jump: the
  // hold controller brakes it from the rates it had (no rate grows by more than 1 mm/s).
  EXPECT_EQ(max_after_disc_N, 0.0);
  EXPECT_LT(max_rate_after, rate_at_disc + 1e-3);
}

// v_W_nozzle() is kept while the telescope's pose, velocities and the substep are unchanged bit
// for bit (the latch envelope and the joint state both ask for it after a substep). Each input,
// changed on its own, must give the chord velocity of the new state, worked out here by hand; a
// memo that missed one of them would return the old value.
TEST(ConstraintBoom, NozzleVelocityFollowsEveryInputOfTheTelescope) {
  ConstraintRig rig(free_boom(TankerMotion::kTurn));
  rig.boom().set_command(hold_at(0.1, -0.1, 1.5));
  rig.run(0.5);  // moving relative to a turning tanker: every velocity component non-zero
  ConstraintBoom& b = rig.boom();
  btRigidBody& tel = b.telescope_body();
  const double h = rig.world().fixed_dt_s();
  auto by_hand = [&] {
    const Vec3 w = to_eigen(tel.getAngularVelocity());
    const Vec3 r = b.p_W_nozzle() - to_eigen(tel.getCenterOfMassPosition());
    const Eigen::AngleAxisd back(-w.norm() * h, w.normalized());
    return Vec3(to_eigen(tel.getLinearVelocity()) + (r - back * r) / h);
  };
  const Vec3 v0 = b.v_W_nozzle();
  ASSERT_GT(to_eigen(tel.getAngularVelocity()).norm(), 0.0);
  EXPECT_EQ(v0, by_hand());
  EXPECT_EQ(b.v_W_nozzle(), v0);  // asked again: the same
  const btTransform tr0 = tel.getCenterOfMassTransform();
  const btVector3 v_lin0 = tel.getLinearVelocity();
  const btVector3 w0 = tel.getAngularVelocity();
  auto restore = [&] {
    tel.setCenterOfMassTransform(tr0);
    tel.setLinearVelocity(v_lin0);
    tel.setAngularVelocity(w0);
  };
  tel.setLinearVelocity(v_lin0 + btVector3(0.0, 0.0, 0.25));
  EXPECT_NE(b.v_W_nozzle(), v0);
  EXPECT_EQ(b.v_W_nozzle(), by_hand());
  restore();
  tel.setAngularVelocity(w0 * 1.5);
  EXPECT_NE(b.v_W_nozzle(), v0);
  EXPECT_EQ(b.v_W_nozzle(), by_hand());
  restore();
  btTransform turned = tr0;
  turned.setBasis(btMatrix3x3(btQuaternion(btVector3(0, 1, 0), 0.2)) * tr0.getBasis());
  tel.setCenterOfMassTransform(turned);
  EXPECT_NE(b.v_W_nozzle(), v0);
  EXPECT_EQ(b.v_W_nozzle(), by_hand());
  restore();
  // The origin moves the nozzle and the CG alike (r is unchanged to rounding): compare by hand.
  btTransform moved = tr0;
  moved.setOrigin(tr0.getOrigin() + btVector3(1234.5, -0.3, 0.7));
  tel.setCenterOfMassTransform(moved);
  EXPECT_EQ(b.v_W_nozzle(), by_hand());
  restore();
  EXPECT_EQ(b.v_W_nozzle(), v0);
}

TEST(ConstraintBoom, RefusesUnphysicalParameters) {
  World world(WorldParams{1.0 / 240.0, 9.80665, SolverKind::kMlcpDantzig, 10});
  RigidBody& own =
      world.add_body(std::make_unique<RigidBody>(ConstraintRig::ownship_mass(), RigidBodyState{}));
  const TankerPath path = tanker_path(TankerMotion::kStatic, 0, 0, 9.80665);
  auto message = [&](const ConstraintBoomParams& p) {
    try {
      ConstraintBoom boom(world, p, path, own, ConstraintRig::uarrsi_OB(), JointState{});
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  ConstraintBoomParams p;
  p.tuning.F_rmpinit = 1.5;
  EXPECT_EQ(message(p), "ConstraintBoom: F_rmpinit: found 1.5, expected a number in [0, 1]");
  p = ConstraintBoomParams{};
  p.tuning.B_x_Ns_per_m = -1.0;
  EXPECT_EQ(message(p), "ConstraintBoom: B_x: found -1, expected a finite number >= 0");
  p = ConstraintBoomParams{};
  p.bodies.telescope_mass_kg = 0.0;
  EXPECT_EQ(message(p), "ConstraintBoom: boom body masses must be > 0");
}

// aar::DantzigMlcp (SolverKind::kMlcpDantzig) against Bullet's own btDantzigSolver
// on the latched rig in a turn with the surge, heave and sway steps: the same motion and joint
// force to rounding (the bilateral rows are factorised at once instead of pivoted in one by one),
// and never the iterative fallback.
TEST(ConstraintBoom, DantzigMlcpMatchesBulletsOwnDantzig) {
  auto run = [](SolverKind solver, std::vector<Vec3>* F, std::vector<Vec3>* p) {
    RigParams rp;
    rp.motion = TankerMotion::kTurn;
    rp.steps = standard_excitation();
    rp.solver = solver;
    ConstraintRig rig(rp);
    rig.on_substep = [&](const ConstraintBoomSubstep& s) {
      F->push_back(s.F_W_on_ownship);
      p->push_back(rig.ownship().p_W());
    };
    rig.run(6.0);
    const auto* mlcp = dynamic_cast<btMLCPSolver*>(rig.world().bullet().getConstraintSolver());
    EXPECT_NE(mlcp, nullptr);
    EXPECT_EQ(mlcp->getNumFallbacks(), 0);
  };
  std::vector<Vec3> F_fast, p_fast, F_stock, p_stock;
  run(SolverKind::kMlcpDantzig, &F_fast, &p_fast);
  run(SolverKind::kMlcpDantzigStock, &F_stock, &p_stock);
  ASSERT_EQ(F_fast.size(), F_stock.size());
  ASSERT_EQ(F_fast.size(), 1440u);
  double max_dF = 0.0, max_F = 0.0, max_dp = 0.0;
  for (std::size_t i = 0; i < F_fast.size(); ++i) {
    max_dF = std::max(max_dF, (F_fast[i] - F_stock[i]).norm());
    max_F = std::max(max_F, F_stock[i].norm());
    max_dp = std::max(max_dp, (p_fast[i] - p_stock[i]).norm());
  }
  // Rounding of two factorisations of the same 12 x 12 system, accumulated over 1440 substeps:
  // measured 1.4e-9 relative in force and 7e-13 m in position; 1e-7 and 1e-7 m leave room for other
  // compilers and stay far below the boom's own physics (the massless-model error is 1e-6 x boom
  // mass in kg, 8e-4 relative here).
  EXPECT_GT(max_F, 1e3);
  EXPECT_LT(max_dF / max_F, 1e-7);
  EXPECT_LT(max_dp, 1e-7);
  std::printf("fast vs stock MLCP: max |dF| / max |F| = %.2e, max |dp| = %.2e m\n", max_dF / max_F,
              max_dp);
}

}  // namespace
}  // namespace aar::boom
