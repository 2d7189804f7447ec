#include "aar/world.hpp"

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
#include <vector>

#include "aar/bullet_conversions.hpp"
#include "aar/mlcp_solver.hpp"

namespace aar {
namespace {

// Bullet's broadphase pairs two proxies only if each one's group meets the other's mask (or a
// custom overlap filter says so). A body added with collides = false has mask 0: it can never be
// in a pair, so its AABB, its predicted transform and the pair search are never used. Bullet
// still computes them every substep (updateAabbs alone cost 3.5 k instructions per substep with
// the constraint boom's bodies). This world skips that work for such bodies and does everything
// else exactly as btDiscreteDynamicsWorld; bodies that can collide take Bullet's own path.
class LeanDynamicsWorld final : public btDiscreteDynamicsWorld {
 public:
  using btDiscreteDynamicsWorld::btDiscreteDynamicsWorld;

  void updateAabbs() override {
    const bool filtered = has_filter_callback();
    for (int i = 0; i < m_collisionObjects.size(); ++i) {
      btCollisionObject* o = m_collisionObjects[i];
      if ((m_forceUpdateAllAabbs || o->isActive()) && (filtered || !skippable(o))) {
        updateSingleAabb(o);
      }
    }
  }

  void performDiscreteCollisionDetection() override {
    // With fewer than two objects that may pair and no pair left over, the pair search and the
    // dispatch can find nothing.
    if (!has_filter_callback() &&
        getBroadphase()->getOverlappingPairCache()->getNumOverlappingPairs() == 0) {
      int may_pair = 0;
      for (int i = 0; i < m_collisionObjects.size() && may_pair < 2; ++i) {
        may_pair += never_pairs(m_collisionObjects[i]) ? 0 : 1;
      }
      if (may_pair < 2) {
        updateAabbs();
        return;
      }
    }
    btDiscreteDynamicsWorld::performDiscreteCollisionDetection();
  }

 protected:
  void predictUnconstraintMotion(btScalar dt) override {
    // Bullet predicts the transform into the interpolation transform only for the AABB of
    // continuous collision detection; integrateTransforms overwrites it (proceedToTransform) for
    // every active dynamic body. Damping is applied as Bullet does.
    const bool filtered = has_filter_callback();
    for (int i = 0; i < m_nonStaticRigidBodies.size(); ++i) {
      btRigidBody* body = m_nonStaticRigidBodies[i];
      if (!body->isStaticOrKinematicObject()) {
        // Bullet's damping multiplies the velocities by pow(1 - d, dt) (two pow calls, 0.2 k
        // instructions a substep), which is exactly 1 for d = 0; its extra "additional damping"
        // has no getter, so only a body built by aar::RigidBody (which never sets it) skips.
        if (!(body->getLinearDamping() == 0.0 && body->getAngularDamping() == 0.0 &&
              built_undamped(body))) {
          body->applyDamping(dt);
        }
        if (filtered || !skippable(body)) {
          body->predictIntegratedTransform(dt, body->getInterpolationWorldTransform());
        }
      }
    }
  }

  // A body of an aar::RigidBody (its construction info leaves m_additionalDamping false).
 public:
  void mark_built_undamped(const btRigidBody* b) { built_undamped_.push_back(b); }

 protected:
  void createPredictiveContacts(btScalar dt) override {
    // Bullet predicts every body's motion here and uses it only for a body with a CCD motion
    // threshold (0 by default): the others only get their hit fraction reset.
    releasePredictiveContacts();
    for (int i = 0; i < m_nonStaticRigidBodies.size(); ++i) {
      btRigidBody* body = m_nonStaticRigidBodies[i];
      if (getDispatchInfo().m_useContinuous && body->getCcdSquareMotionThreshold() != 0) {
        createPredictiveContactsInternal(&body, 1, dt);
      } else {
        body->setHitFraction(1);
      }
    }
  }

 private:
  bool built_undamped(const btRigidBody* b) const {
    return std::find(built_undamped_.begin(), built_undamped_.end(), b) != built_undamped_.end();
  }
  std::vector<const btRigidBody*> built_undamped_;

  bool has_filter_callback() {
    return getBroadphase()->getOverlappingPairCache()->getOverlapFilterCallback() != nullptr;
  }
  static bool never_pairs(const btCollisionObject* o) {
    const btBroadphaseProxy* h = o->getBroadphaseHandle();
    return h != nullptr && h->m_collisionFilterMask == 0;
  }
  // A body whose AABB and predicted transform no one reads. Bullet's AABB update would also take
  // a body out of the simulation (DISABLE_SIMULATION) when its AABB overflows (an absurd or
  // non-finite state), but never one with DISABLE_DEACTIVATION (setActivationState keeps that
  // state), which is what aar::RigidBody sets: any other body keeps Bullet's path.
  static bool skippable(const btCollisionObject* o) {
    return never_pairs(o) && o->getActivationState() == DISABLE_DEACTIVATION &&
           btRigidBody::upcast(o) != nullptr;
  }
};

}  // namespace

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
      mlcp_inner_ = std::make_unique<DantzigMlcp>();
      solver_ = std::make_unique<MlcpSolver>(mlcp_inner_.get());
      world_ = std::make_unique<LeanDynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                                   solver_.get(), collision_config_.get());
      break;
    case SolverKind::kMlcpDantzigStock:
      mlcp_inner_ = std::make_unique<btDantzigSolver>();
      solver_ = std::make_unique<btMLCPSolver>(mlcp_inner_.get());
      world_ = std::make_unique<LeanDynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                                   solver_.get(), collision_config_.get());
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
  if (auto* lean = dynamic_cast<LeanDynamicsWorld*>(world_.get())) {
    lean->mark_built_undamped(&body->bullet());
  }
  bodies_.push_back(std::move(body));
  return *bodies_.back();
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
