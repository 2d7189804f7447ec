#pragma once
/// @file body_state_reader.hpp
/// For a World without a Simulation (tests, benchmarks, a host program): an Action that reads a
/// body's state at the start of every substep into `state`, for the models registered after it,
/// as the Simulation's StepInputs does for a scenario.

#include <string_view>

#include "aar/dynamics/action.hpp"
#include "aar/dynamics/rigid_body.hpp"

namespace aar {

class BodyStateReader final : public Action {
 public:
  explicit BodyStateReader(const RigidBody* body) : body_(body), state(body->state()) {}
  void apply(const SubstepContext& ctx) override {
    (void)ctx;
    state = body_->state();
  }
  std::string_view name() const override { return "body_state"; }

 private:
  const RigidBody* body_;

 public:
  RigidBodyState state;  ///< the body's state at the start of the current substep
};

}  // namespace aar
