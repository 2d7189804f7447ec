#include "aar/ownship.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "aar/flight_model.hpp"
#include "aar/units.hpp"
#include "aar/world.hpp"

namespace aar {

Ownship::Ownship(const AircraftParams& params, RigidBody* body, EventLog* events)
    : p_(params), body_(body), events_(events) {
  engines_.spool.assign(p_.engine.engines.size(), 0.0);
  last_thrust_.assign(p_.engine.engines.size(), 0.0);
  in_.engines = engines_;
}

namespace {
// Writes every one of the key's 37 words (no zeroing needed): the bits of the body state, the
// airflow, the controls and alpha-dot, in the order Ownship::Key documents.
void write_key(const OwnshipInputs& in, std::uint64_t* k) {
  std::size_t n = 0;
  auto put = [k, &n](const double* d, std::size_t count) {
    std::memcpy(k + n, d, count * sizeof(double));
    n += count;
  };
  put(in.body.p_W_m.data(), 3);
  put(in.body.v_W_mps.data(), 3);
  put(in.body.R_W_OB.data(), 9);
  put(in.body.w_OB_radps.data(), 3);
  const AirState& a = in.airflow.air;
  const double air[4] = {a.temperature_K, a.pressure_Pa, a.density_kgpm3, a.speed_of_sound_mps};
  put(air, 4);
  put(in.airflow.v_W_wind_mps.data(), 3);
  put(in.airflow.v_OB_wake_mps.data(), 3);
  put(in.airflow.w_OB_wake_radps.data(), 3);
  const OwnshipControls& c = in.controls;
  const double u[6] = {c.elevator_rad,   c.aileron_rad, c.rudder_rad,
                       c.stabiliser_rad, c.throttle,    in.alpha_dot_radps};
  put(u, 6);
}
}  // namespace

const OwnshipInputs& Ownship::refresh_inputs() {
  in_.body = body_->state_ref();
  in_.controls = controls_;
  in_.engines.spool = engines_.spool;  // same size: no allocation
  in_.airflow = airflow_;
  in_.alpha_dot_radps = alpha_dot_;
  in_.height_agl_m = -in_.body.p_W_m.z() - ground_altitude_m;
  static_assert(kAeroKeyWords == 37, "write_key writes 37 words");
  write_key(in_, in_key_.data());
  return in_;
}

const AeroState& Ownship::air_now() {
  if (!air_valid_ ||
      !std::equal(in_key_.begin(), in_key_.begin() + kAirKeyWords, air_key_.begin())) {
    air_ = air_data(in_.body, in_.airflow);
    air_key_ = in_key_;
    air_valid_ = true;
  }
  return air_;
}

void Ownship::set_controls(const OwnshipControls& c) {
  controls_ = clamp_controls(c, p_.limits);
}

OwnshipInputs Ownship::inputs() const {
  OwnshipInputs in;
  in.body = body_->state();
  in.controls = controls_;
  in.engines = engines_;
  in.airflow = airflow_;
  in.alpha_dot_radps = alpha_dot_;
  in.height_agl_m = -in.body.p_W_m.z() - ground_altitude_m;
  return in;
}

void Ownship::update_controls(const SubstepContext& ctx) {
  OwnshipControls c = base_controls;
  if (pilot) {
    c = pilot->command(ctx.t_s, ctx.dt_s, body_->state_ref());
  }
  set_controls(schedule.apply(ctx.t_s, c));
}

void Ownship::update_atmosphere() {
  // ISA and wind only: the wake fields are the wake module's, filled after this.
  fill_atmosphere(body_->p_W(), v_W_wind_mps, &airflow_);
}

void Ownship::apply_aero(const SubstepContext& ctx) {
  refresh_inputs();
  const AeroState& air = air_now();
  // alpha-dot by a backward difference over the last substep (the air data include the wake).
  const double alpha = air.alpha_rad;
  alpha_dot_ = have_alpha_prev_ && ctx.dt_s > 0 ? (alpha - alpha_prev_) / ctx.dt_s : 0.0;
  alpha_prev_ = alpha;
  have_alpha_prev_ = true;
  in_.alpha_dot_radps = alpha_dot_;
  std::memcpy(&in_key_[kAeroKeyWords - 1], &alpha_dot_, sizeof(double));
  const Wrench w = aero_loads(p_, in_, air, &last_air_);
  free_air_ = last_air_;
  free_air_key_ = in_key_;
  free_air_valid_ = true;
  body_->apply_wrench_OB(w.F_OB_N, w.M_OB_Nm);
  if (last_air_.in_range != in_range_) {
    in_range_ = last_air_.in_range;
    if (events_) {
      char buf[160];
      std::snprintf(
          buf, sizeof buf,
          "alpha %.2f deg beta %.2f deg; valid alpha [%.1f %.1f] beta [%.1f %.1f] deg",
          units::rad_to_deg(last_air_.alpha_rad), units::rad_to_deg(last_air_.beta_rad),
          units::rad_to_deg(p_.aero.alpha_min_rad), units::rad_to_deg(p_.aero.alpha_max_rad),
          units::rad_to_deg(p_.aero.beta_min_rad), units::rad_to_deg(p_.aero.beta_max_rad));
      events_->add(ctx.t_s, in_range_ ? "aero_range_reentered" : "aero_range_exceeded",
                   in_range_ ? "" : "alpha_beta_outside_model", buf);
    }
  }
}

void Ownship::apply_engines(const SubstepContext& ctx) {
  refresh_inputs();
  const Wrench w = engine_loads(p_, in_, air_now(), &last_thrust_);
  body_->apply_wrench_OB(w.F_OB_N, w.M_OB_Nm);
  // The spool state for the next substep (exact first-order lag over dt).
  advance_spool(p_.engine, controls_.throttle, ctx.dt_s, &engines_);
}

void Ownship::apply_ground_effect() {
  refresh_inputs();
  // The free-air lift the aero action found, if it ran at these very inputs (it did, unless
  // switched off); otherwise worked out here.
  if (!free_air_valid_ || in_key_ != free_air_key_) {
    aero_loads(p_, in_, air_now(), &free_air_);
    free_air_key_ = in_key_;
    free_air_valid_ = true;
  }
  const Wrench w = ground_effect_loads(p_, in_, free_air_, &last_ge_);
  body_->apply_wrench_OB(w.F_OB_N, w.M_OB_Nm);
}

void OwnshipAction::apply(const SubstepContext& ctx) {
  switch (k_) {
    case Kind::kControls:
      o_->update_controls(ctx);
      break;
    case Kind::kAtmosphere:
      o_->update_atmosphere();
      break;
    case Kind::kAero:
      o_->apply_aero(ctx);
      break;
    case Kind::kEngines:
      o_->apply_engines(ctx);
      break;
    case Kind::kGroundEffect:
      o_->apply_ground_effect();
      break;
  }
}

std::string_view OwnshipAction::name() const {
  switch (k_) {
    case Kind::kControls:
      return "controls";
    case Kind::kAtmosphere:
      return "atmosphere";
    case Kind::kAero:
      return "aero";
    case Kind::kEngines:
      return "engines";
    case Kind::kGroundEffect:
      return "ground_effect";
  }
  return "ownship";
}

OwnshipActions::OwnshipActions(Ownship* o)
    : controls(o, OwnshipAction::Kind::kControls),
      atmosphere(o, OwnshipAction::Kind::kAtmosphere),
      aero(o, OwnshipAction::Kind::kAero),
      engines(o, OwnshipAction::Kind::kEngines),
      ground_effect(o, OwnshipAction::Kind::kGroundEffect) {}

std::vector<Action*> OwnshipActions::in_order(Action* wake) {
  std::vector<Action*> v = {&controls, &atmosphere};
  if (wake) {
    v.push_back(wake);
  }
  if (aero_on) {
    v.push_back(&aero);
  }
  if (engines_on) {
    v.push_back(&engines);
  }
  if (ground_effect_on) {
    v.push_back(&ground_effect);
  }
  return v;
}

void OwnshipActions::add_to(World& world, Action* wake) {
  for (Action* a : in_order(wake)) {
    world.add_action(a);
  }
}

}  // namespace aar
