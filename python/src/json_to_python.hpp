#pragma once
// nlohmann JSON as Python objects, the one conversion the module uses for every JSON it hands out
// (summary.json, compare.json, the trim and modes reports).

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace boomsim_py {

/// null -> None, boolean -> bool, integer -> int, number -> float, string -> str, array -> list,
/// object -> dict (in the object's key order). A number that is not finite becomes None and text
/// that is not UTF-8 has its bad bytes replaced, as the JSON files boomsim writes hold them
/// (nlohmann's dump writes null and U+FFFD).
pybind11::object to_python(const nlohmann::ordered_json& j);

}  // namespace boomsim_py
