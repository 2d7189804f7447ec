// The C API (aar/boom/model/boom.h) over aar::boom::AnalyticalBoom.
#include "aar/boom/model/boom.h"

#include <cmath>
#include <cstring>
#include <iterator>
#include <new>
#include <string>
#include <string_view>

#include "aar/boom/model/analytical_boom.hpp"

struct aar_boom {
  aar::boom::AnalyticalBoom model;
};

namespace {

using aar::boom::Mat3;
using aar::boom::Vec3;

Vec3 v3(const double* a) {
  return {a[0], a[1], a[2]};
}
void put(const Vec3& v, double* a) {
  for (int i = 0; i < 3; ++i) a[i] = v[i];
}
Mat3 m3(const double* a) {
  Mat3 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = a[3 * i + j];
  return m;
}

/// aar_boom_params' nine tuning fields, in the order of kTuningParameters (the paper's).
constexpr double aar_boom_params::*kCTuningFields[] = {
    &aar_boom_params::K_rtheta,  &aar_boom_params::B_rtheta,  &aar_boom_params::K_rpsi,
    &aar_boom_params::B_rpsi,    &aar_boom_params::K_x,       &aar_boom_params::B_x,
    &aar_boom_params::F_rmpinit, &aar_boom_params::M_rmpinit, &aar_boom_params::t_rmp};
static_assert(std::size(kCTuningFields) == aar::boom::kTuningParameters.size());

aar::boom::BoomParams from_c(const aar_boom_params& c) {
  aar::boom::BoomParams p;
  for (std::size_t i = 0; i < std::size(kCTuningFields); ++i) {
    p.tuning.*(aar::boom::kTuningParameters[i].field) = c.*kCTuningFields[i];
  }
  auto& g = p.geometry;
  g.p_TB_pivot_m = v3(c.p_TB_pivot_m);
  g.nominal_elevation_rad = c.nominal_elevation_rad;
  g.nominal_azimuth_rad = c.nominal_azimuth_rad;
  g.full_length_m = c.full_length_m;
  g.telescope_travel_m = c.telescope_travel_m;
  g.nominal_x_m = c.nominal_x_m;
  g.theta_B_rad = c.theta_B_rad;
  g.p_OB_uarrsi_m = v3(c.p_OB_uarrsi_m);
  auto& e = p.envelope;
  e.elevation_min_rad = c.elevation_min_rad;
  e.elevation_max_rad = c.elevation_max_rad;
  e.azimuth_max_rad = c.azimuth_max_rad;
  e.length_min_m = c.length_min_m;
  e.length_max_m = c.length_max_m;
  auto& l = p.latch;
  l.capture_radius_m = c.capture_radius_m;
  l.capture_hysteresis_m = c.capture_hysteresis_m;
  l.max_closure_rate_mps = c.max_closure_rate_mps;
  l.nozzle_load_limit_N = c.nozzle_load_limit_N;
  l.rearm_delay_s = c.rearm_delay_s;
  l.latch_time_s = c.latch_time_s;
  auto& o = p.options;
  o.length_model =
      c.d_b_constant ? aar::boom::LengthModel::kConstant : aar::boom::LengthModel::kCurrent;
  o.constant_length_m = c.d_b_constant_m;
  o.tip_force_model =
      c.tip_forces_exact ? aar::boom::TipForceModel::kExact : aar::boom::TipForceModel::kPaper;
  o.moment_model =
      c.moments_paper ? aar::boom::MomentModel::kPaper : aar::boom::MomentModel::kExact;
  return p;
}

aar_boom_params to_c(const aar::boom::BoomParams& p) {
  aar_boom_params c;
  std::memset(&c, 0, sizeof c);
  for (std::size_t i = 0; i < std::size(kCTuningFields); ++i) {
    c.*kCTuningFields[i] = p.tuning.*(aar::boom::kTuningParameters[i].field);
  }
  const auto& g = p.geometry;
  put(g.p_TB_pivot_m, c.p_TB_pivot_m);
  c.nominal_elevation_rad = g.nominal_elevation_rad;
  c.nominal_azimuth_rad = g.nominal_azimuth_rad;
  c.full_length_m = g.full_length_m;
  c.telescope_travel_m = g.telescope_travel_m;
  c.nominal_x_m = g.nominal_x_m;
  c.theta_B_rad = g.theta_B_rad;
  put(g.p_OB_uarrsi_m, c.p_OB_uarrsi_m);
  const auto& e = p.envelope;
  c.elevation_min_rad = e.elevation_min_rad;
  c.elevation_max_rad = e.elevation_max_rad;
  c.azimuth_max_rad = e.azimuth_max_rad;
  c.length_min_m = e.length_min_m;
  c.length_max_m = e.length_max_m;
  const auto& l = p.latch;
  c.capture_radius_m = l.capture_radius_m;
  c.capture_hysteresis_m = l.capture_hysteresis_m;
  c.max_closure_rate_mps = l.max_closure_rate_mps;
  c.nozzle_load_limit_N = l.nozzle_load_limit_N;
  c.rearm_delay_s = l.rearm_delay_s;
  c.latch_time_s = l.latch_time_s;
  c.d_b_constant_m = p.options.constant_length_m;
  c.d_b_constant = p.options.length_model == aar::boom::LengthModel::kConstant ? 1 : 0;
  c.tip_forces_exact = p.options.tip_force_model == aar::boom::TipForceModel::kExact ? 1 : 0;
  c.moments_paper = p.options.moment_model == aar::boom::MomentModel::kPaper ? 1 : 0;
  return c;
}

aar::boom::TankerKinematics tanker_of(const aar_boom_body_state& s) {
  return {v3(s.p_W_m), v3(s.v_W_mps), m3(s.R_W_B), v3(s.w_B_radps)};
}
aar::boom::OwnshipKinematics ownship_of(const aar_boom_body_state& s) {
  return {v3(s.p_W_m), v3(s.v_W_mps), m3(s.R_W_B), v3(s.w_B_radps)};
}

void put(const Mat3& m, double* a) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a[3 * i + j] = m(i, j);
}

