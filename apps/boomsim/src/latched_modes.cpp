#include "boomsim/latched_modes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "aar/aircraft/aircraft_params.hpp"
#include "aar/aircraft/trim.hpp"
#include "aar/boom/host/boom_yaml.hpp"
#include "aar/boom/model/boom_params.hpp"
#include "aar/core/units.hpp"
#include "aar/io/input_error.hpp"
#include "aar/sim/simulation.hpp"
#include "aar/tanker/tanker_path.hpp"

namespace boomsim {

namespace {

using S = aar::StateIndex;

// Below this |lambda| [1/s] an eigenvalue is neutral (aar/aircraft/linear_model.cpp's bound).
constexpr double kNeutral = 1e-4;
// dp / p of the sensitivities' central differences: the modes move by about 1e-3 of their size,
// far above the linearisation's own error (~1e-7) and still linear.
constexpr double kRelativeStep = 1e-3;
// A spool component of an eigenvector above this fraction of its norm makes it an engine mode (the
// spool lag s' = (throttle - s) / tau is decoupled: every other eigenvector has none, to rounding).
constexpr double kSpoolPart = 1e-6;

const char* const kMotionKeys[kMotionCount] = {"surge", "heave", "lateral", "pitch", "roll", "yaw"};
const char* const kMotionText[kMotionCount] = {"the CG along the boom (the telescope)",
                                               "the CG across the boom, in its vertical plane",
                                               "the CG sideways",
                                               "the ownship's pitch",
                                               "the ownship's roll",
                                               "the ownship's yaw"};

aar::Vec3 json_vec3(const nlohmann::ordered_json& j) {
  return aar::Vec3(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>());
}

// The ramp's parameters only shape the first t_rmp seconds after a latch: a latched start has its
// ramp complete (F_rmp = M_rmp = 1), so nothing about it depends on them.
bool is_ramp(const aar::boom::TuningParameter& t) {
  return t.field == &aar::boom::BoomTuning::F_rmpinit ||
         t.field == &aar::boom::BoomTuning::M_rmpinit || t.field == &aar::boom::BoomTuning::t_rmp_s;
}

// The latched system of a built Simulation, linearised about its start.
LatchedLinearModel linearise_start(aar::Simulation& sim, const aar::ScenarioSpec& spec,
                                   const aar::AircraftParams& aircraft) {
  const aar::TrimResult& trimmed = *sim.start_trim();
  aar::TrimSpec ts = *sim.start_trim_spec();
  // The system the run integrates: its force switches (the start's trim is solved with all on).
  ts.gravity_mps2 = spec.forces.gravity ? aar::units::kG0 : 0.0;
  ts.switches.aero = spec.forces.aero;
  ts.switches.engines = spec.forces.engines;
  ts.switches.ground_effect = spec.forces.ground_effect;
  const aar::FlightModel fm = aar::flight_model_for(aircraft, ts);
  aar::TrimResult at = trimmed;
  at.body = sim.body().state();  // the start: the UARRSI on the nozzle
  const aar::LinearModel lin = aar::linearise(fm, at);

  const aar::TankerState T0 = aar::TankerPath(spec.tanker->path).state(0.0);
  const aar::Mat3 R_TB_W = T0.R_W_TB.transpose();
  const auto n = lin.A.rows();
  // The hooks hold the tanker at its t = 0 state, so the position states are the CG's from it (a
  // constant tanker velocity drops out of the Jacobian); turned to TB axes.
  Eigen::MatrixXd T = Eigen::MatrixXd::Identity(n, n);
  T.block<3, 3>(S::kN, S::kN) = R_TB_W;
  LatchedLinearModel lm;
  lm.A = T * lin.A * T.transpose();
  lm.y0 = lin.x0;
  lm.y0.segment<3>(S::kN) = R_TB_W * (at.body.p_W_m - T0.p_W_m);
  lm.u0 = lin.u0;
  lm.state_names = lin.state_names;
  lm.state_names[S::kN] = "p_TB_cg_x_m";
  lm.state_names[S::kE] = "p_TB_cg_y_m";
  lm.state_names[S::kD] = "p_TB_cg_z_m";
  lm.first_spool = S::kSpool0;
  const Eigen::VectorXd xd = fm.derivative(lin.x0, lin.u0, 0.0);
  lm.residual_linear_mps2 = xd.segment<3>(S::kU);
  lm.residual_angular_radps2 = xd.segment<3>(S::kP);

  // The boom's axes: up the boom from the nominal nozzle to the pivot (the plugin's own geometry,
  // as its summary reports it), sideways, and across in its vertical plane.
  nlohmann::ordered_json summary;
  sim.write_summary(summary);
  const aar::Vec3 p_TB_pivot = json_vec3(summary.at("boom_geometry").at("pivot_TB_m"));
  lm.e_TB_along = (p_TB_pivot - *sim.contact_point_TB()).normalized();
  lm.e_TB_lateral = aar::Vec3::UnitZ().cross(lm.e_TB_along).normalized();
  lm.e_TB_across = lm.e_TB_along.cross(lm.e_TB_lateral);

  const aar::Vec3 r = aircraft.p_OB_uarrsi_m;
  const aar::Mat3 R_W_OB0 = at.body.R_W_OB;
  lm.p_TB_uarrsi_m = lm.y0.segment<3>(S::kN) + R_TB_W * R_W_OB0 * r;
  // The motions: the CG's displacement along the boom's axes, and the angles, each weighing as the
  // displacement of a point at the radius of gyration about its axis (so that the shares are
  // those of the mode's kinetic energy, m v^2 + J w^2, in translation and in each rotation).
  const aar::Mat3 J = fm.params().mass.inertia_OB();
  const double m = fm.params().mass.mass_kg;
  lm.motion = Eigen::MatrixXd::Zero(kMotionCount, n);
  lm.motion.block(0, S::kN, 1, 3) = lm.e_TB_along.transpose();
  lm.motion.block(1, S::kN, 1, 3) = lm.e_TB_across.transpose();
  lm.motion.block(2, S::kN, 1, 3) = lm.e_TB_lateral.transpose();
  lm.motion(3, S::kTheta) = std::sqrt(J(1, 1) / m);
  lm.motion(4, S::kPhi) = std::sqrt(J(0, 0) / m);
  lm.motion(5, S::kPsi) = std::sqrt(J(2, 2) / m);
  return lm;
}

int rank_of(const LatchedMode& m) {
  if (m.mode.name.rfind("neutral", 0) == 0) return kMotionCount + 1;
  if (m.engine) return kMotionCount;
  const auto* best = std::max_element(m.share.begin(), m.share.end());
  return static_cast<int>(best - m.share.begin());
}

}  // namespace

const char* motion_key(Motion m) {
  return kMotionKeys[static_cast<int>(m)];
}
const char* motion_description(Motion m) {
  return kMotionText[static_cast<int>(m)];
}

std::vector<LatchedMode> name_latched_modes(const LatchedLinearModel& lm) {
  const Eigen::EigenSolver<Eigen::MatrixXd> es(lm.A);
  const Eigen::VectorXcd lam = es.eigenvalues();
  const Eigen::MatrixXcd V = es.eigenvectors();
  const auto n = lm.A.rows();
  std::vector<LatchedMode> out;
  for (int i = 0; i < lam.size(); ++i) {
    if (lam(i).imag() < -1e-9) continue;  // the conjugate of a listed pair
    const Eigen::VectorXcd v = V.col(i);
    LatchedMode mode;
    mode.motion = lm.motion * v;
    const double norm = mode.motion.norm();
    if (norm > 0) mode.motion /= norm;
    for (int k = 0; k < kMotionCount; ++k) {
      mode.share[static_cast<std::size_t>(k)] = std::norm(mode.motion(k));
    }
    const Eigen::VectorXcd spool = v.tail(n - lm.first_spool);
    mode.engine = spool.norm() > kSpoolPart * v.norm();
    if (mode.engine) {
      for (int k = 0; k < spool.size(); ++k) {
        if (std::abs(spool(k)) > kSpoolPart * v.norm()) {
          mode.spools.push_back(lm.state_names[static_cast<std::size_t>(lm.first_spool + k)]);
        }
      }
    }
    std::string name;
    if (std::abs(lam(i)) < kNeutral) {
      name = "neutral";
    } else if (mode.engine) {
      name = "engine spool";
    } else {
      name = kMotionKeys[rank_of(mode)];
    }
    mode.mode = aar::mode_of(name, lam(i));
    out.push_back(mode);
  }
  // Surge, heave, lateral, pitch, roll, yaw, engines, neutral; faster first within each.
  std::stable_sort(out.begin(), out.end(), [](const LatchedMode& a, const LatchedMode& b) {
    const int ra = rank_of(a), rb = rank_of(b);
    return ra != rb ? ra < rb : a.mode.wn_radps > b.mode.wn_radps;
  });
  // Several modes that move mostly the same thing: numbered, fastest first.
  for (std::size_t i = 0; i < out.size();) {
    std::size_t j = i + 1;
    while (j < out.size() && out[j].mode.name == out[i].mode.name) ++j;
    if (j - i > 1 && !out[i].engine && out[i].mode.name != "neutral") {
      for (std::size_t k = i; k < j; ++k) {
        out[k].mode.name += " " + std::to_string(k - i + 1);
      }
    }
    i = j;
  }
  return out;
}

int track_mode(const LatchedMode& m, const std::vector<LatchedMode>& candidates,
               const std::vector<bool>& taken) {
  int best = -1;
  double best_cost = 0.0;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const LatchedMode& c = candidates[k];
    if (taken[k] || c.mode.oscillatory != m.mode.oscillatory || c.engine != m.engine) continue;
    const double dl = std::abs(c.mode.eigenvalue - m.mode.eigenvalue) /
                      std::max(std::abs(m.mode.eigenvalue), kNeutral);
    const double parallel = std::abs(m.motion.dot(c.motion));  // both unit (or zero) norm
    const double cost = dl + (1.0 - parallel);
    if (best < 0 || cost < best_cost) {
      best = static_cast<int>(k);
      best_cost = cost;
    }
  }
  return best;
}

