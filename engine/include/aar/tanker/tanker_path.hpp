#pragma once
/// @file tanker_path.hpp
/// Prescribed tanker paths in closed form: straight and level, a steady coordinated turn, and a
/// racetrack (two straights joined by two 180-degree turns). Pure: `state(t)` is a function of the
/// parameters and t only, so any consumer (kinematic Bullet body, wake, boom, outputs) can evaluate
/// it at any instant and agree exactly.
///
/// The TB x axis is kept along the flight path (the tanker's angle of attack and sideslip are not
/// modelled: TB is the tanker's wind axes), so TB is reached from W by yaw psi (the track) and roll
/// phi (the bank), with zero pitch. Altitude is constant. See docs/tanker.md.

#include <cstdint>

#include "aar/core/frames.hpp"
#include "aar/tanker/tanker_state.hpp"

namespace aar {

/// Which closed-form path.
enum class TankerPathKind {
  kStraight,   ///< straight and level at constant speed and heading
  kTurn,       ///< constant bank, constant turn rate g tan(bank) / V, forever
  kRacetrack,  ///< straight, 180 deg turn, straight back, 180 deg turn, repeated
};

/// Parameters of a tanker path. SI; validated by `validate_tanker_path`.
struct TankerPathParams {
  TankerPathKind kind = TankerPathKind::kStraight;
  double speed_mps = 200.0;         ///< true airspeed = ground speed (no wind) [m/s], > 0
  Vec3 p_W_start_m = Vec3::Zero();  ///< TB origin at t = 0 [m], W (z = -altitude)
  double heading_rad = 0.0;         ///< track at t = 0 [rad] (0 north, pi/2 east)
  /// Bank angle [rad] of the turns, |bank| < 80 deg; > 0 banks right and turns right (heading
  /// increasing). Zero is allowed only for kStraight.
  double bank_rad = 0.0;
  double straight_length_m = 0.0;  ///< racetrack only: length of each straight [m], >= 0
  double gravity_mps2 = 9.80665;   ///< g of the coordinated-turn relation [m/s^2], > 0
};

/// Throws std::invalid_argument (programmer error: readers validate user input) if out of range.
void validate_tanker_path(const TankerPathParams& p);

/// Turn rate of a coordinated level turn [rad/s]: g tan(bank) / V (positive = heading increasing).
double coordinated_turn_rate(double speed_mps, double bank_rad, double gravity_mps2) noexcept;

class TankerPath {
 public:
  explicit TankerPath(const TankerPathParams& params);

  /// The tanker's state at time t [s] (any t; a racetrack repeats with `period_s()`).
  TankerState state(double t_s) const noexcept;

  const TankerPathParams& params() const { return params_; }
  /// Turn rate of the turning segments [rad/s] (0 for kStraight).
  double turn_rate_radps() const { return omega_; }
  /// Radius of the turning segments [m] (V / |omega|; infinite for kStraight).
  double turn_radius_m() const;
  /// Racetrack: duration of one straight and of one 180 deg turn, and of the whole circuit [s].
  double straight_time_s() const { return t_straight_; }
  double half_turn_time_s() const { return t_half_turn_; }
  double period_s() const { return 2.0 * (t_straight_ + t_half_turn_); }

 private:
  /// State on a straight starting at p0 on leg 0 (heading psi0) or 1 (psi0 + pi), after tau
  /// seconds.
  TankerState straight(const Vec3& p0, int leg, double tau) const noexcept;
  /// State on a turn entered at p0 with heading psi0, after tau seconds.
  TankerState turn(const Vec3& p0, double psi0, double tau) const noexcept;

  TankerPathParams params_;
  double omega_ = 0.0;
  double t_straight_ = 0.0;
  double t_half_turn_ = 0.0;
  /// The straights' direction of flight and attitude, for heading psi0 and psi0 + pi.
  struct Leg {
    Vec3 dir = Vec3::Zero();
    Mat3 R_W_TB = Mat3::Identity();
  };
  Leg legs_[2];
};

}  // namespace aar
