// Tests of aar/boom/host/boom_strike.hpp: the boom mesh's parts, and the strike monitor on the
// E-7A and boom meshes' hulls, with bodies placed by hand in an aar::World.
#include "aar/boom/host/boom_strike.hpp"

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "aar/boom/host/boom_mesh.hpp"
#include "aar/dynamics/bullet_conversions.hpp"
#include "aar/dynamics/world.hpp"
#include "support/boom_fixtures.hpp"
#include "support/test_support.hpp"

namespace aar::test {
namespace {

using namespace aar::boom;

constexpr double kDeg = std::numbers::pi / 180.0;

std::string asset(const std::string& name) {
  return source_path("assets/meshes/" + name).string();
}

TEST(BoomMeshParts, TubeTelescopeAndNozzleByName) {
  const MeshAsset boom = load_boom_mesh(asset("arbs_boom.glb"));
  EXPECT_EQ(boom_tube_parts(boom),
            (std::vector<std::string>{"tube", "ruddevator_left", "ruddevator_right"}));
  EXPECT_EQ(boom_telescope_parts(boom), (std::vector<std::string>{"telescope"}));
  EXPECT_EQ(boom_nozzle_parts(boom), (std::vector<std::string>{"nozzle_head"}));
}

/// An ownship (E-7A mesh hulls, full inertia with Ixz so that R_OB_P is not the identity) and the
/// boom's tube and telescope as collision objects placed by hand, in a World without gravity.
struct StrikeRig {
  World world{WorldParams{1.0 / 240.0, 0.0}};
  MeshAsset own = load_ownship_mesh(asset("e7a.glb"));
  MeshAsset boom = load_boom_mesh(asset("arbs_boom.glb"));
  BoomMeshGeometry bg = boom_geometry(boom);
  MeshCompoundShape* own_shape = nullptr;
  RigidBody* body = nullptr;
  std::unique_ptr<MeshCompoundShape> tube_shape, tele_shape, nozzle_shape;
  btCollisionObject tube, tele, nozzle;
  EventLog log;
  std::unique_ptr<BoomStrikeMonitor> monitor;
  Mat3 R_P_OB;