bool starts_latched(const aar::ScenarioSpec& spec) {
  if (!spec.has_boom || !spec.ownship || !spec.tanker || !spec.forces.boom ||
      spec.initial.kind != aar::InitialSpec::Kind::kRelativeToContact) {
    return false;
  }
  const aar::boom::BoomSpec boom = aar::boom::read_boom_section(spec.document->root().map("boom"));
  return boom.initial == aar::boom::InitialLatch::kLatched &&
         boom.model != aar::boom::BoomModel::kNone;
}

LatchedModes latched_modes(const aar::ScenarioSpec& spec, bool sensitivity) {
  if (!starts_latched(spec)) {
    const aar::YamlMap root = spec.document->root();
    if (!spec.has_boom) {
      throw root.error("boom", "no boom: section",
                       "a boom that starts latched (boom.initial_state: latched) to linearise "
                       "the latched ownship and its sensitivities to the boom's parameters");
    }
    throw root.map("boom").error(
        "initial_state", "a start that is not latched with the boom's loads",
        "boom.initial_state: latched, ownship.initial.relative_to: contact, a boom model with "
        "loads (analytical or constraint) and forces.boom: true (e.g. --set "
        "boom.initial_state=latched)");
  }
  if (spec.tanker->path.kind != aar::TankerPathKind::kStraight) {
    throw spec.document->root().map("tanker").error(
        "path", "a tanker that turns",
        "path: straight (the latched modes are about a tanker flying straight and level at a "
        "constant velocity)");
  }
  const aar::AircraftParams aircraft = aar::load_aircraft(spec.ownship->aircraft_path);
  LatchedModes r;
  {
    aar::Simulation sim(spec);
    if (!sim.start_trim_spec()->external_loads) {
      throw spec.document->root().map("boom").error(
          "model", "a boom that applies no loads at the start",
          "a latched start the trim balances the boom's loads at");
    }
    nlohmann::ordered_json summary;
    sim.write_summary(summary);
    r.boom_model = summary.value("boom_model", "");
    r.trim = *sim.start_trim();
    r.linear = linearise_start(sim, spec, aircraft);
  }
  r.modes = name_latched_modes(r.linear);
  r.notes.push_back(
      "linearised: the ownship held by the " + r.boom_model +
      " boom's loads (fully ramped) at its latched start, in the tanker's wake" +
      (spec.tanker->wake && spec.forces.wake ? "" : " (none here)") +
      ", the tanker straight and level at a constant velocity; controls held at the trim");
  if (spec.pilot.model == aar::PilotSpec::Model::kHoldPosition) {
    r.notes.push_back("the scenario's hold_position pilot is not part of the linearised system");
  }
  if (r.boom_model == "constraint") {
    r.notes.push_back(
        "the constraint boom's bodies are not states here: its law is the analytical one, whose "
        "massless loads the linearisation uses");
  }
  if (!spec.trimmed) {
    r.notes.push_back(
        "the scenario starts untrimmed (ownship.trimmed: false): the modes are about the trim "
        "the start would have had");
  }
  if (!sensitivity) return r;

  const aar::boom::BoomTuning tuning =
      aar::boom::read_boom_section(spec.document->root().map("boom")).params.tuning;
  r.relative_step = kRelativeStep;
  r.sensitivity.assign(r.modes.size(), std::vector<ModeSensitivity>());
  for (const aar::boom::TuningParameter& t : aar::boom::kTuningParameters) {
    SensitivityParameter sp;
    sp.name = std::string(t.name);
    sp.key = "boom." + std::string(t.key);
    sp.unit = std::string(t.unit);
    sp.value = tuning.*(t.field);
    if (is_ramp(t)) {
      sp.note =
          "a ramp parameter: it shapes only the first t_rmp seconds after a latch, and the "
          "latched start has its ramp complete (F_rmp = M_rmp = 1)";
    }
    std::vector<ModeSensitivity> per_mode(r.modes.size());
    if (sp.value == 0.0) {
      sp.note += std::string(sp.note.empty() ? "" : "; ") +
                 "at 0: a per-cent change of 0 changes nothing (set a value to see its effect)";
    } else {
      // Central where the range allows, else one-sided inside it.
      const double hi = std::min(sp.value * (1 + kRelativeStep), t.max);
      const double lo = std::max(sp.value * (1 - kRelativeStep), t.min);
      std::vector<std::vector<LatchedMode>> at;
      for (const double v : {lo, hi}) {
        std::vector<std::string> sets = spec.set_overrides;
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.17g", v);
        sets.push_back(sp.key + "=" + buf);
        const aar::ScenarioSpec perturbed = aar::load_scenario(spec.source_file, sets);
        aar::Simulation sim(perturbed);
        at.push_back(name_latched_modes(linearise_start(sim, perturbed, aircraft)));
      }
      const double dlnp = std::log(hi / lo);
      std::vector<bool> taken_lo(at[0].size(), false), taken_hi(at[1].size(), false);
      for (std::size_t i = 0; i < r.modes.size(); ++i) {
        const int a = track_mode(r.modes[i], at[0], taken_lo);
        const int b = track_mode(r.modes[i], at[1], taken_hi);
        if (a < 0 || b < 0) continue;
        taken_lo[static_cast<std::size_t>(a)] = taken_hi[static_cast<std::size_t>(b)] = true;
        const aar::Mode& ma = at[0][static_cast<std::size_t>(a)].mode;
        const aar::Mode& mb = at[1][static_cast<std::size_t>(b)].mode;
        if (ma.wn_radps > 0 && mb.wn_radps > 0) {
          per_mode[i].wn_pct_per_pct = std::log(mb.wn_radps / ma.wn_radps) / dlnp;
        }
        // d zeta / zeta per dp / p (zeta may be 0 or change sign: not a log).
        if (r.modes[i].mode.zeta != 0.0) {
          per_mode[i].zeta_pct_per_pct = (mb.zeta - ma.zeta) / r.modes[i].mode.zeta / dlnp;
        }
      }
    }
    for (std::size_t i = 0; i < r.modes.size(); ++i) {
      r.sensitivity[i].push_back(per_mode[i]);
    }
    r.parameters.push_back(sp);
  }
  return r;
}

