#pragma once
// The JSON forms of what `boomsim trim` and `boomsim modes` print (their --json), for scripts.
// SI units and radians, every key named with its unit (docs/outputs.md, "trim --json and modes
// --json").

#include <nlohmann/json.hpp>
#include <vector>

#include "aar/aircraft/linear_model.hpp"
#include "aar/aircraft/trim.hpp"
#include "aar/core/frames.hpp"
#include "aar/wake/wake_trim.hpp"
#include "boomsim/latched_modes.hpp"

namespace boomsim {

nlohmann::ordered_json vec3_json(const aar::Vec3& v);
nlohmann::ordered_json trim_json(const aar::TrimResult& t);
/// The contact trim's extras (nozzle and CG positions, the wake at the CG) and the trim itself.
nlohmann::ordered_json contact_trim_json(const aar::WakeTrimComparison& c);
nlohmann::ordered_json modes_json(const std::vector<aar::Mode>& modes);
/// The latched system's keys: boom model, states, trim, linearisation point, boom axes, the modes
/// (each with its shares, dominant motions and, when computed, its sensitivities) and the notes.
nlohmann::ordered_json latched_modes_json(const LatchedModes& r);

}  // namespace boomsim