  explicit StrikeRig(const RigidBodyState& s) {
    const MassProperties mp = aar::test::e7a_reference_mass();
    R_P_OB = principal_axes(mp.inertia_OB()).R_OB_P.transpose();
    auto shape = make_hull_compound(own, {}, R_P_OB);
    own_shape = shape.get();
    body = &world.add_body(std::make_unique<RigidBody>(mp, s, std::move(shape)), true);
    set_collision_group(world.bullet(), body->bullet(), kCollisionOwnship);
    tube_shape = make_hull_compound(boom, boom_tube_parts(boom));
    tele_shape = make_hull_compound(boom, boom_telescope_parts(boom), Mat3::Identity(),
                                    bg.p_BB_telescope_root);
    nozzle_shape =
        make_hull_compound(boom, boom_nozzle_parts(boom), Mat3::Identity(), bg.p_BB_telescope_root);
    tube.setCollisionShape(tube_shape.get());
    tele.setCollisionShape(tele_shape.get());
    nozzle.setCollisionShape(nozzle_shape.get());
    add_collision_object(world.bullet(), tube, kCollisionBoomTube);
    add_collision_object(world.bullet(), tele, kCollisionBoomTelescope);
    add_collision_object(world.bullet(), nozzle, kCollisionBoomTelescope);
    // The nozzle head's tip in its object's axes (origin at telescope_root).
    const Vec3 tip = bg.p_BB_nozzle - bg.p_BB_telescope_root;
    monitor = std::make_unique<BoomStrikeMonitor>(
        world.bullet(), body->bullet(), own_shape, R_P_OB * ownship_geometry(own).p_OB_uarrsi,
        std::vector<BoomPartObject>{{"tube", &tube},
                                    {"telescope", &tele},
                                    {"nozzle", &nozzle, tip, shape_reach(*nozzle_shape, tip)}},
        &log);
    world.add_observer(monitor.get());
  }
  ~StrikeRig() {
    world.remove_observer(monitor.get());
    world.bullet().removeCollisionObject(&tube);
    world.bullet().removeCollisionObject(&tele);
    world.bullet().removeCollisionObject(&nozzle);
  }
  /// Places the boom (tanker level, heading north) with its pivot at p_W_pivot.
  void place_boom(const Vec3& p_W_pivot, double elevation, double azimuth, double retraction_m) {
    const Mat3 R_W_BB = boom::test::nominal_attitude_TB(
        elevation, azimuth);  // tanker level, heading north: R_W_TB = I
    tube.setWorldTransform(to_bt_transform(R_W_BB, p_W_pivot));
    tele.setWorldTransform(to_bt_transform(
        R_W_BB, p_W_pivot + R_W_BB * (bg.p_BB_telescope_root + Vec3(retraction_m, 0, 0))));
    nozzle.setWorldTransform(tele.getWorldTransform());
    world.bullet().updateAabbs();
  }
  /// Pivot position that puts the nozzle at p_W_nozzle.
  Vec3 pivot_for_nozzle(const Vec3& p_W_nozzle, double e, double a, double x) const {
    return p_W_nozzle - boom::test::nominal_nozzle_from_pivot_TB(e, a, bg.length_full_m - x);
  }
};

TEST(BoomStrike, NozzleAtTheReceptacleIsNoStrike) {
  StrikeRig rig(RigidBodyState{});
  // Normal contact: 30 deg elevation, 2.5 m retracted (14.5 m), nozzle exactly at the UARRSI.
  const Vec3 uarrsi = ownship_geometry(rig.own).p_OB_uarrsi;
  rig.place_boom(rig.pivot_for_nozzle(uarrsi, 30 * kDeg, 0.0, 2.5), 30 * kDeg, 0.0, 2.5);
  rig.world.step_substeps(1);
  // Not vacuous: the nozzle does touch the crown, inside the receptacle radius.
  EXPECT_GT(rig.monitor->receptacle_contacts(), 0);
  // And then the nozzle head is parked (wholly inside the radius: nothing it touches can count).
  EXPECT_TRUE(rig.monitor->parked(2));
  EXPECT_FALSE(rig.monitor->parked(1));
  rig.world.step_substeps(24);
  EXPECT_TRUE(rig.monitor->strikes().empty());
  EXPECT_FALSE(rig.monitor->striking());
  EXPECT_EQ(rig.log.count("boom_strike"), 0);
}

TEST(BoomStrike, TubeThroughTheFuselageIsAStrike) {
  StrikeRig rig(RigidBodyState{});
  // The tube's middle (4.75 m from the pivot) on the fuselage axis at x = 0, 10.8 m behind the
  // receptacle: the tube crosses the crown far from it.
  const double e = 30 * kDeg;
  const Vec3 pivot = Vec3::Zero() - boom::test::nominal_nozzle_from_pivot_TB(e, 0.0, 4.75);
  rig.place_boom(pivot, e, 0.0, 0.0);
  rig.world.step_substeps(2);
  ASSERT_FALSE(rig.monitor->strikes().empty());
  const BoomStrike& s = rig.monitor->strikes().front();
  EXPECT_EQ(s.part, "tube");
  EXPECT_EQ(s.ownship_part, "fuselage");
  EXPECT_GT(s.distance_to_uarrsi_m, 1.0);
  EXPECT_DOUBLE_EQ(s.t_s, 0.0);  // found in the state at the start of the first substep
  EXPECT_LT(std::abs(s.p_W_contact_m.y()), 3.76 / 2 + 0.05);  // on the fuselage
  EXPECT_TRUE(rig.monitor->striking());
  // One event per contact episode, not one per substep.
  EXPECT_EQ(rig.log.count("boom_strike", "tube"), 1);
  EXPECT_EQ(rig.log.events().front().event, "boom_strike");
  EXPECT_NE(rig.log.events().front().details.find("ownship_part=fuselage"), std::string::npos);
}

// The reduced-rate check: while inactive no boom pair is tested (no manifold point, no strike);
// the first active substep finds the strike.
TEST(BoomStrike, AnInactiveMonitorTestsNothingUntilSwitchedOn) {
  StrikeRig rig(RigidBodyState{});
  const double e = 30 * kDeg;
  rig.place_boom(Vec3::Zero() - boom::test::nominal_nozzle_from_pivot_TB(e, 0.0, 4.75), e, 0.0,
                 0.0);
  rig.monitor->set_active(false);
  rig.world.step_substeps(3);
  EXPECT_TRUE(rig.monitor->strikes().empty());
  EXPECT_EQ(rig.monitor->receptacle_contacts(), 0);
  rig.monitor->set_active(true);
  rig.world.step_substeps(1);
  const std::size_t n = rig.monitor->strikes().size();
  ASSERT_GE(n, 1u);
  EXPECT_EQ(rig.monitor->strikes()[0].part, "tube");
  // Switching off and on again does not repeat the episode's event, nor stack Bullet's ignore
  // list (setIgnoreCollisionCheck is called on changes only).
  rig.monitor->set_active(false);
  rig.monitor->set_active(false);
  rig.monitor->set_active(true);
  rig.world.step_substeps(1);
  EXPECT_EQ(rig.monitor->strikes().size(), n);
  EXPECT_EQ(rig.log.count("boom_strike", "tube"), 1);
  EXPECT_TRUE(rig.monitor->striking());
}

TEST(BoomStrike, NozzleOnTheFuselageAwayFromTheReceptacleIsANozzleStrike) {
  StrikeRig rig(RigidBodyState{});
  // Nozzle 0.1 m into the crown 3 m behind the UARRSI.
  const Vec3 p(10.8 - 3.0, 0.0, -2.0 + 0.1);
  rig.place_boom(rig.pivot_for_nozzle(p, 30 * kDeg, 0.0, 2.5), 30 * kDeg, 0.0, 2.5);
  rig.world.step_substeps(1);
  // Only the head touches: the telescope tube ends 0.6 m up the boom, 0.3 m higher.
  ASSERT_EQ(rig.monitor->strikes().size(), 1u);
  EXPECT_EQ(rig.monitor->strikes()[0].part, "nozzle");
  EXPECT_NEAR(rig.monitor->strikes()[0].distance_to_uarrsi_m, 3.0, 0.5);
  EXPECT_FALSE(rig.monitor->parked(2));
}

TEST(BoomStrike, OwnshipClimbingIntoTheBoomStrikesWhenTheGapCloses) {
  // Ownship climbing at 0.5 m/s under a boom whose nozzle hangs 1 m above the crown at x = 4 m,
  // between the radar (which starts at x = 0.35 m) and the receptacle (6.8 m ahead).
  RigidBodyState s;
  s.v_W_mps = Vec3(0, 0, -0.5);
  StrikeRig rig(s);
  const double e = 30 * kDeg;
  rig.place_boom(rig.pivot_for_nozzle(Vec3(4.0, 0, -3.0), e, 0.0, 2.5), e, 0.0, 2.5);
  rig.world.step_substeps(480);  // 2 s: the head strikes at 1.8 s, the tube above it later
  ASSERT_EQ(rig.monitor->strikes().size(), 1u);
  const BoomStrike& k = rig.monitor->strikes()[0];
  EXPECT_EQ(k.part, "nozzle");
  EXPECT_EQ(k.ownship_part, "fuselage");
  // The boom is still: the relative speed is the climb rate (no rotation).
  EXPECT_NEAR(k.relative_speed_mps, 0.5, 1e-9);
  EXPECT_NEAR(k.v_W_rel_mps.z(), -0.5, 1e-9);
  // By hand: the lowest point of the telescope is the nozzle tip ring (radius 0.05 m, in a plane
  // tilted 30 deg): 0.05 cos 30 = 0.043 m below the tip, so 1 - 0.043 = 0.957 m above the crown,
  // less the two 0.02 m margins: 0.917 m. The fuselage hull's crown at x = 4 is not the skin's
  // z = -2.0 but the hull line from (12.3, -2.0) to (-11, -2.05): -2.0 - 0.05 * 8.3 / 23.3 =
  // -2.0178, so the gap is 0.899 m, closed at 0.5 m/s in 1.798 s. Tolerance 0.01 s: one substep
  // of detection lag (0.004 s) plus the 12-sided nozzle ring's facets (< 1 mm, 0.002 s).
  EXPECT_NEAR(k.t_s, (0.917 - 0.05 * 8.3 / 23.3) / 0.5, 0.01);
}

TEST(BoomStrike, TankerAndBoomOverlapAtThePivotWithoutAManifold) {
  StrikeRig rig(RigidBodyState{});
  const MeshAsset tanker = load_tanker_mesh(asset("kc30a.glb"));
  auto tanker_shape = make_hull_compound(tanker);
  btCollisionObject t;
  t.setCollisionShape(tanker_shape.get());
  // Tanker 40 m ahead and 10 m above the ownship, the boom hinged at its pivot.
  const Vec3 p_W_tanker(40, 0, -10);
  t.setWorldTransform(to_bt_transform(Mat3::Identity(), p_W_tanker));
  add_collision_object(rig.world.bullet(), t, kCollisionTanker);
  rig.place_boom(p_W_tanker + tanker_geometry(tanker).p_TB_boom_pivot, 30 * kDeg, 0, 2.5);
  rig.world.step_substeps(2);
  btDispatcher* d = rig.world.bullet().getDispatcher();
  for (int i = 0; i < d->getNumManifolds(); ++i) {
    const btPersistentManifold* m = d->getManifoldByIndexInternal(i);
    const bool tanker_in = m->getBody0() == &t || m->getBody1() == &t;
    const bool tube_in = m->getBody0() == &rig.tube || m->getBody1() == &rig.tube;
    const bool tele_in = m->getBody0() == &rig.tele || m->getBody1() == &rig.tele ||
                         m->getBody0() == &rig.nozzle || m->getBody1() == &rig.nozzle;
    EXPECT_FALSE(tanker_in && (tube_in || tele_in)) << "tanker-boom manifold";
    EXPECT_FALSE(tube_in && tele_in) << "tube-telescope manifold";
  }
  // The hulls do overlap there (so the filter, not distance, keeps them apart).
  btVector3 tmin, tmax, bmin, bmax;
  t.getCollisionShape()->getAabb(t.getWorldTransform(), tmin, tmax);
  rig.tube.getCollisionShape()->getAabb(rig.tube.getWorldTransform(), bmin, bmax);
  EXPECT_TRUE(tmin.x() < bmax.x() && bmin.x() < tmax.x() && tmin.z() < bmax.z() &&
              bmin.z() < tmax.z());
  EXPECT_TRUE(rig.monitor->strikes().empty());
  rig.world.bullet().removeCollisionObject(&t);
}

}  // namespace
}  // namespace aar::test
