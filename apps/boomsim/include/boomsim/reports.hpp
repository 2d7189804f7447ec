#pragma once
/// @file reports.hpp
/// What `boomsim trim --json` and `boomsim modes --json` print, for a loaded scenario (SI units,
/// radians; docs/outputs.md). The text forms and the structs behind both are in
/// boomsim/trim_modes.hpp.

#include <nlohmann/json.hpp>

#include "aar/scenario/scenario.hpp"

namespace boomsim {
/// What `boomsim trim --json` prints, for a loaded scenario.
nlohmann::ordered_json trim_report(const aar::ScenarioSpec& spec);
/// What `boomsim modes --json [--sensitivity]` prints, for a loaded scenario.
nlohmann::ordered_json modes_report(const aar::ScenarioSpec& spec, bool sensitivity);
}  // namespace boomsim
