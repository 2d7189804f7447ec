// Tests of aar/dynamics/world.hpp's Bullet world: it skips the collision work for bodies that
// cannot collide, so a non-colliding body must move exactly as in Bullet's own
// btDiscreteDynamicsWorld, colliding bodies must still collide, a body with nothing to solve
// moves as Bullet's solver moves it, and an absurd or non-finite state must fare as in Bullet.
#include "aar/dynamics/world.hpp"

#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <utility>

#include "aar/dynamics/bullet_conversions.hpp"
#include "support/bullet_bits.hpp"
#include "support/test_support.hpp"

namespace aar {
namespace {

constexpr double kH = 1.0 / 240.0;

RigidBodyState tumbling_start() {
  RigidBodyState s;
  s.p_W_m = Vec3(10.0, -5.0, -3000.0);
  s.v_W_mps = Vec3(200.0, 3.0, -1.0);
  s.R_W_OB = rotation_W_from_euler(0.3, 0.1, -0.2);
  s.w_OB_radps = Vec3(0.5, -0.3, 0.8);
  return s;
}

// The same body and loads on a stock btDiscreteDynamicsWorld, with the World's substep order
// (clear forces, gravity, then the loads, all in the pre-tick).
struct StockWorld {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  RigidBody* body = nullptr;
  static void pre_tick(btDynamicsWorld* w, double) {
    auto* self = static_cast<StockWorld*>(w->getWorldUserInfo());
    self->world.clearForces();
    self->world.applyGravity();
    self->body->apply_force_OB(Vec3(1.0e4, -2.0e3, 5.0e3), Vec3(3.0, 1.0, 0.5));
  }
  explicit StockWorld(RigidBody* b) : body(b) {
    world.setGravity(btVector3(0, 0, 9.80665));
    world.setInternalTickCallback(&StockWorld::pre_tick, this, true);
    world.addRigidBody(&b->bullet(), btBroadphaseProxy::DefaultFilter, 0);
  }
  ~StockWorld() { world.removeRigidBody(&body->bullet()); }
};

struct OffsetForce final : Action {
  RigidBody* body = nullptr;
  void apply(const SubstepContext&) override {
    body->apply_force_OB(Vec3(1.0e4, -2.0e3, 5.0e3), Vec3(3.0, 1.0, 0.5));
  }
  std::string_view name() const override { return "offset_force"; }
};

using test::same_bits;

// The same tumbling, pushed body (Bullet's implicit gyroscopic term: the stock world has no
// midpoint torque of ours) in a World and in a stock world, stepped side by side.
struct SideBySide {
  static WorldParams params() {
    WorldParams wp;
    wp.fixed_dt_s = kH;
    return wp;
  }
  World world{params()};
  RigidBody& ours;
  RigidBody stock_body{test::e7a_reference_mass(), tumbling_start(), nullptr,
                       GyroscopicTerm::kBulletImplicit};
  OffsetForce force;
  StockWorld stock{&stock_body};
  SideBySide()
      : ours(
            world.add_body(std::make_unique<RigidBody>(test::e7a_reference_mass(), tumbling_start(),
                                                       nullptr, GyroscopicTerm::kBulletImplicit))) {
    force.body = &ours;
    world.add_action(&force);
  }
  void step(int n) {
    for (int i = 0; i < n; ++i) {
      world.step_substeps(1);
      stock.world.stepSimulation(kH, 1, kH);
    }
  }
};

TEST(World, ANonCollidingBodyMovesExactlyAsInBulletsOwnWorld) {
  SideBySide s;
  s.step(2400);
  const btRigidBody& b = s.ours.bullet();
  const btRigidBody& stock = s.stock_body.bullet();
  EXPECT_TRUE(same_bits(b.getWorldTransform(), stock.getWorldTransform()));
  EXPECT_TRUE(
      same_bits(b.getInterpolationWorldTransform(), stock.getInterpolationWorldTransform()));
  EXPECT_TRUE(same_bits(b.getLinearVelocity(), stock.getLinearVelocity()));
  EXPECT_TRUE(same_bits(b.getAngularVelocity(), stock.getAngularVelocity()));
  EXPECT_GT((s.ours.p_W() - tumbling_start().p_W_m).norm(), 1000.0);  // it did move
}

// Without Bullet's gyroscopic terms the lone body has nothing for a solver to do: the World adds
// its force and torque impulses with btRigidBody::integrateVelocities instead of Bullet's island
// pass and solver. The same motion to rounding (the solver multiplies the torque by the inverse
// inertia from the other side) after ten seconds of a tumbling, pushed body.
TEST(World, ABodyWithNothingToSolveMovesAsInBulletsOwnWorld) {
  SideBySide s;
  s.ours.bullet().setFlags(0);
  s.stock_body.bullet().setFlags(0);
  s.step(2400);
  const btRigidBody& b = s.ours.bullet();
  const btRigidBody& stock = s.stock_body.bullet();
  const Vec3 dp =
      to_eigen(b.getWorldTransform().getOrigin() - stock.getWorldTransform().getOrigin());
  const Vec3 dv = to_eigen(b.getLinearVelocity() - stock.getLinearVelocity());
  const Vec3 dw = to_eigen(b.getAngularVelocity() - stock.getAngularVelocity());
  EXPECT_LT(dp.norm(), 1e-9 * s.ours.p_W().norm());
  EXPECT_LT(dv.norm(), 1e-9 * s.ours.v_W().norm());
  EXPECT_LT(dw.norm(), 1e-9 * to_eigen(stock.getAngularVelocity()).norm());
  EXPECT_GT(to_eigen(stock.getAngularVelocity()).norm(), 0.1);  // it does tumble
}

// A body given damping is damped exactly as Bullet does it.
TEST(World, ADampedBodyIsDampedExactlyAsInBulletsOwnWorld) {
  SideBySide s;
  s.ours.bullet().setDamping(0.05, 0.1);
  s.stock_body.bullet().setDamping(0.05, 0.1);
  s.step(240);
  const btRigidBody& b = s.ours.bullet();
  const btRigidBody& stock = s.stock_body.bullet();
  EXPECT_TRUE(same_bits(b.getLinearVelocity(), stock.getLinearVelocity()));
  EXPECT_TRUE(same_bits(b.getAngularVelocity(), stock.getAngularVelocity()));
  EXPECT_TRUE(same_bits(b.getWorldTransform(), stock.getWorldTransform()));
}

// A body the World did not build (as the constraint boom's) is damped as Bullet does it, with or
// without Bullet's "additional damping" (which scales slow velocities by 0.005 every substep);
// noted as built without it (note_no_additional_damping), its zero damping is skipped, to the bit.
TEST(World, AdditionalDampingIsAppliedAsInBulletsOwnWorld) {
  for (const auto& [additional, noted] :
       {std::pair{false, false}, std::pair{true, false}, std::pair{false, true}}) {
    btSphereShape shape(1.0);
    auto make = [&] {
      btRigidBody::btRigidBodyConstructionInfo ci(500.0, nullptr, &shape, btVector3(80, 90, 100));
      ci.m_additionalDamping = additional;
      auto b = std::make_unique<btRigidBody>(ci);
      b->setActivationState(DISABLE_DEACTIVATION);
      b->setLinearVelocity(btVector3(0.05, -0.02, 0.01));  // below Bullet's 0.1 m/s threshold
      b->setAngularVelocity(btVector3(0.03, 0.0, -0.04));
      return b;
    };
    WorldParams wp;
    wp.fixed_dt_s = kH;
    wp.gravity_mps2 = 0.0;
    World world(wp);
    auto ours = make();
    world.bullet().addRigidBody(ours.get(), btBroadphaseProxy::DefaultFilter, 0);
    if (noted) world.note_no_additional_damping(ours.get());
    btDefaultCollisionConfiguration config;
    btCollisionDispatcher dispatcher(&config);
    btDbvtBroadphase broadphase;
    btSequentialImpulseConstraintSolver solver;
    btDiscreteDynamicsWorld stock(&dispatcher, &broadphase, &solver, &config);
    stock.setGravity(btVector3(0, 0, 0));
    auto theirs = make();
    stock.addRigidBody(theirs.get(), btBroadphaseProxy::DefaultFilter, 0);
    for (int i = 0; i < 3; ++i) {
      world.step_substeps(1);
      stock.stepSimulation(kH, 1, kH);
    }
    EXPECT_TRUE(same_bits(ours->getLinearVelocity(), theirs->getLinearVelocity())) << additional;
    EXPECT_TRUE(same_bits(ours->getAngularVelocity(), theirs->getAngularVelocity())) << additional;
    // Damped away (0.005^3) or untouched.
    EXPECT_NEAR(ours->getLinearVelocity().x(), additional ? 0.05 * 1.25e-7 : 0.05, 1e-15)
        << additional;
    world.bullet().removeRigidBody(ours.get());
    stock.removeRigidBody(theirs.get());
  }
}

TEST(World, CollidingBodiesStillCollideAndOthersPassThrough) {
  // Two spheres (radius 0.5 m) flying at each other at 5 m/s from 3 m apart meet after 0.2 s;
  // colliding, the left one never gets past the right one. A third, non-colliding, sphere on
  // the same line passes through the right one.
  const MassProperties mp = test::e7a_reference_mass();
  auto at = [](double x, double vx) {
    RigidBodyState s;
    s.p_W_m = Vec3(x, 0.0, 0.0);
    s.v_W_mps = Vec3(vx, 0.0, 0.0);
    return s;
  };
  WorldParams wp;
  wp.fixed_dt_s = kH;
  wp.gravity_mps2 = 0.0;
  World world(wp);
  RigidBody& left = world.add_body(
      std::make_unique<RigidBody>(mp, at(0.0, 5.0), std::make_unique<btSphereShape>(0.5)), true);
  RigidBody& right = world.add_body(
      std::make_unique<RigidBody>(mp, at(3.0, -5.0), std::make_unique<btSphereShape>(0.5)), true);
  RigidBody& ghost = world.add_body(
      std::make_unique<RigidBody>(mp, at(6.0, -10.0), std::make_unique<btSphereShape>(0.5)));
  for (int i = 0; i < 240; ++i) {
    world.step_substeps(1);
  }
  EXPECT_LT(left.p_W().x(), right.p_W().x() - 0.9);
  EXPECT_LT(left.v_W().x(), 0.0);  // bounced back
  EXPECT_LT(ghost.p_W().x(), right.p_W().x() - 5.0);
  EXPECT_NEAR(ghost.v_W().x(), -10.0, 1e-9);
}

TEST(World, AnAbsurdStateFaresAsInBullet) {
  // Bullet's AABB update takes a body whose AABB overflows (here: moving 4000 km in a substep)
  // out of the simulation, unless the body has DISABLE_DEACTIVATION (as aar::RigidBody sets);
  // the skipped collision work must not change either outcome, nor that of a NaN state.
  const MassProperties mp = test::e7a_reference_mass();
  for (const bool can_sleep : {true, false}) {
    for (const double vx : {1.0e9, std::numeric_limits<double>::quiet_NaN()}) {
      RigidBodyState s = tumbling_start();
      s.v_W_mps.x() = vx;
      WorldParams wp;
      wp.fixed_dt_s = kH;
      World world(wp);
      RigidBody& b = world.add_body(std::make_unique<RigidBody>(mp, s));
      RigidBody stock_body(mp, s);
      StockWorld stock(&stock_body);
      if (can_sleep) {
        b.bullet().forceActivationState(ACTIVE_TAG);
        stock_body.bullet().forceActivationState(ACTIVE_TAG);
      }
      for (int i = 0; i < 3; ++i) {
        world.step_substeps(1);
        stock.world.stepSimulation(kH, 1, kH);
        EXPECT_EQ(b.bullet().getActivationState(), stock_body.bullet().getActivationState())
            << "vx " << vx << " step " << i;
      }
      if (std::isfinite(vx)) {
        EXPECT_EQ(b.bullet().getActivationState(),
                  can_sleep ? DISABLE_SIMULATION : DISABLE_DEACTIVATION);
      }
    }
  }
}

// A Registration removes what it registered when it goes, once, however it was moved; an empty
// one removes nothing.
TEST(World, ARegistrationRemovesItsActionAndObserverWhenItGoes) {
  World world({1.0 / 240.0, 0.0});
  struct Counter final : Action, StepObserver {
    int applied = 0, observed = 0;
    void apply(const SubstepContext&) override { ++applied; }
    std::string_view name() const override { return "counter"; }
    void after_substep(const SubstepContext&) override { ++observed; }
  } c;
  Registration kept;
  {
    Registration a = world.register_action(&c);
    Registration o = world.register_observer(&c);
    world.step_substeps(2);
    EXPECT_EQ(c.applied, 2);
    EXPECT_EQ(c.observed, 2);
    kept = std::move(o);  // the observer stays registered, the action goes with `a`
    EXPECT_FALSE(o);
  }
  world.step_substeps(1);
  EXPECT_EQ(c.applied, 2);
  EXPECT_EQ(c.observed, 3);
  kept.reset();
  kept.reset();  // a second reset is a no-op
  world.step_substeps(1);
  EXPECT_EQ(c.observed, 3);
}

}  // namespace
}  // namespace aar
