#include "aar/tanker/tanker_path.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "aar/core/units.hpp"

namespace aar {

void validate_tanker_path(const TankerPathParams& p) {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("TankerPathParams: " + what);
  };
  if (!(p.speed_mps > 0.0) || !std::isfinite(p.speed_mps)) fail("speed_mps must be > 0");
  if (!p.p_W_start_m.allFinite()) fail("p_W_start_m must be finite");
  if (!std::isfinite(p.heading_rad)) fail("heading_rad must be finite");
  if (!(p.gravity_mps2 > 0.0) || !std::isfinite(p.gravity_mps2)) fail("gravity_mps2 must be > 0");
  if (!(std::abs(p.bank_rad) < units::deg_to_rad(80.0))) fail("|bank_rad| must be < 80 deg");
  if (p.kind != TankerPathKind::kStraight && p.bank_rad == 0.0) {
    fail("a turn or racetrack needs a non-zero bank");
  }
  if (!(p.straight_length_m >= 0.0) || !std::isfinite(p.straight_length_m)) {
    fail("straight_length_m must be >= 0");
  }
}

double coordinated_turn_rate(double speed_mps, double bank_rad, double gravity_mps2) noexcept {
  return gravity_mps2 * std::tan(bank_rad) / speed_mps;
}

TankerPath::TankerPath(const TankerPathParams& params) : params_(params) {
  validate_tanker_path(params_);
  if (params_.kind != TankerPathKind::kStraight) {
    omega_ = coordinated_turn_rate(params_.speed_mps, params_.bank_rad, params_.gravity_mps2);
  }
  if (params_.kind == TankerPathKind::kRacetrack) {
    t_straight_ = params_.straight_length_m / params_.speed_mps;
    t_half_turn_ = units::kPi / std::abs(omega_);
  }
  // The straights' two headings (psi0, and psi0 + pi on a racetrack's way back): their direction
  // and attitude are constants of the path.
  for (int i = 0; i < 2; ++i) {
    const double psi = params_.heading_rad + i * units::kPi;
    legs_[i].dir = Vec3(std::cos(psi), std::sin(psi), 0.0);
    legs_[i].R_W_TB = rotation_W_from_euler(psi, 0.0, 0.0);
  }
}

double TankerPath::turn_radius_m() const {
  return omega_ == 0.0 ? std::numeric_limits<double>::infinity()
                       : params_.speed_mps / std::abs(omega_);
}

TankerState TankerPath::straight(const Vec3& p0, int leg, double tau) const noexcept {
  const double V = params_.speed_mps;
  TankerState s;
  const Leg& h = legs_[leg];
  const Vec3& dir = h.dir;
  s.p_W_m = p0 + V * tau * dir;
  s.v_W_mps = V * dir;
  s.a_W_mps2 = Vec3::Zero();
  s.R_W_TB = h.R_W_TB;
  s.w_TB_radps = Vec3::Zero();
  return s;
}

TankerState TankerPath::turn(const Vec3& p0, double psi0, double tau) const noexcept {
  // Heading psi = psi0 + omega tau; velocity V (cos psi, sin psi, 0); integrating it,
  // p = p0 + (V / omega) (sin psi - sin psi0, cos psi0 - cos psi, 0);
  // a = V omega (-sin psi, cos psi, 0), towards the centre of the turn.
  const double V = params_.speed_mps;
  const double w = omega_;
  const double psi = psi0 + w * tau;
  TankerState s;
  s.p_W_m = p0 + (V / w) * Vec3(std::sin(psi) - std::sin(psi0), std::cos(psi0) - std::cos(psi), 0);
  s.v_W_mps = V * Vec3(std::cos(psi), std::sin(psi), 0.0);
  s.a_W_mps2 = V * w * Vec3(-std::sin(psi), std::cos(psi), 0.0);
  const double phi = params_.bank_rad;
  s.R_W_TB = rotation_W_from_euler(psi, 0.0, phi);
  // Angular velocity omega about W's z (down), in TB components: R_TB_W (0, 0, omega)
  // = omega (-sin theta, sin phi cos theta, cos phi cos theta) with theta = 0.
  s.w_TB_radps = w * Vec3(0.0, std::sin(phi), std::cos(phi));
  return s;
}

TankerState TankerPath::state(double t_s) const noexcept {
  const TankerPathParams& p = params_;
  switch (p.kind) {
    case TankerPathKind::kStraight:
      return straight(p.p_W_start_m, 0, t_s);
    case TankerPathKind::kTurn:
      return turn(p.p_W_start_m, p.heading_rad, t_s);
    case TankerPathKind::kRacetrack:
      break;
  }
  // Racetrack: circuit = straight A (heading psi0), half turn, straight B (psi0 + pi), half turn.
  // The two turns shift the track sideways by 2R (to the right for a right bank); after a whole
  // circuit the tanker is back at the start, so position is periodic too.
  const double T = period_s();
  const long long laps = static_cast<long long>(std::floor(t_s / T));
  double tau = t_s - static_cast<double>(laps) * T;
  if (tau < 0.0) tau = 0.0;  // rounding of floor for tiny negative t
  if (tau >= T) tau = 0.0;
  const double V = p.speed_mps;
  const double psi0 = p.heading_rad;
  const double sgn = omega_ > 0.0 ? 1.0 : -1.0;
  const double R = turn_radius_m();
  const Vec3 along(std::cos(psi0), std::sin(psi0), 0.0);
  const Vec3 side = sgn * Vec3(-std::sin(psi0), std::cos(psi0), 0.0);  // towards the turn centre
  const Vec3& a0 = p.p_W_start_m;
  const Vec3 a1 = a0 + V * t_straight_ * along;  // end of straight A
  const Vec3 b0 = a1 + 2.0 * R * side;           // start of straight B
  const Vec3 b1 = a0 + 2.0 * R * side;           // end of straight B
  if (tau < t_straight_) return straight(a0, 0, tau);
  tau -= t_straight_;
  if (tau < t_half_turn_) return turn(a1, psi0, tau);
  tau -= t_half_turn_;
  if (tau < t_straight_) return straight(b0, 1, tau);
  tau -= t_straight_;
  return turn(b1, psi0 + units::kPi, tau);
}

}  // namespace aar
