// boomsim modes SCENARIO [--set key.path=value]... [--json] [--sensitivity]: linearises the ownship
// and prints its named modes (boomsim/trim_modes.hpp computes them): latched to the boom at the
// contact point when the scenario starts latched (boomsim/latched_modes.hpp), else at its free-air
// trim. The scenario is read and built as `run` builds it (includes, overrides, every section
// checked).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "aar/scenario/scenario.hpp"
#include "boomsim/trim_modes.hpp"
#include "command_line.hpp"
#include "commands.hpp"

namespace boomsim {

Command register_modes(CLI::App& app) {
  struct Args {
    std::string scenario;
    std::vector<std::string> set;
    bool json = false;
    bool sensitivity = false;
  };
  auto args = std::make_shared<Args>();
  Command c;
  c.sub = app.add_subcommand("modes",
                             "Linearise the ownship and print its modes: latched to the boom when "
                             "the scenario starts latched, else at its free-air trim");
  c.sub->add_option("scenario", args->scenario, "Scenario file (YAML)")->required();
  add_set_option(c.sub, &args->set);
  c.sub->add_flag("--json", args->json, "Print the modes as JSON (SI units, radians)");
  c.sub->add_flag("--sensitivity", args->sensitivity,
                  "Also each latched mode's d ln(wn)/d ln(p) and (d zeta/zeta)/(dp/p) for the "
                  "boom's nine tuning parameters (a scenario that starts latched; e.g. --set "
                  "boom.initial_state=latched)");
  c.exits_on_signal = true;
  c.run = [args] {
    const aar::ScenarioSpec spec = aar::load_scenario(args->scenario, args->set);
    const ModesStudy m = study_modes(spec, args->sensitivity);
    if (args->json) {
      std::printf("%s\n", to_json(spec, m).dump(2).c_str());
    } else {
      std::printf("%s", format_modes_study(spec, m).c_str());
    }
    return 0;
  };
  return c;
}

}  // namespace boomsim
