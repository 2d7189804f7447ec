#pragma once
// Fills a StepInputs at the start of every substep, as the Simulation does for a scenario: the
// ownship body's state, and the tanker path's state at that time (a tanker at rest at the origin
// without a path). Register it before the plugin's actions.
#include <string_view>

#include "aar/dynamics/action.hpp"
#include "aar/dynamics/rigid_body.hpp"
#include "aar/sim/step_inputs.hpp"
#include "aar/tanker/tanker_path.hpp"

namespace aar::test {

class StepInputsFiller final : public Action {
 public:
  StepInputsFiller(const RigidBody* ownship, const TankerPath* path)
      : ownship_(ownship), path_(path) {
    fill(0.0, 0.0);
  }
  void apply(const SubstepContext& ctx) override { fill(ctx.t_s, ctx.dt_s); }
  std::string_view name() const override { return "inputs"; }
  StepInputs inputs;

 private:
  void fill(double t_s, double dt_s) {
    inputs.t_s = t_s;
    inputs.dt_s = dt_s;
    inputs.ownship = ownship_->state();
    if (path_ != nullptr) inputs.tanker = path_->state(t_s);
  }
  const RigidBody* ownship_;
  const TankerPath* path_;
};

}  // namespace aar::test