std::string format_latched_modes(const LatchedModes& r) {
  std::string s;
  char buf[512];
  s += "mode                      eigenvalue [1/s]           wn [rad/s]  zeta      period [s]  "
       "time const [s]  moves (share)\n";
  for (const LatchedMode& m : r.modes) {
    std::snprintf(buf, sizeof buf, "%-24s  %+10.5f %+10.5fi  %10.5f  %+8.4f  %10.3f  %14.3f  ",
                  m.mode.name.c_str(), m.mode.eigenvalue.real(), m.mode.eigenvalue.imag(),
                  m.mode.wn_radps, m.mode.zeta, m.mode.period_s, m.mode.time_constant_s);
    s += buf;
    std::string moves;
    for (const std::string& sp : m.spools) {
      moves += (moves.empty() ? "" : ", ") + sp;
    }
    std::array<int, kMotionCount> order{};
    for (int k = 0; k < kMotionCount; ++k) order[static_cast<std::size_t>(k)] = k;
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return m.share[static_cast<std::size_t>(a)] > m.share[static_cast<std::size_t>(b)];
    });
    for (int k = 0; k < 2; ++k) {
      const int c = order[static_cast<std::size_t>(k)];
      const double share = m.share[static_cast<std::size_t>(c)];
      if (share < 0.1 && k > 0) break;
      std::snprintf(buf, sizeof buf, "%s%s %.2f", moves.empty() ? "" : ", ", kMotionKeys[c], share);
      moves += buf;
    }
    s += moves + "\n";
  }
  for (const std::string& n : r.notes) {
    s += "note: " + n + "\n";
  }
  if (r.parameters.empty()) return s;
  for (int which = 0; which < 2; ++which) {
    s += which == 0 ? "\nsensitivity of wn: d ln(wn) / d ln(p) [%/%]\n"
                    : "\nsensitivity of zeta: (d zeta / zeta) / (dp / p) [%/%]\n";
    std::snprintf(buf, sizeof buf, "%-24s", "mode");
    s += buf;
    for (const SensitivityParameter& p : r.parameters) {
      std::snprintf(buf, sizeof buf, " %10s", p.name.c_str());
      s += buf;
    }
    s += "\n";
    for (std::size_t i = 0; i < r.modes.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%-24s", r.modes[i].mode.name.c_str());
      s += buf;
      for (const ModeSensitivity& x : r.sensitivity[i]) {
        std::snprintf(buf, sizeof buf, " %+10.4f",
                      which == 0 ? x.wn_pct_per_pct : x.zeta_pct_per_pct);
        s += buf;
      }
      s += "\n";
    }
  }
  s += "\n";
  for (const SensitivityParameter& p : r.parameters) {
    std::snprintf(buf, sizeof buf, "%-10s %-22s = %-12.6g %s%s%s\n", p.name.c_str(), p.key.c_str(),
                  p.value, p.unit.c_str(), p.note.empty() ? "" : ": ", p.note.c_str());
    s += buf;
  }
  return s;
}

}  // namespace boomsim
