#pragma once
/// @file wake_table.hpp
/// A wake table: the air's induced velocity (u, v, w) [m/s] on a rectilinear grid in tanker body
/// axes TB (x forward, y right, z down, origin at the tanker CG), with the parameters that made
/// it. Read strictly from, and written to, the documented text format of docs/wake.md:
///
///   boomsim-wake-table 1
///   # comment lines (anywhere)
///   param <key> <value ...>          provenance, any number, kept verbatim
///   axis x_m <n> <x_0> ... <x_n-1>    strictly increasing, n >= 2
///   axis y_m <n> ...
///   axis z_m <n> ...
///   data u_mps v_mps w_mps <nx*ny*nz>
///   <u> <v> <w>                       one line per node; z fastest, then y, then x
///   end
///
/// Any table in this format (measured, CFD) can replace the generated one.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "aar/core/frames.hpp"

namespace aar {

/// What a wake table may hold, checked on reading (and by WakeField): beyond these no table is
/// real, and within them nothing overflows, divides by a denormal or exhausts memory.
inline constexpr double kMaxWakeCoordinate_m = 1e6;     ///< |axis value| [m]
inline constexpr double kMinWakeStep_m = 1e-3;          ///< spacing of neighbouring axis values [m]
inline constexpr std::size_t kMaxWakeNodes = 20000000;  ///< nx * ny * nz (480 MB of velocities)

struct WakeTable {
  std::vector<double> x_m, y_m, z_m;  ///< grid axes [m], TB, each strictly increasing, size >= 2
  /// Induced air velocity [m/s], TB components, at node (ix, iy, iz) = index(ix, iy, iz).
  std::vector<Vec3> v_TB_mps;
  /// Provenance (key, value) pairs in file order, e.g. ("mass_kg", "190000").
  std::vector<std::pair<std::string, std::string>> params;

  std::size_t index(std::size_t ix, std::size_t iy, std::size_t iz) const {
    return (ix * y_m.size() + iy) * z_m.size() + iz;
  }
  std::size_t node_count() const { return x_m.size() * y_m.size() * z_m.size(); }
  /// A provenance value, if present.
  std::optional<std::string> param(const std::string& key) const;
  /// A provenance value as a number, if present and numeric.
  std::optional<double> param_number(const std::string& key) const;
};

/// Reads a table file (a regular file of at most kMaxWakeTableFileBytes, input_file.hpp). Throws
/// InputError naming the file and line, what was found and what was expected (bad header, an axis
/// not strictly increasing by at least kMinWakeStep_m, too short or beyond kMaxWakeCoordinate_m,
/// more than kMaxWakeNodes nodes, a count that does not match the data, a missing or non-finite
/// value). Counts are checked against the data before anything is allocated for it.
WakeTable read_wake_table(const std::string& path);
/// read_wake_table through AssetCache::process() (aar/assets/asset_cache.hpp): while the cache is
/// enabled, a file is read once per process and the table shared by every run that uses it.
std::shared_ptr<const WakeTable> shared_wake_table(const std::string& path);
/// Parses table text; `name` is used in error messages.
WakeTable parse_wake_table(const std::string& text, const std::string& name);
/// The table as text (values with 7 significant digits, axes exactly as stored: shortest form that
/// reads back to the same double).
std::string format_wake_table(const WakeTable& table);
/// Writes format_wake_table to `path` (via a temporary file renamed into place).
void write_wake_table(const WakeTable& table, const std::string& path);

}  // namespace aar
