// Tests of aar/boom/model/boom_kinematics.hpp: coordinates, rates relative to the tanker, turns.
#include "aar/boom/model/boom_kinematics.hpp"

#include <gtest/gtest.h>

#include <random>

#include "aar/boom/model/boom_loads.hpp"
#include "support/boom_fixtures.hpp"

namespace aar::boom {
namespace {

using Eigen::AngleAxisd;
using test::ownship_with_uarrsi_at;
using test::still_tanker;

TEST(BoomKinematics, SignsOfTheCoordinates) {
  const BoomGeometry g;
  const TankerKinematics t = still_tanker();
  const Vec3 nominal = p_TP_nozzle(g, 0, 0, g.nominal_x_m);
  auto coords_with_ownship_moved = [&](const Vec3& d_W) {
    OwnshipKinematics o = ownship_with_uarrsi_at(g, nominal);
    o.p_W_m += d_W;
    return latched_coordinates(g, t, o);
  };
  // Down (+z W): the nozzle lower, more elevation, theta > 0.
  EXPECT_GT(coords_with_ownship_moved({0, 0, 0.5}).theta_rad, 0.0);
  EXPECT_GT(coords_with_ownship_moved({0, 0, 0.5}).elevation_rad, g.nominal_elevation_rad);
  // Right (+y W): psi > 0 and azimuth > 0.
  EXPECT_GT(coords_with_ownship_moved({0, 0.5, 0}).psi_rad, 0.0);
  EXPECT_GT(coords_with_ownship_moved({0, 0.5, 0}).azimuth_rad, 0.0);
  // Forward (+x W, towards the tanker): pushed in, x grows.
  EXPECT_GT(coords_with_ownship_moved({0.5, 0, 0}).x_m, g.nominal_x_m);
  // At the nominal point: zero angles, elevation 30 deg, length 14.5 m.
  const BoomCoordinates q0 = coords_with_ownship_moved(Vec3::Zero());
  EXPECT_NEAR(q0.theta_rad, 0.0, 1e-12);
  EXPECT_NEAR(q0.psi_rad, 0.0, 1e-12);
  EXPECT_NEAR(q0.length_m, 14.5, 1e-12);
  EXPECT_NEAR(q0.elevation_rad, 30 * kDeg, 1e-12);
}

TEST(BoomKinematics, InverseMapRecoversTheCoordinates) {
  BoomGeometry g;
  g.nominal_azimuth_rad = -4 * kDeg;
  for (double th : {-0.2, 0.0, 0.13}) {
    for (double ps : {-0.25, 0.0, 0.21}) {
      for (double x : {0.0, 2.5, 5.9}) {
        const BoomCoordinates q =
            coordinates_from_nozzle(g, p_TP_nozzle(g, th, ps, x), Vec3::Zero());
        EXPECT_NEAR(q.theta_rad, th, 1e-12);
        EXPECT_NEAR(q.psi_rad, ps, 1e-12);
        EXPECT_NEAR(q.x_m, x, 1e-12);
      }
    }
  }
}

TEST(BoomKinematics, AttitudeFromTheNozzleIsTheGimbalsAttitude) {
  // coordinates_from_nozzle builds R_TP_TR from the nozzle's components, not from its angles.
  // Against an independent construction (Eigen's active rotations: pitch about TP's y by +theta,
  // then yaw about the boom's z by -psi) at the angles it returns, over a wide range of nozzle
  // positions; a sine where a cosine belongs, or a sign, is off by far more than rounding.
  BoomGeometry g;
  g.nominal_azimuth_rad = 3 * kDeg;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    const double th = 1.2 * u(rng), ps = 1.4 * u(rng), x = 3.0 + 3.0 * u(rng);
    const BoomCoordinates q = coordinates_from_nozzle(g, p_TP_nozzle(g, th, ps, x), Vec3::Zero());
    ASSERT_NEAR(q.theta_rad, th, 1e-12);
    ASSERT_NEAR(q.psi_rad, ps, 1e-12);
    const Mat3 R_ind =
        (AngleAxisd(q.theta_rad, Vec3::UnitY()) * AngleAxisd(-q.psi_rad, Vec3::UnitZ()))
            .toRotationMatrix();
    EXPECT_LT((q.R_TP_TR - R_ind).cwiseAbs().maxCoeff(), 1e-14) << "case " << i;
    EXPECT_LT((q.R_TP_TR - R_TP_TR(q.theta_rad, q.psi_rad)).cwiseAbs().maxCoeff(), 1e-14);
  }
  // The boom along TP's y axis (psi = 90 deg), where the components leave theta undefined: a
  // proper rotation still, with its x axis from the nozzle to the pivot.
  const Vec3 p_side(0.0, 12.0, 0.0);
  const BoomCoordinates q = coordinates_from_nozzle(g, p_side, Vec3::Zero());
  EXPECT_TRUE(q.R_TP_TR.allFinite());
  EXPECT_LT((q.R_TP_TR.transpose() * q.R_TP_TR - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((q.R_TP_TR.col(0) + p_side / 12.0).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(BoomKinematics, RatesMatchCentralDifferencesInARotatingTanker) {
  // The tanker climbs, rolls and yaws; the ownship moves and rotates. The rates must equal central
  // differences of the coordinates along the trajectory (independent of the Jacobian used inside).
  const BoomGeometry g;
  auto at = [&](double t) {
    TankerKinematics tk;
    const Vec3 w_W(0.01, -0.02, 0.05);  // constant angular velocity in W
    tk.R_W_TB = AngleAxisd(w_W.norm() * t, w_W.normalized()).toRotationMatrix();
    tk.w_TB_radps = tk.R_W_TB.transpose() * w_W;
    tk.p_W_m = Vec3(200 * t, 3 * t * t, -1.0 * t);
    tk.v_W_mps = Vec3(200, 6 * t, -1.0);
    const Vec3 p_TB_nom = g.p_TB_pivot_m + R_TB_TP(g) * p_TP_nozzle(g, 0, 0, 2.5);
    // Ownship UARRSI wanders around the nominal point in TB, with its own rotation.
    const Vec3 d_TB(0.3 * std::sin(0.7 * t), 0.4 * std::sin(1.1 * t), -0.2 * std::cos(0.5 * t));
    const Vec3 w_OB(0.02, -0.03, 0.01);
    OwnshipKinematics o;
    const Mat3 A = AngleAxisd(0.05, Vec3::UnitY()).toRotationMatrix();
    const Mat3 B = AngleAxisd(w_OB.norm() * t, w_OB.normalized()).toRotationMatrix();
    o.R_W_OB = tk.R_W_TB * A * B;
    // Body rates of R_W_TB(t) A B(t): the tanker's rotation seen in OB plus the own spin.
    o.w_OB_radps = (A * B).transpose() * tk.w_TB_radps + w_OB;
    const Vec3 p_W_u = tk.p_W_m + tk.R_W_TB * (p_TB_nom + d_TB);
    o.p_W_m = p_W_u - o.R_W_OB * g.p_OB_uarrsi_m;
    return std::pair{tk, o};
  };
  // v of the CG: differentiate p_W numerically (not part of what is tested: the boom rates are).
  const double h = 1e-5;
  for (double t : {0.3, 1.7, 4.2}) {
    auto [tk, o] = at(t);
    o.v_W_mps = (at(t + h).second.p_W_m - at(t - h).second.p_W_m) / (2 * h);
    const BoomCoordinates q = latched_coordinates(g, tk, o);
    const BoomCoordinates qp = latched_coordinates(g, at(t + h).first, at(t + h).second);
    const BoomCoordinates qm = latched_coordinates(g, at(t - h).first, at(t - h).second);
    // Central differences: O(h^2) truncation ~1e-10 and rounding ~1e-16 * 10 / 1e-5 = 1e-10.
    constexpr double kTol = 1e-7;
    EXPECT_NEAR(q.theta_dot_radps, (qp.theta_rad - qm.theta_rad) / (2 * h), kTol);
    EXPECT_NEAR(q.psi_dot_radps, (qp.psi_rad - qm.psi_rad) / (2 * h), kTol);
    EXPECT_NEAR(q.x_dot_mps, (qp.x_m - qm.x_m) / (2 * h), kTol);
  }
}

// A tanker in a steady coordinated level turn, closed form: speed V, bank phi, turn rate
// w = g tan(phi) / V about W's z, heading chi = w t, R_W_TB = Rz(chi) Rx(phi), centre of the
// circle at (0, V/w, 0): p_W = (V/w) (sin chi, 1 - cos chi, 0), v_W = V (cos chi, sin chi, 0).
struct Turn {
  double V = 208.1, phi = 25 * kDeg, g0 = 9.80665;
  double w() const { return g0 * std::tan(phi) / V; }
  TankerKinematics at(double t) const {
    TankerKinematics k;
    const double chi = w() * t;
    k.R_W_TB = (AngleAxisd(chi, Vec3::UnitZ()) * AngleAxisd(phi, Vec3::UnitX())).toRotationMatrix();
    k.p_W_m = (V / w()) * Vec3(std::sin(chi), 1 - std::cos(chi), 0);
    k.v_W_mps = V * Vec3(std::cos(chi), std::sin(chi), 0);
    k.w_TB_radps = k.R_W_TB.transpose() * Vec3(0, 0, w());
    return k;
  }
};

// The ownship in exact formation: a fixed point and attitude in TB, carried by the tanker.
OwnshipKinematics in_formation(const TankerKinematics& k, const Vec3& p_TB_cg,
                               const Mat3& R_TB_OB) {
  OwnshipKinematics o;
  o.p_W_m = k.p_W_m + k.R_W_TB * p_TB_cg;
  o.v_W_mps = k.v_W_mps + k.R_W_TB * k.w_TB_radps.cross(p_TB_cg);
  o.R_W_OB = k.R_W_TB * R_TB_OB;
  o.w_OB_radps = R_TB_OB.transpose() * k.w_TB_radps;
  return o;
}

TEST(BoomKinematics, SteadyTurnInFormationGivesZeroRatesAndNoDamperLoad) {
  BoomParams p;
  p.tuning.K_rtheta_Nm_per_rad = 3e5;  // springs on, so the loads are not trivially zero
  p.tuning.K_rpsi_Nm_per_rad = 2e5;
  const BoomGeometry& g = p.geometry;
  const Turn turn;
  // Formation slightly off nominal (springs load), ownship pitched 2 deg, yawed 1 deg.
  const Mat3 R_TB_OB = (AngleAxisd(1 * kDeg, Vec3::UnitZ()) * AngleAxisd(2 * kDeg, Vec3::UnitY()))
                           .toRotationMatrix();
  const Vec3 p_TB_u = g.p_TB_pivot_m + R_TB_TP(g) * p_TP_nozzle(g, 0.03, -0.02, 3.1);
  const Vec3 p_TB_cg = p_TB_u - R_TB_OB * g.p_OB_uarrsi_m;
  BoomParams springs_only = p;
  springs_only.tuning.B_rtheta_Nms_per_rad = springs_only.tuning.B_rpsi_Nms_per_rad =
      springs_only.tuning.B_x_Ns_per_m = 0;
  for (double t : {0.0, 10.0, 77.0}) {
    const TankerKinematics k = turn.at(t);
    const OwnshipKinematics o = in_formation(k, p_TB_cg, R_TB_OB);
    const BoomLoads b = latched_loads(p, k, o);
    // Rates: rounding of ~200 m/s velocities divided by ~15 m: 1e-12 is ample.
    EXPECT_NEAR(b.coordinates.theta_dot_radps, 0.0, 1e-12);
    EXPECT_NEAR(b.coordinates.psi_dot_radps, 0.0, 1e-12);
    EXPECT_NEAR(b.coordinates.x_dot_mps, 0.0, 1e-11);
    const BoomLoads s = latched_loads(springs_only, k, o);
    EXPECT_LT((b.F_OB_N - s.F_OB_N).norm(), 1e-5);  // dampers add nothing (B ~1e6 x 1e-12)
    EXPECT_GT(s.F_OB_N.norm(), 1e3);                // and the springs do load
    // Teeth: an inertial (non-rotating) difference would see the nozzle moving at w x r.
    const Vec3 v_W_uarrsi = o.v_W_mps + o.R_W_OB * o.w_OB_radps.cross(g.p_OB_uarrsi_m);
    const Vec3 v_W_pivot = k.v_W_mps + k.R_W_TB * k.w_TB_radps.cross(g.p_TB_pivot_m);
    EXPECT_GT((v_W_uarrsi - v_W_pivot).norm(), 0.1);  // w r = 0.022 rad/s x 14.5 m
  }
}

}  // namespace
}  // namespace aar::boom
