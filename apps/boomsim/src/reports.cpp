// boomsim trim and boomsim modes, computed once: the structs of boomsim/trim_modes.hpp, their JSON
// (boomsim/reports.hpp) and their text.
#include <cmath>
#include <cstdio>
#include <memory>

#include "aar/aircraft/atmosphere.hpp"
#include "aar/core/units.hpp"
#include "aar/scenario/tanker_spec.hpp"
#include "aar/sim/simulation.hpp"
#include "boomsim/report_json.hpp"
#include "boomsim/reports.hpp"
#include "boomsim/trim_modes.hpp"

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

nlohmann::ordered_json header(const aar::ScenarioSpec& spec) {
  nlohmann::ordered_json j;
  j["scenario"] = spec.name;
  j["source_file"] = spec.source_file;
  return j;
}

}  // namespace

TrimStudy study_trim(const aar::ScenarioSpec& spec) {
  const aar::Simulation sim(spec);  // refuses what run refuses
  TrimStudy out;
  if (!spec.ownship) {
    out.note = "a lone rigid body (rigid_body:), no aircraft to trim";
    return out;
  }
  const aar::FlightCondition& fc = *spec.ownship;
  const aar::AircraftParams p = aar::load_aircraft(fc.aircraft_path);
  const aar::TrimSpec ts = fc.trim_spec();
  out.aircraft = p.name;
  const bool in_wake = spec.tanker && spec.tanker->wake && spec.forces.wake;
  const std::optional<aar::Vec3> contact_TB = sim.contact_point_TB();
  if (in_wake && !contact_TB) {
    out.warnings.push_back(spec.source_file +
                           " has a tanker wake but no boom: section, hence no contact point: the "
                           "trim is in free air only");
  }
  if (!in_wake || !contact_TB) {
    out.free_air = aar::trim(p, ts);
    return out;
  }
  const auto field = std::make_shared<const aar::WakeField>(aar::load_tanker_wake(*spec.tanker));
  out.warnings = formation_warnings(fc, *spec.tanker);
  for (const std::string& m : aar::wake_table_mismatches(*spec.tanker, field->table())) {
    out.warnings.push_back(m);
  }
  out.at_contact = aar::trim_free_air_and_at_contact(p, ts, field, *contact_TB);
  return out;
}

nlohmann::ordered_json to_json(const aar::ScenarioSpec& spec, const TrimStudy& t) {
  nlohmann::ordered_json j = header(spec);
  if (!t.note.empty()) {
    j["note"] = t.note;
    j["free_air"] = nullptr;
    return j;
  }
  j["aircraft"] = t.aircraft;
  if (t.at_contact) {
    j["free_air"] = trim_json(t.at_contact->free_air);
    j["at_contact"] = contact_trim_json(*t.at_contact);
  } else {
    j["free_air"] = trim_json(*t.free_air);
    j["at_contact"] = nullptr;
  }
  j["warnings"] = t.warnings;
  return j;
}

std::string format_trim_study(const aar::ScenarioSpec& spec, const TrimStudy& t) {
  if (!t.note.empty()) {
    return spec.name + ": " + t.note + "\n";
  }
  return t.aircraft + " at " + spec.source_file + "\n" +
         (t.at_contact ? aar::format_trim_comparison(*t.at_contact)
                       : aar::format_trim(*t.free_air));
}

ModesStudy study_modes(const aar::ScenarioSpec& spec, bool sensitivity) {
  ModesStudy out;
  if (sensitivity || starts_latched(spec)) {
    out.latched = latched_modes(spec, sensitivity);  // builds the Simulation: refuses as run
    out.aircraft = aar::load_aircraft(spec.ownship->aircraft_path).name;
    return out;
  }
  const aar::Simulation sim(spec);  // refuses what run refuses
  if (!spec.ownship) {
    out.note = "a lone rigid body (rigid_body:), no aircraft to linearise";
    return out;
  }
  const aar::AircraftParams p = aar::load_aircraft(spec.ownship->aircraft_path);
  const aar::TrimSpec ts = spec.ownship->trim_spec();
  out.aircraft = p.name;
  out.trim = aar::trim(p, ts);
  out.linear = aar::linearise(aar::flight_model_for(p, ts), out.trim);
  out.modes = aar::modes(out.linear);
  return out;
}

nlohmann::ordered_json to_json(const aar::ScenarioSpec& spec, const ModesStudy& m) {
  nlohmann::ordered_json j = header(spec);
  if (!m.note.empty()) {
    j["note"] = m.note;
    j["modes"] = nlohmann::ordered_json::array();
    return j;
  }
  j["aircraft"] = m.aircraft;
  if (m.latched) {
    j["system"] = "latched";
    j.update(latched_modes_json(*m.latched));
    return j;
  }
  j["system"] = "free_air";
  j["states"] = m.linear.A.rows();
  j["trim"] = trim_json(m.trim);
  j["modes"] = modes_json(m.modes);
  return j;
}

std::string format_modes_study(const aar::ScenarioSpec& spec, const ModesStudy& m) {
  if (!m.note.empty()) {
    return spec.name + ": " + m.note + "\n";
  }
  char buf[1024];
  if (m.latched) {
    std::snprintf(buf, sizeof buf,
                  "%s at %s: linear modes latched to the %s boom at contact (%zu states: u v w, "
                  "p q r, phi theta psi, the CG from the tanker CG in TB, spools)\n",
                  m.aircraft.c_str(), spec.source_file.c_str(), m.latched->boom_model.c_str(),
                  static_cast<std::size_t>(m.latched->linear.A.rows()));
    return buf + format_latched_modes(*m.latched);
  }
  std::snprintf(buf, sizeof buf, "%s at %s: linear modes at trim (%zu states)\n",
                m.aircraft.c_str(), spec.source_file.c_str(),
                static_cast<std::size_t>(m.linear.A.rows()));
  return buf + aar::format_modes(m.modes);
}

nlohmann::ordered_json trim_report(const aar::ScenarioSpec& spec) {
  return to_json(spec, study_trim(spec));
}

nlohmann::ordered_json modes_report(const aar::ScenarioSpec& spec, bool sensitivity) {
  return to_json(spec, study_modes(spec, sensitivity));
}

}  // namespace boomsim
