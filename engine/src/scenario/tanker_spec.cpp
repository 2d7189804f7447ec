#include "aar/scenario/tanker_spec.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "aar/aircraft/airspeed_input.hpp"
#include "aar/assets/mesh_asset.hpp"
#include "aar/core/units.hpp"

namespace aar {
namespace {

const std::vector<std::string> kTankerKeys = {
    "path",          "speed_kcas",   "speed_ktas",        "altitude_ft",
    "heading_deg",   "bank_deg",     "straight_length_m", "leg_time_s",
    "start_north_m", "start_east_m", "mass_kg",           "wake",
    "mesh"};

}  // namespace

TankerSpec read_tanker_spec(const YamlMap& m) {
  TankerSpec s;
  const std::string kind = m.choice("path", {"straight", "turn", "racetrack"});
  s.path.kind = kind == "straight" ? TankerPathKind::kStraight
                : kind == "turn"   ? TankerPathKind::kTurn
                                   : TankerPathKind::kRacetrack;

  s.altitude_m = units::ft_to_m(m.number("altitude_ft", Range::closed(0.0, 50000.0)));
  const AirState air = isa(s.altitude_m);
  const Airspeed speed = read_airspeed(m, air, 500.0, 500.0);
  s.speed_cas_mps = speed.cas_mps;
  s.path.speed_mps = speed.tas_mps;
  s.path.heading_rad = units::deg_to_rad(m.number_or("heading_deg", 0.0, Range::closed(-360, 360)));
  s.path.p_W_start_m =
      // W z is minus the geometric altitude (as for the ownship); altitude_ft is pressure altitude.
      Vec3(m.number_or("start_north_m", 0.0), m.number_or("start_east_m", 0.0),
           -geometric_from_geopotential(s.altitude_m));

  const bool turning = s.path.kind != TankerPathKind::kStraight;
  if (turning) {
    const double bank_deg = m.number("bank_deg", Range::closed(-60.0, 60.0));
    if (bank_deg == 0.0) {
      throw m.error("bank_deg", "0", "a non-zero bank for path '" + kind + "' (> 0 turns right)");
    }
    s.path.bank_rad = units::deg_to_rad(bank_deg);
  } else if (m.has("bank_deg")) {
    throw m.error("bank_deg", "a bank for path 'straight'",
                  "no bank_deg (only for turn or racetrack)");
  }
  for (const char* k : {"straight_length_m", "leg_time_s"}) {
    if (s.path.kind != TankerPathKind::kRacetrack && m.has(k)) {
      throw m.error(k, "a racetrack key for path '" + kind + "'",
                    "no " + std::string(k) + " (only for racetrack)");
    }
  }
  if (s.path.kind == TankerPathKind::kRacetrack) {
    const bool has_len = m.has("straight_length_m"), has_time = m.has("leg_time_s");
    if (has_len == has_time) {
      throw m.error_here(has_len ? "both straight_length_m and leg_time_s are given, expected one"
                                 : "a racetrack needs straight_length_m or leg_time_s");
    }
    s.path.straight_length_m =
        has_len ? m.number("straight_length_m", Range::non_negative())
                : m.number("leg_time_s", Range::non_negative()) * s.path.speed_mps;
  }
  s.mass_kg = m.number("mass_kg", Range::open_closed(0.0, 1.0e6));

  if (auto w = m.optional_map("wake")) {
    TankerWakeSpec ws;
    ws.table_path = w->existing_file("table");
    ws.fade_distance_m =
        w->number_or("fade_distance_m", ws.fade_distance_m, Range::open_closed(0.0, 10000.0));
    w->finish({"table", "fade_distance_m"});
    s.wake = ws;
  }
  if (m.has("mesh")) {
    s.mesh = std::make_shared<const MeshAsset>(
        load_mesh_at_key(m, "mesh", "cg", tanker_required_nodes()));
    s.mesh_path = s.mesh->file;
  }
  m.finish(kTankerKeys);
  validate_tanker_path(s.path);  // cannot fail after the checks above; a programmer-error guard
  return s;
}

WakeField load_tanker_wake(const TankerSpec& spec) {
  return WakeField(shared_wake_table(spec.wake.value().table_path), spec.wake->fade_distance_m);
}

std::vector<std::string> wake_table_mismatches(const TankerSpec& spec, const WakeTable& table,
                                               double tolerance) {
  std::vector<std::string> out;
  const struct {
    const char* key;
    double scenario;
    const char* what;
  } checks[] = {{"mass_kg", spec.mass_kg, "tanker mass [kg]"},
                {"speed_tas_mps", spec.path.speed_mps, "true airspeed [m/s]"},
                {"altitude_m", spec.altitude_m, "altitude [m]"}};
  for (const auto& c : checks) {
    const auto v = table.param_number(c.key);
    if (v && std::abs(*v - c.scenario) > tolerance * std::max(std::abs(c.scenario), 1.0)) {
      out.push_back(std::string("the wake table was made for a ") + c.what + " of " +
                    std::to_string(*v) + ", the scenario's tanker has " +
                    std::to_string(c.scenario));
    }
  }
  return out;
}

}  // namespace aar
