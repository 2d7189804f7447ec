#pragma once
/// @file world.hpp
/// The Bullet world in the W frame (north-east-down, gravity +z) with a fixed internal step and the
/// registry of actions (force contributors) and step observers.

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "aar/dynamics/action.hpp"
#include "aar/dynamics/rigid_body.hpp"

class btDiscreteDynamicsWorld;
class btCollisionConfiguration;
class btCollisionDispatcher;
class btBroadphaseInterface;
class btConstraintSolver;
class btMLCPSolverInterface;
class btDynamicsWorld;

namespace aar {

/// A collision configuration with small pools: a handful of bodies need few manifolds, and
/// Bullet's default 4096-entry pools cost about 25 ms of start-up (measured) for nothing. The
/// pools grow on demand.
std::unique_ptr<btCollisionConfiguration> small_collision_configuration();

/// Which Bullet constraint solver the world uses.
enum class SolverKind {
  kSequentialImpulse,  ///< Bullet's default projected Gauss-Seidel
  kMlcpDantzig,        ///< Bullet's direct MLCP solver with aar::DantzigMlcp: exact for light
                       ///< booms
  kMultiBody,          ///< btMultiBodyDynamicsWorld with btMultiBodyConstraintSolver
  kMlcpDantzigStock,   ///< the same with Bullet's own btDantzigSolver, the reference that
                       ///< DantzigMlcp is checked against
};

struct WorldParams {
  double fixed_dt_s = 1.0 / 240.0;  ///< internal physics step [s], > 0
  double gravity_mps2 = 9.80665;    ///< along +z of W (down); 0 switches gravity off
  SolverKind solver = SolverKind::kSequentialImpulse;
  int solver_iterations = 10;
};

class World;

/// A registration with a World that undoes itself: destroying it (or reset()) removes the action
/// or observer it registered. Move-only; the World must outlive it. For a plugin or model that
/// adds its actions to a World it does not own: it keeps the registrations, not the chores.
class Registration {
 public:
  Registration() = default;
  Registration(Registration&& other) noexcept { *this = std::move(other); }
  Registration& operator=(Registration&& other) noexcept;
  Registration(const Registration&) = delete;
  Registration& operator=(const Registration&) = delete;
  ~Registration() { reset(); }
  /// Removes what was registered (no-op when empty or moved from).
  void reset() noexcept;
  explicit operator bool() const { return world_ != nullptr; }

 private:
  friend class World;
  Registration(World* world, Action* action, StepObserver* observer)
      : world_(world), action_(action), observer_(observer) {}
  World* world_ = nullptr;
  Action* action_ = nullptr;
  StepObserver* observer_ = nullptr;
};

class World {
 public:
  explicit World(const WorldParams& params);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Adds a dynamic rigid body to the world (collision filtered out unless `collides`).
  RigidBody& add_body(std::unique_ptr<RigidBody> body, bool collides = false);

  /// Tells the World that `body`, which its caller added to bullet() itself, was built without
  /// Bullet's additional damping (btRigidBodyConstructionInfo's default): while its damping is
  /// zero, Bullet's damping of it multiplies by exactly 1, and the World skips it, as for its own.
  void note_no_additional_damping(const btRigidBody* body);

  /// Registers a force contributor; actions run in the order they were added. Not owned.
  void add_action(Action* action);
  void remove_action(Action* action);
  /// Registers an observer called after every internal substep. Not owned.
  void add_observer(StepObserver* observer);
  void remove_observer(StepObserver* observer);
  /// add_action / add_observer, undone when the returned Registration goes.
  [[nodiscard]] Registration register_action(Action* action);
  [[nodiscard]] Registration register_observer(StepObserver* observer);

  /// Advances by `frame_dt_s` of simulated time with Bullet's fixed internal step
  /// (stepSimulation(frame_dt, max_substeps, fixed_dt), with enough substeps that no time is ever
  /// dropped; a remainder below one step is carried to the next call).
  void step(double frame_dt_s);
  /// Advances exactly `n` internal substeps.
  void step_substeps(std::int64_t n);

  /// Simulated time [s] = completed substeps * fixed_dt (exact, no accumulated rounding).
  double time_s() const { return static_cast<double>(substeps_) * params_.fixed_dt_s; }
  std::int64_t substeps() const { return substeps_; }
  double fixed_dt_s() const { return params_.fixed_dt_s; }
  const WorldParams& params() const { return params_; }

  btDiscreteDynamicsWorld& bullet() { return *world_; }

 private:
  static void pre_tick_trampoline(btDynamicsWorld* w, double dt);
  static void post_tick_trampoline(btDynamicsWorld* w, double dt);
  void pre_tick();
  void post_tick();

  WorldParams params_;
  std::unique_ptr<btCollisionConfiguration> collision_config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btMLCPSolverInterface> mlcp_inner_;
  std::unique_ptr<btConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  std::vector<std::unique_ptr<RigidBody>> bodies_;
  std::vector<Action*> actions_;
  std::vector<StepObserver*> observers_;
  std::int64_t substeps_ = 0;
};

}  // namespace aar
