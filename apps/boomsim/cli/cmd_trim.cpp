// boomsim trim SCENARIO [--set key.path=value]... [--json]: trims the ownship at the scenario's
// flight condition and prints it (boomsim/trim_modes.hpp computes it). The scenario is read and
// built as `run` builds it (includes, overrides, every section checked), so a scenario trim accepts
// is one run runs. When the scenario's tanker has a wake, it also trims at the contact position in
// the wake (UARRSI on the scenario's own boom nozzle) and prints both side by side with the
// differences.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "aar/scenario/scenario.hpp"
#include "boomsim/trim_modes.hpp"
#include "command_line.hpp"
#include "commands.hpp"

namespace boomsim {

Command register_trim(CLI::App& app) {
  struct Args {
    std::string scenario;
    std::vector<std::string> set;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  Command c;
  c.sub = app.add_subcommand(
      "trim",
      "Trim the ownship at the scenario's flight condition (and in the tanker's wake at contact)");
  c.sub->add_option("scenario", args->scenario, "Scenario file (YAML)")->required();
  add_set_option(c.sub, &args->set);
  c.sub->add_flag("--json", args->json, "Print the trim as JSON (SI units, radians)");
  c.exits_on_signal = true;
  c.run = [args] {
    const aar::ScenarioSpec spec = aar::load_scenario(args->scenario, args->set);
    const TrimStudy t = study_trim(spec);
    for (const std::string& w : t.warnings) {
      std::fprintf(stderr, "boomsim trim: warning: %s\n", w.c_str());
    }
    if (args->json) {
      std::printf("%s\n", to_json(spec, t).dump(2).c_str());
    } else {
      std::printf("%s", format_trim_study(spec, t).c_str());
    }
    return 0;
  };
  return c;
}

}  // namespace boomsim