/// Copies `text` into msg (if any), NUL-terminated, truncated to msg_size.
void say(char* msg, size_t msg_size, const std::string& text) {
  if (msg != nullptr && msg_size > 0) {
    const size_t n = text.size() < msg_size - 1 ? text.size() : msg_size - 1;
    std::memcpy(msg, text.data(), n);
    msg[n] = '\0';
  }
}

bool all_finite(const double* a, int n) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(a[i])) return false;
  }
  return true;
}
bool finite(const aar_boom_body_state& s) {
  return all_finite(s.p_W_m, 3) && all_finite(s.v_W_mps, 3) && all_finite(s.R_W_B, 9) &&
         all_finite(s.w_B_radps, 3);
}

void fill(const aar::boom::BoomStep& s, aar_boom_output* o) {
  std::memset(o, 0, sizeof *o);
  const auto& q = s.coordinates;
  o->theta_rad = q.theta_rad;
  o->psi_rad = q.psi_rad;
  o->x_m = q.x_m;
  o->theta_dot_radps = q.theta_dot_radps;
  o->psi_dot_radps = q.psi_dot_radps;
  o->x_dot_mps = q.x_dot_mps;
  const auto& l = s.loads;
  o->elevation_rad = l.coordinates.elevation_rad;
  o->azimuth_rad = l.coordinates.azimuth_rad;
  o->length_m = l.coordinates.length_m;
  o->tau_theta_Nm = l.generalised.tau_theta_Nm;
  o->tau_psi_Nm = l.generalised.tau_psi_Nm;
  o->F_x_N = l.generalised.F_x_N;
  put(l.F_TR_N, o->F_TR_N);
  put(l.F_OR_N, o->F_OR_N);
  put(l.F_OB_N, o->F_OB_N);
  put(l.M_OB_Nm, o->M_OB_Nm);
  o->F_rmp = s.F_rmp;
  o->M_rmp = s.M_rmp;
  put(s.F_OB_applied_N, o->F_OB_applied_N);
  put(s.M_OB_applied_Nm, o->M_OB_applied_Nm);
  o->nozzle_distance_m = s.nozzle_distance_m;
  o->closure_rate_mps = s.closure_rate_mps;
  o->relative_speed_mps = s.relative_speed_mps;
  o->phase = static_cast<int>(s.phase);
  if (s.transition) {
    o->transitioned = 1;
    o->transition_from = static_cast<int>(s.transition->from);
    o->transition_cause = static_cast<int>(s.transition->cause);
  }
}

}  // namespace

