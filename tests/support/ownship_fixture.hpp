#pragma once
// A trimmed ownship flying in a World with its actions registered in the documented order: the
// shared fixture of the ownship tests.

#include <memory>

#include "aar/aircraft/ownship.hpp"
#include "aar/aircraft/trim.hpp"
#include "aar/dynamics/world.hpp"
#include "aar/scenario/flight_condition.hpp"
#include "support/test_support.hpp"

namespace aar::test {

inline AircraftParams e7a() {
  return load_aircraft(source_path("assets/aircraft/e7a.yaml").string());
}

/// FL250, 280 KCAS, 65 t, heading north, no wind: the default of docs/references.md §6.
inline TrimSpec default_condition() {
  TrimSpec s;
  s.altitude_m = units::flight_level_to_m(250);
  s.cas_mps = units::kt_to_mps(280);
  s.mass_kg = 65000;
  return s;
}

struct SimOwnship {
  AircraftParams params;
  TrimResult trim;
  World world;
  RigidBody* body = nullptr;
  EventLog events;
  std::unique_ptr<Ownship> own;
  std::unique_ptr<OwnshipAction> action;

  SimOwnship(const AircraftParams& p, const TrimSpec& spec, double rate_hz = 240.0)
      : params(with_mass(p, spec.mass_kg)),
        trim(aar::trim(p, spec)),
        world(WorldParams{1.0 / rate_hz, spec.gravity_mps2}) {
    body = &world.add_body(std::make_unique<RigidBody>(params.mass, trim.body));
    own = std::make_unique<Ownship>(params, body, &events);
    own->base_controls = trim.controls;
    own->engines() = trim.engines;
    own->v_W_wind_mps = spec.v_W_wind_mps;
    own->ground_altitude_m = spec.ground_altitude_m;
    action = std::make_unique<OwnshipAction>(own.get(), &wake);
    world.add_action(action.get());
  }
  /// The induced air the ownship flies through (a test's stand-in wake writes it).
  InducedAir wake;
  /// Air-relative speed now [m/s].
  double tas() const { return (body->v_W() - own->v_W_wind_mps).norm(); }
};

}  // namespace aar::test
