#pragma once
/// @file step_inputs.hpp
/// What the models of one substep read: filled once at the substep's start, in one place
/// (Simulation's substep action, before any model runs), and passed on by reference. The ownship's
/// models get it as arguments (Ownship::step); the boom plugin reads it through PluginContext.

#include "aar/dynamics/rigid_body.hpp"
#include "aar/tanker/tanker_state.hpp"

namespace aar {

struct StepInputs {
  double t_s = 0.0;        ///< the substep's start [s]
  double dt_s = 0.0;       ///< its length [s]
  RigidBodyState ownship;  ///< the ownship's state at t_s
  TankerState tanker;      ///< the tanker's state at t_s (its defaults without a tanker)
};

}  // namespace aar
