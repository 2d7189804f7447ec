#include "aar/aircraft/linear_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "aar/core/units.hpp"

namespace aar {

namespace {
// Perturbation sizes of the central differences: about eps^(1/3) relative, for the truncation and
// rounding errors of a second-order difference to balance.
constexpr double kDxVelocity = 1e-4;  // [m/s]
constexpr double kDxAngle = 1e-6;     // [rad], [rad/s], spool [-]
constexpr double kDxPosition = 1e-2;  // [m] (the model depends on position only through density)
constexpr double kDu = 1e-6;          // [rad], throttle [-]
// Eigenvalues below this magnitude are the neutral heading/position states (exact zeros of the
// flat-earth model; the Jordan block of psi and the cross-track position spreads them to about
// sqrt(eps) ~ 1e-6..1e-5 numerically).
constexpr double kNeutral = 1e-4;  // [1/s]
// An eigenvalue with a larger imaginary part is one of an oscillatory pair.
constexpr double kOscillatory = 1e-9;  // [1/s]

OwnshipControls perturbed(const OwnshipControls& u, int j, double d) {
  OwnshipControls o = u;
  switch (j) {
    case 0:
      o.elevator_rad += d;
      break;
    case 1:
      o.aileron_rad += d;
      break;
    case 2:
      o.rudder_rad += d;
      break;
    case 3:
      o.stabiliser_rad += d;
      break;
    default:
      o.throttle += d;
      break;
  }
  return o;
}
}  // namespace

Eigen::VectorXd control_vector(const OwnshipControls& du) {
  Eigen::VectorXd v(5);
  v << du.elevator_rad, du.aileron_rad, du.rudder_rad, du.stabiliser_rad, du.throttle;
  return v;
}

LinearModel linearise(const FlightModel& fm, const TrimResult& t) {
  LinearModel lm;
  const int n = fm.size();
  lm.x0 = fm.to_vector(t.body, t.engines);
  lm.u0 = t.controls;
  lm.state_names = fm.state_names();
  lm.input_names = {"elevator_rad", "aileron_rad", "rudder_rad", "stabiliser_rad", "throttle"};
  Eigen::MatrixXd A0(n, n), B0(n, 5);
  Eigen::VectorXd c(n);
  for (int j = 0; j < n; ++j) {
    const double h = j <= StateIndex::kW                            ? kDxVelocity
                     : (j >= StateIndex::kN && j <= StateIndex::kD) ? kDxPosition
                                                                    : kDxAngle;
    Eigen::VectorXd xp = lm.x0, xm = lm.x0;
    xp(j) += h;
    xm(j) -= h;
    A0.col(j) = (fm.derivative(xp, lm.u0, 0.0) - fm.derivative(xm, lm.u0, 0.0)) / (2 * h);
    c(j) = (fm.alpha_of(xp) - fm.alpha_of(xm)) / (2 * h);
  }
  for (int j = 0; j < 5; ++j) {
    B0.col(j) = (fm.derivative(lm.x0, perturbed(lm.u0, j, kDu), 0.0) -
                 fm.derivative(lm.x0, perturbed(lm.u0, j, -kDu), 0.0)) /
                (2 * kDu);
  }
  const double h_ad = 1e-6;
  const Eigen::VectorXd a =
      (fm.derivative(lm.x0, lm.u0, h_ad) - fm.derivative(lm.x0, lm.u0, -h_ad)) / (2 * h_ad);
  const Eigen::MatrixXd M = Eigen::MatrixXd::Identity(n, n) - a * c.transpose();
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(M);
  lm.A = lu.solve(A0);
  lm.B = lu.solve(B0);
  return lm;
}

Mode mode_of(const std::string& name, std::complex<double> l) {
  Mode m;
  m.name = name;
  m.eigenvalue = l;
  m.wn_radps = std::abs(l);
  m.oscillatory = std::abs(l.imag()) > kOscillatory;
  m.zeta = m.wn_radps > 0 ? -l.real() / m.wn_radps : 0.0;
  m.period_s = m.oscillatory ? 2.0 * units::kPi / std::abs(l.imag()) : 0.0;
  m.time_constant_s = std::abs(l) >= kNeutral ? -1.0 / l.real() : 0.0;
  return m;
}

std::vector<Mode> modes(const LinearModel& lm) {
  using S = StateIndex;
  const Eigen::EigenSolver<Eigen::MatrixXd> es(lm.A);
  const Eigen::VectorXcd lam = es.eigenvalues();
  const Eigen::MatrixXcd V = es.eigenvectors();
  const double tas = lm.x0.segment<3>(S::kU).norm();
  struct Raw {
    std::complex<double> l;
    std::string group;
  };
  std::vector<Raw> raw;
  for (int i = 0; i < lam.size(); ++i) {
    if (lam(i).imag() < -kOscillatory) {
      continue;  // the conjugate of a listed pair
    }
    const Eigen::VectorXcd v = V.col(i);
    // Weight of each group of states in the eigenvector, velocities made angles by dividing by TAS.
    const double lon = std::abs(v(S::kU)) / tas + std::abs(v(S::kW)) / tas + std::abs(v(S::kQ)) +
                       std::abs(v(S::kTheta));
    const double lat =
        std::abs(v(S::kV)) / tas + std::abs(v(S::kP)) + std::abs(v(S::kR)) + std::abs(v(S::kPhi));
    double eng = 0.0;
    for (int k = S::kSpool0; k < lm.A.rows(); ++k) {
      eng += std::abs(v(k));
    }
    const double pos = std::abs(v(S::kPsi)) + (std::abs(v(S::kN)) + std::abs(v(S::kE))) / tas;
    const double hgt = std::abs(v(S::kD)) / tas;
    const bool osc = std::abs(lam(i).imag()) > kOscillatory;
    std::string g;
    if (std::abs(lam(i)) < kNeutral) {
      g = "neutral";
    } else if (eng >= std::max({lon, lat, pos, hgt})) {
      g = "engine";
    } else if (osc) {
      // The phugoid trades height for speed: its altitude swing belongs to the longitudinal set.
      g = lon + hgt >= lat ? "lon" : "lat";
    } else if (hgt >= std::max({lon, lat, pos})) {
      g = "height";
    } else if (lon >= lat) {
      g = "lon";
    } else {
      g = "lat";
    }
    raw.push_back({lam(i), g});
  }
  std::vector<Mode> out;
  const auto make = mode_of;
  std::vector<Raw> lon_osc, lat_real;
  for (const Raw& r : raw) {
    const bool osc = std::abs(r.l.imag()) > kOscillatory;
    if (r.group == "lon" && osc) {
      lon_osc.push_back(r);
    } else if (r.group == "lat" && !osc) {
      lat_real.push_back(r);
    } else if (r.group == "lat") {
      out.push_back(make("Dutch roll", r.l));
    } else if (r.group == "engine") {
      out.push_back(make("engine spool", r.l));
    } else if (r.group == "height") {
      out.push_back(make("height", r.l));
    } else if (r.group == "neutral") {
      out.push_back(make("neutral (heading, position)", r.l));
    } else {
      out.push_back(make("height", r.l));  // altitude-density coupling
    }
  }
  std::sort(lon_osc.begin(), lon_osc.end(),
            [](const Raw& a, const Raw& b) { return std::abs(a.l) > std::abs(b.l); });
  for (std::size_t i = 0; i < lon_osc.size(); ++i) {
    out.push_back(make(i == 0                    ? "short period"
                       : i + 1 == lon_osc.size() ? "phugoid"
                                                 : "longitudinal",
                       lon_osc[i].l));
  }
  std::sort(lat_real.begin(), lat_real.end(),
            [](const Raw& a, const Raw& b) { return std::abs(a.l) > std::abs(b.l); });
  for (std::size_t i = 0; i < lat_real.size(); ++i) {
    out.push_back(make(i == 0                     ? "roll"
                       : i + 1 == lat_real.size() ? "spiral"
                                                  : "lateral (real)",
                       lat_real[i].l));
  }
  // Classic order: longitudinal, lateral-directional, then engines and the neutral states.
  const std::vector<std::string> order = {"short period", "phugoid",
                                          "height",       "longitudinal",
                                          "roll",         "spiral",
                                          "Dutch roll",   "lateral (real)",
                                          "engine spool", "neutral (heading, position)"};
  auto rank = [&](const Mode& m) {
    return std::find(order.begin(), order.end(), m.name) - order.begin();
  };
  std::stable_sort(out.begin(), out.end(),
                   [&](const Mode& a, const Mode& b) { return rank(a) < rank(b); });
  return out;
}

std::string format_modes(const std::vector<Mode>& ms) {
  std::string s =
      "mode                          eigenvalue [1/s]            wn [rad/s]  zeta      period [s]  "
      "time const [s]\n";
  for (const Mode& m : ms) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%-28s  %+10.5f %+10.5fi  %10.5f  %+8.4f  %10.3f  %12.3f\n",
                  m.name.c_str(), m.eigenvalue.real(), m.eigenvalue.imag(), m.wn_radps, m.zeta,
                  m.period_s, m.time_constant_s);
    s += buf;
  }
  return s;
}

}  // namespace aar
