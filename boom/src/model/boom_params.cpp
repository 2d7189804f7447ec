#include "aar/boom/model/boom_params.hpp"

#include <cmath>
#include <sstream>

namespace aar::boom {
namespace {

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
bool finite_nonneg(double v) {
  return std::isfinite(v) && v >= 0.0;
}
std::optional<ParamsProblem> bad(const char* field, double value, const std::string& expected) {
  return ParamsProblem{field, num(value), expected};
}

}  // namespace

const TuningParameter* tuning_parameter_by_key(std::string_view key) noexcept {
  for (const TuningParameter& t : kTuningParameters) {
    if (t.key == key) return &t;
  }
  return nullptr;
}

const TuningParameter* tuning_parameter_by_name_or_key(std::string_view name) noexcept {
  for (const TuningParameter& t : kTuningParameters) {
    if (t.name == name) return &t;
  }
  return tuning_parameter_by_key(name);
}

std::string ParamsProblem::message() const {
  return field + ": found " + found + ", expected " + expected;
}

std::string validation_error(const BoomParams& p) {
  const std::optional<ParamsProblem> problem = first_problem(p);
  return problem ? problem->message() : "";
}

std::optional<ParamsProblem> tuning_problem(const BoomTuning& t) {
  for (const TuningParameter& k : kTuningParameters) {
    const double v = t.*(k.field);
    if (!(std::isfinite(v) && v >= k.min && v <= k.max)) {
      const std::string name(k.name);
      return bad(name.c_str(), v,
                 k.max == kNoUpperBound ? "a finite number >= " + num(k.min)
                                        : "a number in [" + num(k.min) + ", " + num(k.max) + "]");
    }
  }
  return std::nullopt;
}

std::optional<ParamsProblem> first_problem(const BoomParams& p) {
  if (auto problem = tuning_problem(p.tuning)) return problem;
  const BoomGeometry& g = p.geometry;
  if (!g.p_TB_pivot_m.allFinite()) {
    return ParamsProblem{"geometry.p_TB_pivot_m", "a number that is not finite", "finite numbers"};
  }
  if (!g.p_OB_uarrsi_m.allFinite()) {
    return ParamsProblem{"geometry.p_OB_uarrsi_m", "a number that is not finite", "finite numbers"};
  }
  if (!(std::abs(g.nominal_elevation_rad) < 80.0 * kDeg)) {
    return bad("geometry.nominal_elevation_rad", g.nominal_elevation_rad, "|value| < 80 deg");
  }
  if (!(std::abs(g.nominal_azimuth_rad) < 80.0 * kDeg)) {
    return bad("geometry.nominal_azimuth_rad", g.nominal_azimuth_rad, "|value| < 80 deg");
  }
  if (!(std::abs(g.theta_B_rad) <= 90.0 * kDeg)) {
    return bad("geometry.theta_B_rad", g.theta_B_rad, "|value| <= 90 deg");
  }
  if (!(g.full_length_m > 0.0 && std::isfinite(g.full_length_m))) {
    return bad("geometry.full_length_m", g.full_length_m, "a number > 0");
  }
  if (!(g.telescope_travel_m > 0.0 && g.telescope_travel_m < g.full_length_m)) {
    return bad("geometry.telescope_travel_m", g.telescope_travel_m,
               "a number in (0, full_length_m)");
  }
  if (!(g.nominal_x_m >= 0.0 && g.nominal_x_m <= g.telescope_travel_m)) {
    return bad("geometry.nominal_x_m", g.nominal_x_m, "a number in [0, telescope_travel_m]");
  }
  const BoomEnvelope& e = p.envelope;
  if (!(e.elevation_min_rad < e.elevation_max_rad)) {
    return bad("envelope.elevation_min_rad", e.elevation_min_rad, "< elevation_max_rad");
  }
  const double el0 = g.nominal_elevation_rad;
  if (!(el0 > e.elevation_min_rad && el0 < e.elevation_max_rad)) {
    return bad("geometry.nominal_elevation_rad", el0, "inside the elevation envelope");
  }
  if (!(e.azimuth_max_rad > std::abs(g.nominal_azimuth_rad) && e.azimuth_max_rad < kPi / 2)) {
    return bad("envelope.azimuth_max_rad", e.azimuth_max_rad,
               "a number in (|nominal azimuth|, 90 deg)");
  }
  // The telescope's reach is [L_full - travel, L_full]: a limit outside it never fires.
  const double L0 = g.full_length_m - g.nominal_x_m;
  const double L_short = g.full_length_m - g.telescope_travel_m;
  if (!(e.length_min_m >= L_short - kLengthTolerance_m && e.length_min_m < L0)) {
    return bad("envelope.length_min_m", e.length_min_m,
               "a number in [" + num(L_short) + ", " + num(L0) +
                   ") m (from the fully retracted boom's length to the nominal length)");
  }
  if (!(e.length_max_m > L0 && e.length_max_m <= g.full_length_m + kLengthTolerance_m)) {
    return bad("envelope.length_max_m", e.length_max_m,
               "a number in (" + num(L0) + ", " + num(g.full_length_m) +
                   "] m (from the nominal length to the fully extended boom's length)");
  }
  const LatchParams& l = p.latch;
  if (!(l.capture_radius_m > 0.0 && l.capture_radius_m <= kMaxCaptureRadius_m)) {
    return bad("latch.capture_radius_m", l.capture_radius_m,
               ("a number in (0, " + num(kMaxCaptureRadius_m) + "] m"));
  }
  if (!(l.capture_hysteresis_m >= 0.0 && l.capture_hysteresis_m <= kMaxCaptureHysteresis_m)) {
    return bad("latch.capture_hysteresis_m", l.capture_hysteresis_m,
               ("a number in [0, " + num(kMaxCaptureHysteresis_m) + "] m"));
  }
  if (!(l.max_closure_rate_mps > 0.0 && l.max_closure_rate_mps <= kMaxCaptureSpeed_mps)) {
    return bad("latch.max_closure_rate_mps", l.max_closure_rate_mps,
               ("a number in (0, " + num(kMaxCaptureSpeed_mps) + "] m/s"));
  }
  if (!(l.nozzle_load_limit_N > 0.0 && std::isfinite(l.nozzle_load_limit_N))) {
    return bad("latch.nozzle_load_limit_N", l.nozzle_load_limit_N, "a finite number > 0");
  }
  if (!finite_nonneg(l.rearm_delay_s)) {
    return bad("latch.rearm_delay_s", l.rearm_delay_s, "a number >= 0");
  }
  if (!finite_nonneg(l.latch_time_s)) {
    return bad("latch.latch_time_s", l.latch_time_s, "a number >= 0");
  }
  const BoomOptions& o = p.options;
  if (!(o.constant_length_m > 0.0 && std::isfinite(o.constant_length_m))) {
    return bad("options.constant_length_m", o.constant_length_m, "a finite number > 0");
  }
  if (o.length_model == LengthModel::kConstant &&
      !(o.constant_length_m >= L_short - kLengthTolerance_m &&
        o.constant_length_m <= g.full_length_m + kLengthTolerance_m)) {
    return bad("options.constant_length_m", o.constant_length_m,
               "a number in [" + num(L_short) + ", " + num(g.full_length_m) +
                   "] m (the boom's reach) with d_b constant");
  }
  if (o.length_model == LengthModel::kConstant && o.tip_force_model == TipForceModel::kExact) {
    // J^-T tau is the massless boom's own mapping: its lever arms are the current length's.
    return ParamsProblem{"options.tip_force_model", "exact with a constant d_b",
                         "paper tip forces with a constant d_b, or exact ones with the current "
                         "length (the exact mapping J^-T tau uses L = L_full - x)"};
  }
  return std::nullopt;
}

}  // namespace aar::boom
