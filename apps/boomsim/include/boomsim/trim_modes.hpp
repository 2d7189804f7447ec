#pragma once
/// @file trim_modes.hpp
/// What `boomsim trim` and `boomsim modes` compute for a scenario, once, as structs: their JSON
/// (boomsim/reports.hpp) and their text both come from these.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "aar/aircraft/linear_model.hpp"
#include "aar/aircraft/trim.hpp"
#include "aar/scenario/scenario.hpp"
#include "aar/wake/wake_trim.hpp"
#include "boomsim/latched_modes.hpp"

namespace boomsim {

/// The ownship's trim at the scenario's flight condition and, when the tanker has a wake and the
/// scenario a boom (its contact point), at the contact position in the wake.
struct TrimStudy {
  std::string note;      ///< why there is nothing to trim (a lone rigid body), else ""
  std::string aircraft;  ///< the aircraft's name
  std::optional<aar::TrimResult> free_air;            ///< without a contact trim
  std::optional<aar::WakeTrimComparison> at_contact;  ///< free air and in the wake
  std::vector<std::string> warnings;                  ///< what may make it not describe the run
};
/// Builds the scenario as `run` does (refusing what it refuses), then trims.
TrimStudy study_trim(const aar::ScenarioSpec& spec);
nlohmann::ordered_json to_json(const aar::ScenarioSpec& spec, const TrimStudy& t);
std::string format_trim_study(const aar::ScenarioSpec& spec, const TrimStudy& t);

/// The linear modes: of the latched system (boomsim/latched_modes.hpp) when the scenario starts
/// latched or sensitivities are asked for, else at the free-air trim.
struct ModesStudy {
  std::string note;  ///< why there are no modes (a lone rigid body), else ""
  std::string aircraft;
  std::optional<LatchedModes> latched;
  // Free air:
  aar::TrimResult trim;
  aar::LinearModel linear;
  std::vector<aar::Mode> modes;
};
/// Builds the scenario as `run` does, then linearises. With `sensitivity`, a scenario that does not
/// start latched is an aar::InputError (boomsim/latched_modes.hpp).
ModesStudy study_modes(const aar::ScenarioSpec& spec, bool sensitivity);
nlohmann::ordered_json to_json(const aar::ScenarioSpec& spec, const ModesStudy& m);
std::string format_modes_study(const aar::ScenarioSpec& spec, const ModesStudy& m);

}  // namespace boomsim
