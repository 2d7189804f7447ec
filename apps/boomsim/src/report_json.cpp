#include "boomsim/report_json.hpp"

#include <algorithm>
#include <numeric>

#include "aar/aircraft/atmosphere.hpp"

namespace boomsim {

nlohmann::ordered_json vec3_json(const aar::Vec3& v) {
  return {v.x(), v.y(), v.z()};
}

nlohmann::ordered_json trim_json(const aar::TrimResult& t) {
  nlohmann::ordered_json j;
  j["converged"] = t.converged;
  j["iterations"] = t.iterations;
  j["altitude_m"] = aar::geopotential_from_geometric(-t.body.p_W_m.z());
  j["cg_altitude_geometric_m"] = -t.body.p_W_m.z();
  j["tas_mps"] = t.tas_mps;
  j["mach"] = t.mach;
  j["qbar_Pa"] = t.qbar_Pa;
  j["alpha_rad"] = t.alpha_rad;
  j["beta_rad"] = t.beta_rad;
  j["theta_rad"] = t.theta_rad;
  j["throttle"] = t.controls.throttle;
  j["stabiliser_rad"] = t.controls.stabiliser_rad;
  j["elevator_rad"] = t.controls.elevator_rad;
  j["aileron_rad"] = t.controls.aileron_rad;
  j["rudder_rad"] = t.controls.rudder_rad;
  j["thrust_N"] = std::accumulate(t.thrust_N.begin(), t.thrust_N.end(), 0.0);
  j["engine_thrust_N"] = t.thrust_N;
  j["CL"] = t.CL;
  j["CD"] = t.CD;
  j["residual_linear_mps2"] = vec3_json(t.residual_linear_mps2);
  j["residual_angular_radps2"] = vec3_json(t.residual_angular_radps2);
  return j;
}

nlohmann::ordered_json contact_trim_json(const aar::WakeTrimComparison& c) {
  nlohmann::ordered_json j;
  j["p_TB_nozzle_m"] = vec3_json(c.p_TB_nozzle_m);
  j["p_TB_cg_m"] = vec3_json(c.p_TB_cg_m);
  j["v_OB_wake_mps"] = vec3_json(c.wake.v_OB_wake_mps);
  j["w_OB_wake_radps"] = vec3_json(c.wake.w_OB_wake_radps);
  j["trim"] = trim_json(c.in_wake);
  return j;
}

namespace {
nlohmann::ordered_json mode_json(const aar::Mode& m) {
  return {{"name", m.name},
          {"eigenvalue_re_per_s", m.eigenvalue.real()},
          {"eigenvalue_im_per_s", m.eigenvalue.imag()},
          {"wn_radps", m.wn_radps},
          {"zeta", m.zeta},
          {"period_s", m.period_s},
          {"time_constant_s", m.time_constant_s},
          {"oscillatory", m.oscillatory}};
}
}  // namespace

nlohmann::ordered_json modes_json(const std::vector<aar::Mode>& modes) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const aar::Mode& m : modes) {
    a.push_back(mode_json(m));
  }
  return a;
}

nlohmann::ordered_json latched_modes_json(const LatchedModes& r) {
  const LatchedLinearModel& lm = r.linear;
  nlohmann::ordered_json j;
  j["boom_model"] = r.boom_model;
  j["states"] = lm.A.rows();
  j["state_names"] = lm.state_names;
  j["trim"] = trim_json(r.trim);
  j["linearisation_point"] = {{"p_TB_cg_m", vec3_json(lm.y0.segment<3>(aar::StateIndex::kN))},
                              {"p_TB_uarrsi_m", vec3_json(lm.p_TB_uarrsi_m)},
                              {"residual_linear_mps2", vec3_json(lm.residual_linear_mps2)},
                              {"residual_angular_radps2", vec3_json(lm.residual_angular_radps2)}};
  j["boom_axes_TB"] = {{"along", vec3_json(lm.e_TB_along)},
                       {"across", vec3_json(lm.e_TB_across)},
                       {"lateral", vec3_json(lm.e_TB_lateral)}};
  nlohmann::ordered_json modes = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < r.modes.size(); ++i) {
    const LatchedMode& m = r.modes[i];
    nlohmann::ordered_json mj = mode_json(m.mode);
    mj["engine"] = m.engine;
    nlohmann::ordered_json shares;
    std::vector<int> order;
    for (int k = 0; k < kMotionCount; ++k) {
      shares[motion_key(static_cast<Motion>(k))] = m.share[static_cast<std::size_t>(k)];
      order.push_back(k);
    }
    mj["shares"] = shares;
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return m.share[static_cast<std::size_t>(a)] > m.share[static_cast<std::size_t>(b)];
    });
    nlohmann::ordered_json dominant = nlohmann::ordered_json::array();
    for (const std::string& s : m.spools) {
      dominant.push_back({{"coordinate", s}, {"moves", "an engine's spool (thrust lag)"}});
    }
    for (int k : order) {
      const double share = m.share[static_cast<std::size_t>(k)];
      if (share < 0.1) break;
      dominant.push_back({{"coordinate", motion_key(static_cast<Motion>(k))},
                          {"moves", motion_description(static_cast<Motion>(k))},
                          {"share", share}});
    }
    mj["dominant"] = dominant;
    if (!r.parameters.empty()) {
      nlohmann::ordered_json sens = nlohmann::ordered_json::array();
      for (std::size_t p = 0; p < r.parameters.size(); ++p) {
        sens.push_back({{"parameter", r.parameters[p].name},
                        {"key", r.parameters[p].key},
                        {"wn_pct_per_pct", r.sensitivity[i][p].wn_pct_per_pct},
                        {"zeta_pct_per_pct", r.sensitivity[i][p].zeta_pct_per_pct}});
      }
      mj["sensitivity"] = sens;
    }
    modes.push_back(mj);
  }
  j["modes"] = modes;
  if (!r.parameters.empty()) {
    nlohmann::ordered_json params = nlohmann::ordered_json::array();
    for (const SensitivityParameter& p : r.parameters) {
      params.push_back({{"name", p.name},
                        {"key", p.key},
                        {"unit", p.unit},
                        {"value", p.value},
                        {"note", p.note}});
    }
    j["sensitivity"] = {
        {"wn", "d ln(wn) / d ln(p), per cent per per cent"},
        {"zeta", "(d zeta / zeta) / (dp / p), per cent per per cent"},
        {"relative_step", r.relative_step},
        {"method",
         "central differences over p (1 -+ relative_step), each start re-trimmed, the modes "
         "tracked by eigenvalue and motion"},
        {"parameters", params}};
  }
  j["notes"] = r.notes;
  return j;
}

}  // namespace boomsim
