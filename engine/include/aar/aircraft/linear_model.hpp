#pragma once
/// @file linear_model.hpp
/// Linearisation of the full nonlinear ownship model at a trim (numerical central-difference
/// Jacobian of aar/aircraft/flight_model.hpp, i.e. of the same load code the simulation runs), and
/// its modes named the classic way.
///
/// The alpha-dot derivatives make the model implicit: x' = f(x, u, alpha'), alpha' = c^T x' with
/// c = d(alpha)/dx. Linearised, dx' = A0 dx + a dalpha' + B0 du, so
/// dx' = (I - a c^T)^-1 (A0 dx + B0 du).

#include <complex>
#include <string>
#include <vector>

#include "aar/aircraft/flight_model.hpp"
#include "aar/aircraft/trim.hpp"

namespace aar {

struct LinearModel {
  Eigen::MatrixXd A;   ///< state matrix (aar/aircraft/flight_model.hpp state order)
  Eigen::MatrixXd B;   ///< input matrix, columns: elevator, aileron, rudder, stabiliser, throttle
  Eigen::VectorXd x0;  ///< trim state
  OwnshipControls u0;  ///< trim controls
  std::vector<std::string> state_names;
  std::vector<std::string> input_names;
};

/// The perturbation of the inputs as the B column order (elevator, aileron, rudder, stabiliser,
/// throttle).
Eigen::VectorXd control_vector(const OwnshipControls& du);

LinearModel linearise(const FlightModel& fm, const TrimResult& trim);

struct Mode {
  std::string name;  ///< "short period", "phugoid", "roll", "spiral", "Dutch roll", ...
  std::complex<double> eigenvalue;  ///< for a pair, the one with positive imaginary part [1/s]
  double wn_radps = 0.0;            ///< natural frequency |lambda|
  double zeta = 0.0;                ///< damping ratio -Re / |lambda|
  double period_s = 0.0;            ///< 2 pi / Im (0 for a real mode)
  double time_constant_s = 0.0;     ///< -1 / Re (negative for a divergent mode; 0 if Re = 0)
  bool oscillatory = false;
};

/// A mode with this name and eigenvalue: wn |lambda|, zeta -Re/|lambda|, period 2 pi/|Im| of a
/// pair, time constant -1/Re (0 for a neutral eigenvalue, |lambda| below 1e-4 1/s).
Mode mode_of(const std::string& name, std::complex<double> eigenvalue);

/// Eigenvalues of A, each named by the states its eigenvector moves (longitudinal u, w, q, theta;
/// lateral v, p, r, phi; engine spools; heading and position), see docs/ownship.md.
std::vector<Mode> modes(const LinearModel& lm);

std::string format_modes(const std::vector<Mode>& m);

}  // namespace aar
