// Tests of aar/boom/model/boom_loads.hpp: the paper's section 3.3 loads, Table 2 as behaviour, the
// errata (tip-force mapping, moments), the ramp of section 3.4.
#include "aar/boom/model/boom_loads.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <string>

#include "support/boom_fixtures.hpp"

namespace aar::boom {
namespace {

using test::no_springs_or_dampers;
using test::ownship_with_uarrsi_at;
using test::still_tanker;

// ---- Table 2 as behaviour ----------------------------------------------------------------------
// The ownship is level behind a level tanker at rest, its UARRSI on the nominal nozzle point.
// For a K the ownship is displaced by 0.3 m; for a B it moves at 0.3 m/s; up, down, left, right,
// towards the tanker (forward) and away (aft). Only the parameter under test is non-zero.

enum class Kind { kDisplaced, kMoving };
const Vec3 kUp(0, 0, -1), kDown(0, 0, 1), kLeft(0, -1, 0), kRight(0, 1, 0), kFwd(1, 0, 0),
    kAft(-1, 0, 0);

Vec3 F_OB_for(const BoomParams& p, Kind kind, const Vec3& dir_W) {
  const BoomGeometry& g = p.geometry;
  OwnshipKinematics o = ownship_with_uarrsi_at(g, p_TP_nozzle(g, 0, 0, g.nominal_x_m));
  if (kind == Kind::kDisplaced) o.p_W_m += 0.3 * dir_W;
  if (kind == Kind::kMoving) o.v_W_mps = 0.3 * dir_W;
  return latched_loads(p, still_tanker(), o).F_OB_N;
}

BoomParams only(double BoomTuning::*field, double value) {
  BoomParams p = no_springs_or_dampers();
  p.tuning.*field = value;
  return p;
}

// Proportionality: the same case with the parameter doubled gives twice the force (rounding).
void expect_proportional(double BoomTuning::*field, Kind kind, const Vec3& dir) {
  const Vec3 F1 = F_OB_for(only(field, 1e5), kind, dir);
  const Vec3 F2 = F_OB_for(only(field, 2e5), kind, dir);
  EXPECT_LT((F2 - 2 * F1).norm(), 1e-12 * F2.norm());
}

TEST(Table2, KrthetaPushesBackToTheNominalCentreInHeave) {
  const auto f = &BoomTuning::K_rtheta_Nm_per_rad;
  EXPECT_GT(F_OB_for(only(f, 1e6), Kind::kDisplaced, kUp).z(), 100.0);     // up -> pushed down
  EXPECT_LT(F_OB_for(only(f, 1e6), Kind::kDisplaced, kDown).z(), -100.0);  // down -> pushed up
  expect_proportional(f, Kind::kDisplaced, kUp);
  expect_proportional(f, Kind::kDisplaced, kDown);
  // No sway force from a heave displacement.
  EXPECT_NEAR(F_OB_for(only(f, 1e6), Kind::kDisplaced, kUp).y(), 0.0, 1e-9);
}

TEST(Table2, BrthetaResistsHeaveMotion) {
  const auto f = &BoomTuning::B_rtheta_Nms_per_rad;
  EXPECT_GT(F_OB_for(only(f, 2e6), Kind::kMoving, kUp).z(), 100.0);
  EXPECT_LT(F_OB_for(only(f, 2e6), Kind::kMoving, kDown).z(), -100.0);
  expect_proportional(f, Kind::kMoving, kUp);
  expect_proportional(f, Kind::kMoving, kDown);
  // Resists: negative power for either direction.
  EXPECT_LT(F_OB_for(only(f, 2e6), Kind::kMoving, kUp).dot(kUp), 0.0);
  EXPECT_LT(F_OB_for(only(f, 2e6), Kind::kMoving, kDown).dot(kDown), 0.0);
}

TEST(Table2, KrpsiPushesBackToTheNominalCentreInSway) {
  const auto f = &BoomTuning::K_rpsi_Nm_per_rad;
  EXPECT_GT(F_OB_for(only(f, 1e6), Kind::kDisplaced, kLeft).y(), 100.0);    // left -> pushed right
  EXPECT_LT(F_OB_for(only(f, 1e6), Kind::kDisplaced, kRight).y(), -100.0);  // right -> left
  expect_proportional(f, Kind::kDisplaced, kLeft);
  expect_proportional(f, Kind::kDisplaced, kRight);
  // Almost no heave force: under the yaw y_TR turns by psi (0.02 rad here) towards x_TP, which is
  // 30 deg nose-up in OB: |F_z| = sin(psi) sin(30 deg) |F_y|.
  const Vec3 F = F_OB_for(only(f, 1e6), Kind::kDisplaced, kLeft);
  EXPECT_LT(std::abs(F.z()), 0.02 * std::abs(F.y()));
}

TEST(Table2, BrpsiResistsSwayMotion) {
  const auto f = &BoomTuning::B_rpsi_Nms_per_rad;
  EXPECT_GT(F_OB_for(only(f, 2e6), Kind::kMoving, kLeft).y(), 100.0);
  EXPECT_LT(F_OB_for(only(f, 2e6), Kind::kMoving, kRight).y(), -100.0);
  expect_proportional(f, Kind::kMoving, kLeft);
  expect_proportional(f, Kind::kMoving, kRight);
}

TEST(Table2, KxPushesTheOwnshipAwayFromTheTankerInSurge) {
  const auto f = &BoomTuning::K_x_N_per_m;
  // At the nominal point the telescope is pushed in by 2.5 m: it always pushes aft, and harder the
  // closer the ownship comes (towards the tanker), softer when it drops back.
  const double F_nominal = F_OB_for(only(f, 2e3), Kind::kDisplaced, Vec3::Zero()).x();
  const double F_fwd = F_OB_for(only(f, 2e3), Kind::kDisplaced, kFwd).x();
  const double F_aft = F_OB_for(only(f, 2e3), Kind::kDisplaced, kAft).x();
  EXPECT_LT(F_nominal, 0.0);
  EXPECT_LT(F_fwd, F_nominal);  // more push-back
  EXPECT_GT(F_aft, F_nominal);  // less
  EXPECT_LT(F_aft, 0.0);        // still away from the tanker
  // Closed form of the nominal case: K_x x0 along the boom, cos(30 deg) of it in surge.
  EXPECT_NEAR(F_nominal, -2e3 * 2.5 * std::cos(30 * kDeg), 1e-9);
  expect_proportional(f, Kind::kDisplaced, kFwd);
  expect_proportional(f, Kind::kDisplaced, kAft);
}

TEST(Table2, BxResistsSurgeMotion) {
  const auto f = &BoomTuning::B_x_Ns_per_m;
  EXPECT_LT(F_OB_for(only(f, 1.5e4), Kind::kMoving, kFwd).x(), -100.0);  // closing: pushed aft
  EXPECT_GT(F_OB_for(only(f, 1.5e4), Kind::kMoving, kAft).x(), 100.0);   // opening: pulled fwd
  expect_proportional(f, Kind::kMoving, kFwd);
  expect_proportional(f, Kind::kMoving, kAft);
}

TEST(Table2, EveryDamperDissipatesForAnyMotion) {
  // With only dampers, the power F . v of the boom on the ownship is never positive.
  BoomParams p = no_springs_or_dampers();
  p.tuning.B_rtheta_Nms_per_rad = p.tuning.B_rpsi_Nms_per_rad = 2e6;
  p.tuning.B_x_Ns_per_m = 1.5e4;
  for (const Vec3& d : {kUp, kDown, kLeft, kRight, kFwd, kAft, Vec3(0.3, -0.5, 0.8).normalized()}) {
    EXPECT_LT(F_OB_for(p, Kind::kMoving, d).dot(0.3 * d), 0.0);
  }
}

// ---- one case by hand --------------------------------------------------------------------------
TEST(BoomLoads, HandComputedCase) {
  // Default geometry (pivot (-24.5,0,0) TB, elevation 30 deg, theta_B -30 deg, UARRSI (10.8,0,-2)),
  // tanker at rest and level, ownship level with its UARRSI on the nominal point (theta = psi = 0,
  // x = 2.5 m, L = 14.5 m), moving at v_W = (0.1, 0.2, 0) m/s, no rotation.
  // K_rtheta 1e6, B_rtheta 2e6, K_rpsi 0, B_rpsi 2e6, K_x 2000, B_x 15000. c = cos 30, s = sin 30.
  //   v_TP = dcm_2(30 deg) v = (0.1 c, 0.2, 0.1 s) = (0.0866025403784, 0.2, 0.05); TR = TP here.
  //   x_dot = 0.0866025403784439, theta_dot = 0.05/14.5 = 0.00344827586207,
  //   psi_dot = 0.2/14.5 = 0.0137931034483
  //   tau_theta = -2e6 * 0.00344827586207 = -6896.55172413793
  //   tau_psi   = -2e6 * 0.0137931034483  = -27586.2068965517
  //   F_x = -2000 * 2.5 - 15000 * 0.0866025403784 = -6299.03810567666
  //   F_TR = (F_x, tau_psi/14.5, tau_theta/14.5) = (-6299.03810567666, -1902.49702734840,
  //          -475.624256837099)
  //   R_OR_TR = dcm_2(30 deg) dcm_2(30 deg)^T = I, so F_OR = F_TR
  //   F_OB = dcm_2(-30 deg) F_OR = (c Fx + s Fz, Fy, -s Fx + c Fz)
  //        = (-5692.93914734074, -1902.49702734840, 2737.61636376131)
  //   M_OB = r x F_OB = (-r_z F_y, r_z F_x - r_x F_z, r_x F_y)
  //        = (-3804.99405469679, -18180.3784339406, -20546.9678953627)
  BoomParams p;
  p.tuning.K_rtheta_Nm_per_rad = 1e6;
  p.tuning.B_rtheta_Nms_per_rad = 2e6;
  p.tuning.K_rpsi_Nm_per_rad = 0;
  p.tuning.B_rpsi_Nms_per_rad = 2e6;
  p.tuning.K_x_N_per_m = 2000;
  p.tuning.B_x_Ns_per_m = 15000;
  const BoomGeometry& g = p.geometry;
  const OwnshipKinematics o =
      ownship_with_uarrsi_at(g, p_TP_nozzle(g, 0, 0, 2.5), Vec3(0.1, 0.2, 0.0));
  const BoomLoads b = latched_loads(p, still_tanker(), o);
  // Absolute 1e-9 in SI units on values up to 2e4: the hand numbers carry 15-16 digits, so only
  // rounding (a few 1e-12) separates them from the code.
  constexpr double kTol = 1e-9;
  auto near = [&](double got, double want) { EXPECT_NEAR(got, want, kTol); };
  near(b.coordinates.x_dot_mps, 0.08660254037844388);
  near(b.coordinates.theta_dot_radps, 0.003448275862068965);
  near(b.coordinates.psi_dot_radps, 0.013793103448275864);
  near(b.generalised.tau_theta_Nm, -6896.55172413793);
  near(b.generalised.tau_psi_Nm, -27586.20689655173);
  near(b.generalised.F_x_N, -6299.038105676658);
  near(b.F_TR_N.x(), -6299.038105676658);
  near(b.F_TR_N.y(), -1902.497027348395);
  near(b.F_TR_N.z(), -475.62425683709864);
  near(b.F_OB_N.x(), -5692.939147340743);
  near(b.F_OB_N.y(), -1902.497027348395);
  near(b.F_OB_N.z(), 2737.6163637613067);
  near(b.M_OB_Nm.x(), -3804.99405469679);
  near(b.M_OB_Nm.y(), -18180.378433940627);
  near(b.M_OB_Nm.z(), -20546.967895362668);
}

// ---- errata
// --------------------------------------------------------------------------------------
TEST(BoomLoads, PaperAndExactMomentsDifferByTheErrataTerms) {
  // UARRSI 2 m above the CG (r_z = -2). A generic latched state with a side force.
  BoomParams p;
  p.tuning.K_rpsi_Nm_per_rad = 4e6;
  p.tuning.K_rtheta_Nm_per_rad = 2e5;
  const BoomGeometry& g = p.geometry;
  const OwnshipKinematics o =
      ownship_with_uarrsi_at(g, p_TP_nozzle(g, 0.04, 0.06, 3.0), Vec3(0.2, -0.1, 0.05));
  BoomParams paper = p;
  paper.options.moment_model = MomentModel::kPaper;
  const BoomLoads e = latched_loads(p, still_tanker(), o);
  const BoomLoads q = latched_loads(paper, still_tanker(), o);
  EXPECT_EQ(e.F_OB_N, q.F_OB_N);  // the force is the same
  const Vec3 r = g.p_OB_uarrsi_m;
  const double Fy = e.F_OB_N.y();
  ASSERT_GT(std::abs(Fy), 1000.0);
  const Vec3 diff = e.M_OB_Nm - q.M_OB_Nm;
  constexpr double kTol = 1e-9;                    // N m on moments of 1e4..1e5: rounding
  EXPECT_NEAR(q.M_OB_Nm.x(), 0.0, 0.0);            // the paper's M_x = 0
  EXPECT_NEAR(diff.x(), -r.z() * Fy, kTol * 1e5);  // the missing roll moment
  EXPECT_NEAR(diff.y(), 0.0, kTol * 1e5);          // pitch agrees
  EXPECT_NEAR(diff.z(), (r.x() - std::hypot(r.x(), r.z())) * Fy, kTol * 1e5);  // yaw arm
  // In numbers: r_z = -2 m, so the roll term is 2 F_y; the yaw arm is 10.8 vs 10.9836 m.
  EXPECT_NEAR(diff.x(), 2.0 * Fy, kTol * 1e5);
  EXPECT_NEAR(diff.z(), (10.8 - 10.983624174196786) * Fy, kTol * 1e5);
}

TEST(BoomLoads, ExactTipForceIsTheInverseTransposeOfANumericalJacobian) {
  // J = d p_TP / d(theta, psi, x) by central differences of the forward map; the exact option
  // must satisfy J^T F_TP = (tau_theta, tau_psi, F_x), the paper's form only at psi = 0.
  BoomParams p;
  p.tuning.K_rtheta_Nm_per_rad = 3e5;
  p.tuning.K_rpsi_Nm_per_rad = 4e5;
  p.options.tip_force_model = TipForceModel::kExact;
  const BoomGeometry& g = p.geometry;
  const double th = 0.08, ps = 0.2, x = 2.0, h = 1e-6;
  Eigen::Matrix3d J;
  J.col(0) = (p_TP_nozzle(g, th + h, ps, x) - p_TP_nozzle(g, th - h, ps, x)) / (2 * h);
  J.col(1) = (p_TP_nozzle(g, th, ps + h, x) - p_TP_nozzle(g, th, ps - h, x)) / (2 * h);
  J.col(2) = (p_TP_nozzle(g, th, ps, x + h) - p_TP_nozzle(g, th, ps, x - h)) / (2 * h);
  const BoomCoordinates q = coordinates_from_nozzle(g, p_TP_nozzle(g, th, ps, x), Vec3::Zero());
  const GeneralisedForces gf = generalised_forces(p, q);
  const Vec3 F_TP = q.R_TP_TR * F_TR_from_generalised(p, q, gf);
  const Vec3 tau(gf.tau_theta_Nm, gf.tau_psi_Nm, gf.F_x_N);
  EXPECT_LT((J.transpose() * F_TP - tau).norm(), 1e-6 * tau.norm());  // difference error 1e-10
  // The paper's form is off by exactly cos(psi) in F_TRz.
  BoomParams paper = p;
  paper.options.tip_force_model = TipForceModel::kPaper;
  const Vec3 F_paper = F_TR_from_generalised(paper, q, gf);
  const Vec3 F_exact = F_TR_from_generalised(p, q, gf);
  EXPECT_NEAR(F_paper.z(), F_exact.z() * std::cos(ps), 1e-9);
  EXPECT_EQ(F_paper.y(), F_exact.y());
}

// The power identity of a massless boom: the nozzle force's power on the UARRSI's velocity
// relative to the tanker equals tau_theta theta_dot + tau_psi psi_dot + F_x x_dot. It holds for
// every option combination that claims exactness (exact tip forces, with either length model and
// either moment model: the exact mapping uses the current length whatever d_b says), for random
// states of a moving, turning tanker and ownship. The force is taken as the ownship gets it (F_OB,
// through the whole frame chain) and the relative velocity is worked out here from the bodies'
// states; only the generalised side uses the model's coordinates and rates.
TEST(BoomLoads, ExactTipForcesDeliverTheGeneralisedPower) {
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto vec = [&](double scale) -> Vec3 { return Vec3(u(rng), u(rng), u(rng)) * scale; };
  auto rotation = [&](double max_angle_rad) -> Mat3 {
    return Eigen::AngleAxisd(max_angle_rad * u(rng), vec(1.0).normalized()).toRotationMatrix();
  };
  int paper_misses = 0;
  for (int i = 0; i < 400; ++i) {
    BoomParams p;
    p.tuning.K_rtheta_Nm_per_rad = 3e5;
    p.tuning.K_rpsi_Nm_per_rad = 2e5;
    p.options.tip_force_model = TipForceModel::kExact;
    p.options.length_model = i % 2 ? LengthModel::kConstant : LengthModel::kCurrent;
    p.options.constant_length_m = 12.0;  // far from every length below: a wrong lever shows
    p.options.moment_model = (i / 2) % 2 ? MomentModel::kPaper : MomentModel::kExact;
    const BoomGeometry& g = p.geometry;
    TankerKinematics t;
    t.p_W_m = vec(1000.0);
    t.v_W_mps = Vec3(200, 0, 0) + vec(20.0);
    t.R_W_TB = rotation(kPi);
    t.w_TB_radps = vec(0.05);
    const Vec3 p_TP = p_TP_nozzle(g, 0.15 * u(rng), 0.25 * u(rng), 3.0 + 2.5 * u(rng));
    OwnshipKinematics o;
    o.R_W_OB = t.R_W_TB * rotation(0.3);
    o.p_W_m =
        t.p_W_m + t.R_W_TB * (g.p_TB_pivot_m + R_TB_TP(g) * p_TP) - o.R_W_OB * g.p_OB_uarrsi_m;
    o.v_W_mps = t.v_W_mps + vec(3.0);
    o.w_OB_radps = vec(0.1);
    const BoomLoads L = latched_loads(p, t, o);
    // The UARRSI's velocity relative to the tanker frame, in TB.
    const Vec3 r_W = o.p_W_m + o.R_W_OB * g.p_OB_uarrsi_m - t.p_W_m;
    const Vec3 v_W = o.v_W_mps + o.R_W_OB * o.w_OB_radps.cross(g.p_OB_uarrsi_m) - t.v_W_mps;
    const Vec3 r_TB = t.R_W_TB.transpose() * r_W;
    const Vec3 v_TB = t.R_W_TB.transpose() * v_W - t.w_TB_radps.cross(r_TB);
    const Vec3 F_TB = t.R_W_TB.transpose() * o.R_W_OB * L.F_OB_N;
    const double P_tip_W = F_TB.dot(v_TB);
    const BoomCoordinates& q = L.coordinates;
    const GeneralisedForces& gf = L.generalised;
    const double P_gen_W = gf.tau_theta_Nm * q.theta_dot_radps + gf.tau_psi_Nm * q.psi_dot_radps +
                           gf.F_x_N * q.x_dot_mps;
    // Rounding of a few products of ~1e5 N and ~1 m/s: 1e-9 of |F| |v| is ample.
    const double scale = F_TB.norm() * v_TB.norm();
    EXPECT_NEAR(P_tip_W, P_gen_W, 1e-9 * scale) << "case " << i;
    // Teeth: the paper's mapping (tau / d_b) misses the identity once psi and tau_theta are
    // not both small.
    BoomParams paper = p;
    paper.options.tip_force_model = TipForceModel::kPaper;
    const Vec3 F_paper_TB = t.R_W_TB.transpose() * o.R_W_OB * latched_loads(paper, t, o).F_OB_N;
    if (std::abs(F_paper_TB.dot(v_TB) - P_gen_W) > 1e-6 * scale) ++paper_misses;
  }
  EXPECT_GT(paper_misses, 300);
}

TEST(BoomLoads, LeverLengthCurrentOrConstant) {
  BoomParams p;
  p.tuning.K_rtheta_Nm_per_rad = 1e6;
  const BoomCoordinates q =
      coordinates_from_nozzle(p.geometry, p_TP_nozzle(p.geometry, 0.1, 0, 4.0), Vec3::Zero());
  EXPECT_NEAR(lever_length(p, q), 13.0, 1e-12);  // L = 17 - 4
  EXPECT_NEAR(F_TR_from_generalised(p, q, generalised_forces(p, q)).z(), -1e6 * 0.1 / 13.0, 1e-9);
  p.options.length_model = LengthModel::kConstant;
  p.options.constant_length_m = 14.5;
  EXPECT_NEAR(F_TR_from_generalised(p, q, generalised_forces(p, q)).z(), -1e6 * 0.1 / 14.5, 1e-9);
}

// ---- ramp (section 3.4) ------------------------------------------------------------------------
TEST(Ramp, FromInitToOneOverTRmp) {
  EXPECT_EQ(ramp(0.25, 2.0, -0.1), 0.0);
  EXPECT_DOUBLE_EQ(ramp(0.25, 2.0, 0.0), 0.25);
  EXPECT_DOUBLE_EQ(ramp(0.25, 2.0, 1.0), (0.25 + 1.0) / 2);
  EXPECT_DOUBLE_EQ(ramp(0.25, 2.0, 0.5), 0.25 + 0.75 * 0.25);
  EXPECT_EQ(ramp(0.25, 2.0, 2.0), 1.0);
  EXPECT_EQ(ramp(0.25, 2.0, 50.0), 1.0);
  EXPECT_EQ(ramp(0.4, 0.0, 0.0), 1.0);  // no ramp
}

// ---- the geometry's rotations, worked out once --------------------------------------------------

// An off-nominal geometry (azimuth, another elevation and theta_B), a moving tanker in a turn and
// a moving, rolled ownship off the nominal nozzle point: nothing is zero that could hide an error.
struct OffNominal {
  BoomParams p;
  TankerKinematics t;
  OwnshipKinematics o;
};
OffNominal off_nominal(MomentModel moments) {
  OffNominal c;
  c.p.geometry.nominal_elevation_rad = 27.0 * kDeg;
  c.p.geometry.nominal_azimuth_rad = 4.0 * kDeg;
  c.p.geometry.theta_B_rad = -33.0 * kDeg;
  c.p.options.moment_model = moments;
  c.t.R_W_TB = dcm_321(0.3, 0.02, 0.25).transpose();
  c.t.v_W_mps = c.t.R_W_TB * Vec3(150.0, 0.0, 0.0);
  c.t.w_TB_radps = Vec3(0.0, 0.01, 0.04);
  const Mat3 R_W_OB = c.t.R_W_TB * dcm_321(0.01, -0.03, 0.05).transpose();
  c.o = ownship_with_uarrsi_at(c.p.geometry, p_TP_nozzle(c.p.geometry, 0.04, -0.03, 3.1),
                               c.t.v_W_mps + Vec3(0.2, -0.1, 0.3), R_W_OB, Vec3(0.01, 0.02, -0.01));
  return c;
}

TEST(GeometryRotations, AreTheNominalBoomFrameAndThePapersR2Prime) {
  BoomGeometry g;
  g.nominal_elevation_rad = 27.0 * kDeg;
  g.nominal_azimuth_rad = 4.0 * kDeg;
  g.theta_B_rad = -33.0 * kDeg;
  const GeometryRotations rot = geometry_rotations(g);
  // TP's x axis points up the nominal boom, from the nozzle to the pivot: forward, up (-z in TB)
  // and, with the nozzle to the right, to the left (-y):
  // (cos el cos az, -cos el sin az, -sin el) in TB components.
  const double el = g.nominal_elevation_rad, az = g.nominal_azimuth_rad;
  const Vec3 x_TP(std::cos(el) * std::cos(az), -std::cos(el) * std::sin(az), -std::sin(el));
  EXPECT_LT((rot.R_TB_TP.col(0) - x_TP).norm(), 1e-15);
  // TP's y is the tanker's lateral axis turned by the azimuth: no vertical part.
  EXPECT_LT((rot.R_TB_TP.col(1) - Vec3(std::sin(az), std::cos(az), 0.0)).norm(), 1e-15);
  EXPECT_LT((rot.R_TB_TP.transpose() * rot.R_TB_TP - Mat3::Identity()).norm(), 1e-15);
  // R_OB_OR = R2'(theta_B) = dcm_2(theta_B) = [[c,0,-s],[0,1,0],[s,0,c]].
  const double c = std::cos(g.theta_B_rad), s = std::sin(g.theta_B_rad);
  Mat3 R2;
  R2 << c, 0, -s, 0, 1, 0, s, 0, c;
  EXPECT_EQ(rot.R_OB_OR, R2);
}

// The overloads taking the rotations are what AnalyticalBoom runs every substep; those taking only
// the geometry are what the tests above check against closed forms. They must agree exactly, or
// the substep would run a model the tests do not check.
TEST(GeometryRotations, OverloadsGiveBitForBitTheSameLoads) {
  for (MomentModel m : {MomentModel::kExact, MomentModel::kPaper}) {
    const OffNominal c = off_nominal(m);
    const GeometryRotations rot = geometry_rotations(c.p.geometry);
    const BoomLoads a = latched_loads(c.p, c.t, c.o);
    const BoomLoads b = latched_loads(c.p, rot, c.t, c.o);
    ASSERT_GT(a.F_OB_N.norm(), 1e3);  // a real load, not zero == zero
    EXPECT_EQ(a.F_OB_N, b.F_OB_N);
    EXPECT_EQ(a.M_OB_Nm, b.M_OB_Nm);
    EXPECT_EQ(a.R_OR_TR, b.R_OR_TR);
    EXPECT_EQ(a.coordinates.theta_rad, b.coordinates.theta_rad);
    EXPECT_EQ(a.coordinates.psi_dot_radps, b.coordinates.psi_dot_radps);
    EXPECT_EQ(a.coordinates.elevation_rad, b.coordinates.elevation_rad);
    EXPECT_EQ(a.coordinates.azimuth_rad, b.coordinates.azimuth_rad);
    EXPECT_EQ(M_OB_paper(c.p.geometry, a.F_OR_N), M_OB_paper(c.p.geometry, rot, a.F_OR_N));
    // And a boom whose rotations belong to another geometry does differ (the rotations are used).
    BoomGeometry other = c.p.geometry;
    other.nominal_azimuth_rad = 0.0;
    const BoomLoads wrong = latched_loads(c.p, geometry_rotations(other), c.t, c.o);
    EXPECT_GT((wrong.F_OB_N - a.F_OB_N).norm(), 1.0);
  }
}

}  // namespace
}  // namespace aar::boom
