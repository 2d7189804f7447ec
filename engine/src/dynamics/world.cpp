#include "aar/dynamics/world.hpp"

#include <BulletDynamics/ConstraintSolver/btSequentialImpulseConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/MLCPSolvers/btDantzigSolver.h>
#include <BulletDynamics/MLCPSolvers/btMLCPSolver.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "aar/dynamics/bullet_conversions.hpp"
#include "aar/dynamics/mlcp_solver.hpp"
#include "lean_dynamics_world.hpp"

namespace aar {
std::unique_ptr<btCollisionConfiguration> small_collision_configuration() {
  btDefaultCollisionConstructionInfo cci;
  cci.m_defaultMaxPersistentManifoldPoolSize = 64;
  cci.m_defaultMaxCollisionAlgorithmPoolSize = 64;
  return std::make_unique<btDefaultCollisionConfiguration>(cci);
}

World::World(const WorldParams& params) : params_(params) {
  if (!(params_.fixed_dt_s > 0.0) || !std::isfinite(params_.fixed_dt_s)) {
    throw std::invalid_argument("World: fixed_dt_s must be positive, found " +
                                std::to_string(params_.fixed_dt_s));
  }
  collision_config_ = small_collision_configuration();
  dispatcher_ = std::make_unique<btCollisionDispatcher>(collision_config_.get());
  broadphase_ = std::make_unique<btDbvtBroadphase>();
  switch (params_.solver) {
    case SolverKind::kSequentialImpulse:
      solver_ = std::make_unique<btSequentialImpulseConstraintSolver>();
      world_ = std::make_unique<LeanDynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                                   solver_.get(), collision_config_.get());
      break;
    case SolverKind::kMlcpDantzig:
    case SolverKind::kMlcpDantzigStock:
      if (params_.solver == SolverKind::kMlcpDantzig) {
        mlcp_inner_ = std::make_unique<DantzigMlcp>();
      } else {
        mlcp_inner_ = std::make_unique<btDantzigSolver>();
      }
      solver_ = std::make_unique<btMLCPSolver>(mlcp_inner_.get());
      world_ = std::make_unique<LeanDynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                                   solver_.get(), collision_config_.get());
      // No split impulse: joint rows have no penetration to push out, so btMLCPSolver's second
      // MLCP a substep would solve for exactly zero. Contacts, if a body collides, are pushed
      // apart in the velocity solve instead (Bullet's Baumgarte term).
      world_->getSolverInfo().m_splitImpulse = false;
      break;
    case SolverKind::kMultiBody: {
      auto mb_solver = std::make_unique<btMultiBodyConstraintSolver>();
      btMultiBodyConstraintSolver* raw = mb_solver.get();
      solver_ = std::move(mb_solver);
      world_ = std::make_unique<btMultiBodyDynamicsWorld>(dispatcher_.get(), broadphase_.get(), raw,
                                                          collision_config_.get());
      break;
    }
  }
  world_->setGravity(btVector3(0, 0, params_.gravity_mps2));
  world_->getSolverInfo().m_numIterations = params_.solver_iterations;
  // Both callbacks share one user pointer (Bullet keeps a single m_worldUserInfo).
  world_->setInternalTickCallback(&World::pre_tick_trampoline, this, true);
  world_->setInternalTickCallback(&World::post_tick_trampoline, this, false);
}

World::~World() {
  for (auto& b : bodies_) {
    world_->removeRigidBody(&b->bullet());
  }
}

RigidBody& World::add_body(std::unique_ptr<RigidBody> body, bool collides) {
  if (collides) {
    world_->addRigidBody(&body->bullet());
  } else {
    world_->addRigidBody(&body->bullet(), btBroadphaseProxy::DefaultFilter, 0);
  }
  // addRigidBody overwrites the body's gravity with the world's: that is what we want here.
  note_no_additional_damping(&body->bullet());  // aar::RigidBody never turns it on
  bodies_.push_back(std::move(body));
  return *bodies_.back();
}

void World::note_no_additional_damping(const btRigidBody* body) {
  if (auto* lean = dynamic_cast<LeanDynamicsWorld*>(world_.get())) {
    lean->note_no_additional_damping(body);
  }
}

void World::add_action(Action* action) {
  actions_.push_back(action);
}
void World::remove_action(Action* action) {
  actions_.erase(std::remove(actions_.begin(), actions_.end(), action), actions_.end());
}
void World::add_observer(StepObserver* observer) {
  observers_.push_back(observer);
}
void World::remove_observer(StepObserver* observer) {
  observers_.erase(std::remove(observers_.begin(), observers_.end(), observer), observers_.end());
}

Registration& Registration::operator=(Registration&& other) noexcept {
  if (this != &other) {
    reset();
    world_ = std::exchange(other.world_, nullptr);
    action_ = std::exchange(other.action_, nullptr);
    observer_ = std::exchange(other.observer_, nullptr);
  }
  return *this;
}

void Registration::reset() noexcept {
  if (world_ == nullptr) return;
  if (action_ != nullptr) world_->remove_action(action_);
  if (observer_ != nullptr) world_->remove_observer(observer_);
  world_ = nullptr;
  action_ = nullptr;
  observer_ = nullptr;
}

Registration World::register_action(Action* action) {
  add_action(action);
  return Registration(this, action, nullptr);
}

Registration World::register_observer(StepObserver* observer) {
  add_observer(observer);
  return Registration(this, nullptr, observer);
}

void World::step(double frame_dt_s) {
  if (!(frame_dt_s >= 0.0) || !std::isfinite(frame_dt_s)) {
    throw std::invalid_argument("World::step: frame_dt_s must be non-negative and finite");
  }
  // One substep of slack: Bullet silently drops time when frame_dt > max_substeps * fixed_dt.
  const int max_substeps = static_cast<int>(std::ceil(frame_dt_s / params_.fixed_dt_s)) + 1;
  const int taken = world_->stepSimulation(frame_dt_s, max_substeps, params_.fixed_dt_s);
  if (taken > max_substeps) {
    throw std::logic_error("World::step: Bullet clamped the substeps; simulated time was dropped");
  }
}

void World::step_substeps(std::int64_t n) {
  // stepSimulation(h, 1, h) takes exactly one internal step (the accumulator gains h and loses h).
  for (std::int64_t i = 0; i < n; ++i) {
    world_->stepSimulation(params_.fixed_dt_s, 1, params_.fixed_dt_s);
  }
}

void World::pre_tick_trampoline(btDynamicsWorld* w, double /*dt*/) {
  static_cast<World*>(w->getWorldUserInfo())->pre_tick();
}
void World::post_tick_trampoline(btDynamicsWorld* w, double /*dt*/) {
  static_cast<World*>(w->getWorldUserInfo())->post_tick();
}

void World::pre_tick() {
  // Bullet applies gravity once per stepSimulation call and clears forces only at its end, so with
  // several substeps per call the forces would pile up. Start each substep from zero instead.
  world_->clearForces();
  world_->applyGravity();
  const SubstepContext ctx{time_s(), params_.fixed_dt_s, substeps_};
  for (Action* a : actions_) {
    a->apply(ctx);
  }
  // Last: the gyroscopic torque needs every other moment of the substep.
  for (auto& b : bodies_) {
    b->apply_gyroscopic_midpoint(params_.fixed_dt_s);
  }
}

void World::post_tick() {
  ++substeps_;
  const SubstepContext ctx{time_s(), params_.fixed_dt_s, substeps_ - 1};
  for (StepObserver* o : observers_) {
    o->after_substep(ctx);
  }
}

}  // namespace aar
