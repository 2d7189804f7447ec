// boomsim trim SCENARIO [--set key.path=value]... [--json]: trims the ownship at the scenario's
// flight condition and prints it. The scenario is read and built as `run` builds it (includes,
// overrides, every section checked), so a scenario trim accepts is one run runs. When the
// scenario's tanker has a wake, it also trims at the contact position in the wake (UARRSI on the
// scenario's own boom nozzle: the boom plugin's pivot, elevation and length, else the reference
// sheet's nominal boom) and prints both side by side with the differences.
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aar/aircraft/atmosphere.hpp"
#include "aar/aircraft/trim.hpp"
#include "aar/core/units.hpp"
#include "aar/scenario/scenario.hpp"
#include "aar/scenario/tanker_spec.hpp"
#include "aar/sim/simulation.hpp"
#include "aar/wake/wake_trim.hpp"
#include "command_line.hpp"
#include "commands.hpp"
#include "report_json.hpp"

namespace boomsim {
namespace {

// Why the contact trim may not describe the scenario's tanker: it assumes formation flight, the
// tanker on the ownship's track and speed, straight and level.
std::vector<std::string> formation_warnings(const aar::FlightCondition& fc,
                                            const aar::TankerSpec& tanker) {
  std::vector<std::string> w;
  const double tas_own = aar::cas_to_tas(fc.cas_mps, aar::isa(fc.altitude_m));
  if (std::abs(tanker.path.speed_mps - tas_own) > 0.01 * tas_own ||
      std::abs(std::remainder(tanker.path.heading_rad - fc.heading_rad, 2.0 * aar::units::kPi)) >
          1e-6 ||
      tanker.path.kind != aar::TankerPathKind::kStraight) {
    char buf[512];
    std::snprintf(
        buf, sizeof buf,
        "the contact trim is for formation flight, straight and level on the ownship's "
        "track (%.1f deg) at its TAS (%.2f m/s); the scenario's tanker starts on %.1f deg "
        "at %.2f m/s%s",
        aar::units::rad_to_deg(fc.heading_rad), tas_own,
        aar::units::rad_to_deg(tanker.path.heading_rad), tanker.path.speed_mps,
        tanker.path.kind == aar::TankerPathKind::kStraight ? "" : " and turns");
    w.emplace_back(buf);
  }
  return w;
}

}  // namespace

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
    const aar::Simulation sim(spec);  // refuses what run refuses
    nlohmann::ordered_json j;
    j["scenario"] = spec.name;
    j["source_file"] = spec.source_file;
    if (!spec.ownship) {
      const std::string note = "a lone rigid body (rigid_body:), no aircraft to trim";
      if (args->json) {
        j["note"] = note;
        j["free_air"] = nullptr;
        std::printf("%s\n", j.dump(2).c_str());
      } else {
        std::printf("%s: %s\n", spec.name.c_str(), note.c_str());
      }
      return 0;
    }
    const aar::FlightCondition& fc = *spec.ownship;
    const aar::AircraftParams p = aar::load_aircraft(fc.aircraft_path);
    const aar::TrimSpec ts = fc.trim_spec();
    j["aircraft"] = p.name;
    const bool in_wake = spec.tanker && spec.tanker->wake && spec.forces.wake;
    const std::optional<aar::Vec3> contact_TB = sim.contact_point_TB();
    if (in_wake && !contact_TB) {
      std::fprintf(stderr,
                   "boomsim trim: warning: %s has a tanker wake but no boom: section, hence no "
                   "contact point: the trim is in free air only\n",
                   args->scenario.c_str());
    }
    if (!in_wake || !contact_TB) {
      const aar::TrimResult t = aar::trim(p, ts);
      if (args->json) {
        j["free_air"] = trim_json(t);
        j["at_contact"] = nullptr;
        std::printf("%s\n", j.dump(2).c_str());
      } else {
        std::printf("%s at %s\n%s", p.name.c_str(), args->scenario.c_str(),
                    aar::format_trim(t).c_str());
      }
      return 0;
    }
    const auto field = std::make_shared<const aar::WakeField>(aar::load_tanker_wake(*spec.tanker));
    std::vector<std::string> warnings = formation_warnings(fc, *spec.tanker);
    for (const std::string& m : aar::wake_table_mismatches(*spec.tanker, field->table())) {
      warnings.push_back(m);
    }
    for (const std::string& w : warnings) {
      std::fprintf(stderr, "boomsim trim: warning: %s\n", w.c_str());
    }
    const aar::WakeTrimComparison cmp =
        aar::trim_free_air_and_at_contact(p, ts, field, *contact_TB);
    if (args->json) {
      j["free_air"] = trim_json(cmp.free_air);
      j["at_contact"] = contact_trim_json(cmp);
      j["warnings"] = warnings;
      std::printf("%s\n", j.dump(2).c_str());
    } else {
      std::printf("%s at %s\n%s", p.name.c_str(), args->scenario.c_str(),
                  aar::format_trim_comparison(cmp).c_str());
    }
    return 0;
  };
  return c;
}

}  // namespace boomsim
