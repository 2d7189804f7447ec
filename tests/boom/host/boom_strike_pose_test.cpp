// Tests of aar::boom::pose_from_coordinates (aar/boom/host/boom_collision.hpp): where the strike
// detection puts the analytical boom's mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "aar/boom/host/analytical_boom_action.hpp"
#include "aar/boom/host/boom_collision.hpp"
#include "aar/boom/model/boom_loads.hpp"
#include "aar/dynamics/bullet_conversions.hpp"
#include "support/boom_fixtures.hpp"

namespace aar::boom {
namespace {

using Eigen::AngleAxisd;

// The mesh's nozzle (BB: the pivot-to-nozzle direction is -x) in W for a pose.
Vec3 nozzle_W(const BoomPoseW& pose, const BoomGeometry& g) {
  return pose.p_W_pivot_m + pose.R_W_BB * Vec3(-(g.full_length_m - pose.x_m), 0.0, 0.0);
}

TankerState tanker_somewhere() {
  TankerState T;
  T.p_W_m = Vec3(1200.0, -300.0, -7000.0);
  T.v_W_mps = Vec3(180.0, 40.0, 0.0);
  T.R_W_TB = (AngleAxisd(0.4, Vec3::UnitZ()) * AngleAxisd(0.03, Vec3::UnitY()) *
              AngleAxisd(0.2, Vec3::UnitX()))
                 .toRotationMatrix();
  T.w_TB_radps = Vec3(0.0, 0.001, 0.02);
  return T;
}

TEST(BoomStrikePose, TheMeshsNozzleIsAtTheLatchedUarrsi) {
  // Latched, the analytical nozzle is the UARRSI: the strike detection's boom must end there, for
  // boom angles off nominal and a nominal azimuth off zero.
  const TankerState T = tanker_somewhere();
  for (double azimuth0_deg : {0.0, 6.0}) {
    BoomGeometry g;
    g.nominal_azimuth_rad = azimuth0_deg * kDeg;
    for (double psi_deg : {-5.0, 0.0, 5.0}) {
      for (double theta_deg : {-4.0, 3.0}) {
        const TankerKinematics t = to_kinematics(T);
        OwnshipKinematics o;
        o.R_W_OB = T.R_W_TB * AngleAxisd(0.05, Vec3::UnitY()).toRotationMatrix();
        const Vec3 p_TB_u =
            g.p_TB_pivot_m + R_TB_TP(g) * p_TP_nozzle(g, theta_deg * kDeg, psi_deg * kDeg, 2.0);
        const Vec3 p_W_u = T.p_W_point(p_TB_u);
        o.p_W_m = p_W_u - o.R_W_OB * g.p_OB_uarrsi_m;
        o.v_W_mps = T.v_W_mps;
        const BoomCoordinates q = latched_coordinates(g, t, o);
        const BoomPoseW pose = pose_from_coordinates(T, R_TB_TP(g), g.p_TB_pivot_m, q);
        EXPECT_LT((nozzle_W(pose, g) - p_W_u).norm(), 1e-9)
            << "azimuth0 " << azimuth0_deg << " psi " << psi_deg << " theta " << theta_deg;
        EXPECT_LT((pose.R_W_BB.transpose() * pose.R_W_BB - Mat3::Identity()).cwiseAbs().maxCoeff(),
                  1e-14);
        EXPECT_LT((pose.p_W_pivot_m - T.p_W_point(g.p_TB_pivot_m)).norm(), 1e-9);
        EXPECT_NEAR(pose.x_m, 2.0, 1e-9);
        // The mesh's BB axes are the boom's TR axes at the coordinates.
        EXPECT_LT((T.R_W_TB.transpose() * pose.R_W_BB - R_TB_TR(g, q.theta_rad, q.psi_rad))
                      .cwiseAbs()
                      .maxCoeff(),
                  1e-12);
      }
    }
  }
}

TEST(BoomStrikePose, VelocitiesAreTheTankersAtThePivot) {
  // The pivot moves with the tanker (v + w x r, the rate in W) and the telescope by x_dot.
  const TankerState T = tanker_somewhere();
  const BoomGeometry g;
  BoomCoordinates q = free_coordinates(g);
  q.x_dot_mps = 0.3;
  const BoomPoseW pose = pose_from_coordinates(T, R_TB_TP(g), g.p_TB_pivot_m, q);
  const Vec3 w_W = T.R_W_TB * T.w_TB_radps;
  EXPECT_LT((pose.w_W_radps - w_W).norm(), 1e-15);
  const Vec3 r_W = T.R_W_TB * g.p_TB_pivot_m;
  EXPECT_LT((pose.v_W_pivot_mps - (T.v_W_mps + w_W.cross(r_W))).norm(), 1e-12);
  EXPECT_EQ(pose.x_dot_mps, 0.3);
}

TEST(BoomStrikeClearance, RotationChordIsTwiceTheSineOfHalfTheAngle) {
  // The clearance check bounds how far a part turned by the chord 2 sin(angle / 2) r. Against
  // axis-angle rotations between two random orientations: small angles (where a trace formula
  // would lose digits), large ones, and a half turn (chord 2).
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double angle : {1e-9, 1e-4, 0.02, 0.7, 2.0, 3.0, kPi}) {
    for (int i = 0; i < 20; ++i) {
      const Mat3 R_b = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
      const Vec3 axis = Vec3(u(rng), u(rng), u(rng)).normalized();
      const Mat3 R_a = AngleAxisd(angle, axis).toRotationMatrix() * R_b;
      const double chord = rotation_chord(to_bt_matrix(R_a), to_bt_matrix(R_b));
      EXPECT_NEAR(chord, 2.0 * std::sin(0.5 * angle), 1e-15 + 1e-12 * angle) << angle;
      // The farthest a unit vector moves: reached on the plane normal to the axis.
      const Vec3 in_plane = axis.unitOrthogonal();
      EXPECT_NEAR(((R_a - R_b) * (R_b.transpose() * in_plane)).norm(), chord, 1e-12);
    }
  }
  EXPECT_EQ(rotation_chord(to_bt_matrix(Mat3::Identity()), to_bt_matrix(Mat3::Identity())), 0.0);
}

}  // namespace
}  // namespace aar::boom