extern "C" {

void aar_boom_default_params(aar_boom_params* c) {
  if (c == nullptr) return;
  *c = to_c(aar::boom::BoomParams{});
}

const char* aar_boom_version(int* major, int* minor, int* patch) {
  if (major != nullptr) *major = AAR_BOOM_VERSION_MAJOR;
  if (minor != nullptr) *minor = AAR_BOOM_VERSION_MINOR;
  if (patch != nullptr) *patch = AAR_BOOM_VERSION_PATCH;
  return AAR_BOOM_VERSION_STRING;
}

aar_boom_status aar_boom_create(const aar_boom_params* c, aar_boom** out, char* msg,
                                size_t msg_size) {
  if (out != nullptr) *out = nullptr;
  if (c == nullptr || out == nullptr) {
    say(msg, msg_size, "aar_boom_create: params and out must not be NULL");
    return AAR_BOOM_ERROR_NULL_ARGUMENT;
  }
  const aar::boom::BoomParams p = from_c(*c);
  const std::string err = aar::boom::validation_error(p);
  if (!err.empty()) {
    say(msg, msg_size, "aar_boom_create: " + err);
    return AAR_BOOM_ERROR_BAD_PARAMETER;
  }
  try {
    *out = new aar_boom{aar::boom::AnalyticalBoom(p)};
  } catch (const std::exception& e) {
    say(msg, msg_size, std::string("aar_boom_create: ") + e.what());
    return AAR_BOOM_ERROR_INTERNAL;
  }
  say(msg, msg_size, "");
  return AAR_BOOM_OK;
}

aar_boom_status aar_boom_start_latched(aar_boom* b, double t_s) {
  if (b == nullptr) return AAR_BOOM_ERROR_NULL_ARGUMENT;
  if (!std::isfinite(t_s)) return AAR_BOOM_ERROR_NON_FINITE;
  b->model.start_latched(t_s);
  return AAR_BOOM_OK;
}

aar_boom_status aar_boom_evaluate(const aar_boom* b, double t_s, const aar_boom_body_state* tanker,
                                  const aar_boom_body_state* ownship, aar_boom_output* out) {
  if (b == nullptr || tanker == nullptr || ownship == nullptr || out == nullptr) {
    return AAR_BOOM_ERROR_NULL_ARGUMENT;
  }
  if (!std::isfinite(t_s) || !finite(*tanker) || !finite(*ownship)) {
    return AAR_BOOM_ERROR_NON_FINITE;
  }
  fill(b->model.evaluate(t_s, tanker_of(*tanker), ownship_of(*ownship)), out);
  return AAR_BOOM_OK;
}

aar_boom_status aar_boom_advance_ex(aar_boom* b, double t_s, const aar_boom_body_state* tanker,
                                    const aar_boom_body_state* ownship,
                                    const aar_boom_commands* commands, aar_boom_output* out) {
  if (b == nullptr || tanker == nullptr || ownship == nullptr || out == nullptr) {
    return AAR_BOOM_ERROR_NULL_ARGUMENT;
  }
  // Checked before the state machine runs: a NaN would compare false against every limit and
  // leave a latched boom latched with non-finite loads.
  if (!std::isfinite(t_s) || !finite(*tanker) || !finite(*ownship)) {
    return AAR_BOOM_ERROR_NON_FINITE;
  }
  const bool disconnect = commands != nullptr && commands->disconnect_command != 0;
  const bool strike = commands != nullptr && commands->boom_strike != 0;
  fill(b->model.update(t_s, tanker_of(*tanker), ownship_of(*ownship), disconnect, strike), out);
  return AAR_BOOM_OK;
}

aar_boom_status aar_boom_advance(aar_boom* b, double t_s, const aar_boom_body_state* tanker,
                                 const aar_boom_body_state* ownship, int disconnect_command,
                                 aar_boom_output* out) {
  aar_boom_commands commands;
  commands.disconnect_command = disconnect_command;
  commands.boom_strike = 0;
  return aar_boom_advance_ex(b, t_s, tanker, ownship, &commands, out);
}

aar_boom_status aar_boom_pose_of(const aar_boom* b, const aar_boom_body_state* tanker,
                                 const aar_boom_body_state* ownship, aar_boom_pose* pose) {
  if (b == nullptr || tanker == nullptr || ownship == nullptr || pose == nullptr) {
    return AAR_BOOM_ERROR_NULL_ARGUMENT;
  }
  if (!finite(*tanker) || !finite(*ownship)) return AAR_BOOM_ERROR_NON_FINITE;
  const aar::boom::BoomPose q = b->model.pose(tanker_of(*tanker), ownship_of(*ownship));
  std::memset(pose, 0, sizeof *pose);
  put(q.p_TB_pivot_m, pose->p_TB_pivot_m);
  put(q.R_TB_TR, pose->R_TB_TR);
  put(q.p_TB_nozzle_m, pose->p_TB_nozzle_m);
  put(q.p_TB_contact_m, pose->p_TB_contact_m);
  put(q.p_W_pivot_m, pose->p_W_pivot_m);
  put(q.R_W_TR, pose->R_W_TR);
  put(q.p_W_nozzle_m, pose->p_W_nozzle_m);
  put(q.p_W_contact_m, pose->p_W_contact_m);
  pose->length_m = (q.p_TB_nozzle_m - q.p_TB_pivot_m).norm();
  return AAR_BOOM_OK;
}

aar_boom_status aar_boom_get_param(const aar_boom* b, const char* name, double* value) {
  if (b == nullptr || name == nullptr || value == nullptr) return AAR_BOOM_ERROR_NULL_ARGUMENT;
  const aar::boom::TuningParameter* t = aar::boom::tuning_parameter_by_name_or_key(name);
  if (t == nullptr) return AAR_BOOM_ERROR_UNKNOWN_NAME;
  *value = b->model.params().tuning.*(t->field);
  return AAR_BOOM_OK;
}

aar_boom_status aar_boom_set_param(aar_boom* b, const char* name, double value, char* msg,
                                   size_t msg_size) {
  if (b == nullptr || name == nullptr) {
    say(msg, msg_size, "aar_boom_set_param: boom and name must not be NULL");
    return AAR_BOOM_ERROR_NULL_ARGUMENT;
  }
  const aar::boom::TuningParameter* t = aar::boom::tuning_parameter_by_name_or_key(name);
  if (t == nullptr) {
    say(msg, msg_size,
        std::string("aar_boom_set_param: no tuning parameter '") + name +
            "' (expected K_rtheta, B_rtheta, K_rpsi, B_rpsi, K_x, B_x, F_rmpinit, M_rmpinit or "
            "t_rmp, or their scenario keys)");
    return AAR_BOOM_ERROR_UNKNOWN_NAME;
  }
  aar::boom::BoomParams p = b->model.params();
  p.tuning.*(t->field) = value;
  const std::string err = aar::boom::validation_error(p);
  if (!err.empty()) {
    say(msg, msg_size, "aar_boom_set_param: " + err);
    return AAR_BOOM_ERROR_BAD_PARAMETER;
  }
  try {
    b->model.set_params(p);  // keeps the latch state
  } catch (const std::exception& e) {
    say(msg, msg_size, std::string("aar_boom_set_param: ") + e.what());
    return AAR_BOOM_ERROR_INTERNAL;
  }
  say(msg, msg_size, "");
  return AAR_BOOM_OK;
}

const char* aar_boom_param_name(int i) {
  if (i < 0 || i >= static_cast<int>(aar::boom::kTuningParameters.size())) return nullptr;
  // The names are views of string literals, so .data() is NUL-terminated.
  return aar::boom::kTuningParameters[static_cast<size_t>(i)].name.data();
}

aar_boom_status aar_boom_get_params(const aar_boom* b, aar_boom_params* p) {
  if (b == nullptr || p == nullptr) return AAR_BOOM_ERROR_NULL_ARGUMENT;
  *p = to_c(b->model.params());
  return AAR_BOOM_OK;
}

aar_boom_status aar_boom_save_latch(const aar_boom* b, aar_boom_latch_state* s) {
  if (b == nullptr || s == nullptr) return AAR_BOOM_ERROR_NULL_ARGUMENT;
  const aar::boom::LatchState& l = b->model.latch();
  s->phase = static_cast<int>(l.phase);
  s->t_entered_s = l.t_entered_s;
  s->t_latched_s = l.t_latched_s;
  return AAR_BOOM_OK;
}

aar_boom_status aar_boom_restore_latch(aar_boom* b, const aar_boom_latch_state* s) {
  if (b == nullptr || s == nullptr) return AAR_BOOM_ERROR_NULL_ARGUMENT;
  if (s->phase < AAR_BOOM_FREE || s->phase > AAR_BOOM_DISCONNECT ||
      !std::isfinite(s->t_entered_s) || !std::isfinite(s->t_latched_s)) {
    return AAR_BOOM_ERROR_BAD_PARAMETER;
  }
  aar::boom::LatchState l;
  l.phase = static_cast<aar::boom::LatchPhase>(s->phase);
  l.t_entered_s = s->t_entered_s;
  l.t_latched_s = s->t_latched_s;
  b->model.restore_latch(l);
  return AAR_BOOM_OK;
}

int aar_boom_phase_of(const aar_boom* b) {
  return b == nullptr ? -1 : static_cast<int>(b->model.latch().phase);
}

const char* aar_boom_phase_name(int phase) {
  switch (phase) {
    case AAR_BOOM_FREE:
      return "free";
    case AAR_BOOM_CONTACT:
      return "contact";
    case AAR_BOOM_LATCHED:
      return "latched";
    case AAR_BOOM_DISCONNECT:
      return "disconnect";
    default:
      return "";
  }
}

static_assert(static_cast<int>(aar::boom::LatchPhase::kDisconnect) == AAR_BOOM_DISCONNECT,
              "the C API's phase numbers are LatchPhase's");
static_assert(std::string_view(AAR_BOOM_VERSION_STRING) == AAR_PROJECT_VERSION,
              "boom.h's AAR_BOOM_VERSION_* are the project's version (CMakeLists.txt project())");

static_assert(static_cast<int>(aar::boom::LatchCause::kBoomStrike) == AAR_BOOM_CAUSE_BOOM_STRIKE &&
                  static_cast<int>(aar::boom::LatchCause::kCommand) == AAR_BOOM_CAUSE_COMMAND,
              "the C API's cause numbers are LatchCause's");

const char* aar_boom_cause_name(int cause) {
  if (cause < 0 || cause > AAR_BOOM_CAUSE_BOOM_STRIKE) return "";
  // cause_name returns views of string literals, so .data() is NUL-terminated.
  return aar::boom::cause_name(static_cast<aar::boom::LatchCause>(cause)).data();
}

void aar_boom_destroy(aar_boom* b) {
  delete b;
}

}  // extern "C"
