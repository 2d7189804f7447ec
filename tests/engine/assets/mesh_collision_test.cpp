// Collision hulls from the meshes and collision filtering, with bodies placed by hand in an
// aar::World.
#include "aar/assets/mesh_collision.hpp"

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cmath>

#include "aar/dynamics/bullet_conversions.hpp"
#include "aar/dynamics/world.hpp"
#include "support/test_support.hpp"

namespace aar::test {
namespace {

std::string asset(const std::string& name) {
  return source_path("assets/meshes/" + name).string();
}

/// Largest distance by which `inner` sticks out of the convex hull of `outer` [m] (<= 0 if inside),
/// by the support functions in many directions (an independent check, no Bullet).
double sticks_out(const std::vector<Vec3>& inner, const std::vector<Vec3>& outer) {
  double worst = -1e9;
  for (int i = 0; i < 2000; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / 2000.0;
    const double r = std::sqrt(1.0 - z * z);
    const double phi = 2.399963229728653 * i;
    const Vec3 d(r * std::cos(phi), r * std::sin(phi), z);
    double hi = -1e9, ho = -1e9;
    for (const auto& v : inner) {
      hi = std::max(hi, v.dot(d));
    }
    for (const auto& v : outer) {
      ho = std::max(ho, v.dot(d));
    }
    worst = std::max(worst, hi - ho);
  }
  return worst;
}

TEST(MeshHulls, OneHullPerPartMadeOfThePartsOwnVertices) {
  const MeshAsset own = load_ownship_mesh(asset("e7a.glb"));
  for (int max_vertices : {128, 24}) {
    HullParams hp;
    hp.max_vertices = max_vertices;
    const auto shape = make_hull_compound(own, {}, Mat3::Identity(), Vec3::Zero(), hp);
    ASSERT_EQ(shape->getNumChildShapes(), static_cast<int>(own.parts.size()));
    for (int i = 0; i < shape->getNumChildShapes(); ++i) {
      const MeshPart& part = own.part(shape->part_names()[static_cast<std::size_t>(i)]);
      const auto hv = shape->hull_vertices(i);
      // Reduction keeps about max_vertices support points (ties can add some).
      EXPECT_LE(static_cast<int>(hv.size()), 2 * max_vertices) << part.name;
      // Every hull vertex is one of the part's vertices, bit for bit: the hull is inside the
      // part's exact hull, never outside it.
      for (const auto& v : hv) {
        double best = 1e9;
        for (const auto& w : part.vertices_m) {
          best = std::min(best, (v - w).norm());
        }
        EXPECT_EQ(best, 0.0) << part.name;
      }
      // And, unreduced, it is the exact hull: no part vertex outside it (1e-9 m: rounding).
      if (max_vertices == 128) {
        EXPECT_LE(sticks_out(part.vertices_m, hv), 1e-9) << part.name;
      }
    }
  }
  // Unreduced, the fuselage hull keeps the front end of the crown line (12.3 m ahead of the CG,
  // z = -2.0). Its rear end (x = -7) is inside the hull: the hull's crown runs straight from there
  // to the top of the upswept tail section at x = -11 (z = -2.05), the convex over-estimate of a
  // non-convex part that docs/meshes.md describes.
  const auto shape = make_hull_compound(own, {"fuselage"});
  bool front = false, rear = false;
  for (const auto& v : shape->hull_vertices(0)) {
    front = front || (v - Vec3(16.3 - 4.0, 0, -2.0)).norm() < 1e-6;
    rear = rear || (v - Vec3(-7.0, 0, -2.0)).norm() < 1e-6;
  }
  EXPECT_TRUE(front);
  EXPECT_FALSE(rear);
}

/// A closed box part [m]: 8 corners, 12 triangles.
MeshAsset box_asset(const Vec3& lo, const Vec3& hi) {
  MeshAsset a;
  a.file = "box";
  a.reference_node = "cg";
  MeshPart p;
  p.name = "box";
  for (int i = 0; i < 8; ++i) {
    p.vertices_m.push_back(
        Vec3((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z()));
  }
  // Two triangles per face (winding is irrelevant to a hull).
  const std::uint32_t faces[6][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    p.triangles.push_back({f[0], f[1], f[2]});
    p.triangles.push_back({f[0], f[2], f[3]});
  }
  a.parts.push_back(p);
  return a;
}

// compound_distance against the closed form: two unit cubes 3 m apart centre to centre along x
// have a 2 m gap, less the two 0.02 m margins; turning one by 90 deg about x changes nothing.
TEST(MeshHulls, CompoundDistanceIsTheGapLessTheMargins) {
  const MeshAsset cube = box_asset(Vec3(-0.5, -0.5, -0.5), Vec3(0.5, 0.5, 0.5));
  const auto a = make_hull_compound(cube), b = make_hull_compound(cube);
  btTransform Ta, Tb;
  Ta.setIdentity();
  Tb.setIdentity();
  Tb.setOrigin(btVector3(3.0, 0.0, 0.0));
  EXPECT_NEAR(compound_distance(*a, Ta, *b, Tb), 2.0 - 0.04, 1e-6);
  Tb.setRotation(btQuaternion(btVector3(1, 0, 0), M_PI / 2));
  EXPECT_NEAR(compound_distance(*a, Ta, *b, Tb), 2.0 - 0.04, 1e-6);
  // Diagonal offset (3, 4, 0): the gap is between the nearest edges, (2, 3, 0) long.
  Tb.setRotation(btQuaternion::getIdentity());
  Tb.setOrigin(btVector3(3.0, 4.0, 0.0));
  EXPECT_NEAR(compound_distance(*a, Ta, *b, Tb), std::sqrt(13.0) - 0.04, 1e-6);
  // Overlapping: negative.
  Tb.setOrigin(btVector3(0.5, 0.0, 0.0));
  EXPECT_LT(compound_distance(*a, Ta, *b, Tb), 0.0);
}

// Slabs: a 10 m box cut into slabs of at most 3 m gives ceil(10 / 3) = 4 hulls that together
// are the box again (a convex part loses nothing): the same distance to a cube off either end
// and off its middle, and every slab's vertices inside the box.
TEST(MeshHulls, SlabsOfALongPartCoverItExactly) {
  const MeshAsset bar = box_asset(Vec3(-5, -0.5, -0.5), Vec3(5, 0.5, 0.5));
  HullParams slabs;
  slabs.max_child_length_m = 3.0;
  const auto one = make_hull_compound(bar);
  const auto cut = make_hull_compound(bar, {}, Mat3::Identity(), Vec3::Zero(), slabs);
  ASSERT_EQ(cut->getNumChildShapes(), 4);
  EXPECT_EQ(cut->part_names(), std::vector<std::string>(4, "box"));
  for (int i = 0; i < 4; ++i) {
    const auto v = cut->hull_vertices(i);
    EXPECT_EQ(v.size(), 8u) << "slab " << i << " is a box";
    for (const Vec3& p : v) {
      EXPECT_LE(std::abs(p.x()), 5.0 + 1e-12);
      EXPECT_LE(std::abs(p.y()), 0.5 + 1e-12);
    }
  }
  const MeshAsset cube = box_asset(Vec3(-0.5, -0.5, -0.5), Vec3(0.5, 0.5, 0.5));
  const auto probe = make_hull_compound(cube);
  btTransform Tbar, Tp;
  Tbar.setIdentity();
  Tp.setIdentity();
  for (const btVector3& at : {btVector3(7, 0, 0), btVector3(-7.2, 0, 0), btVector3(0.3, 0, 2.5)}) {
    Tp.setOrigin(at);
    EXPECT_NEAR(compound_distance(*cut, Tbar, *probe, Tp),
                compound_distance(*one, Tbar, *probe, Tp), 1e-9)
        << at.x() << " " << at.z();
  }
}

TEST(MeshHulls, MissingPartIsAMeshError) {
  const MeshAsset tanker = load_tanker_mesh(asset("kc30a.glb"));
  EXPECT_THROW(make_hull_compound(tanker, {"drogue"}), MeshError);
}

TEST(CollisionFilter, BoomPartsMeetOnlyTheOwnship) {
  EXPECT_EQ(collision_mask(kCollisionBoomTube) & kCollisionTanker, 0);
  EXPECT_EQ(collision_mask(kCollisionBoomTube) & kCollisionBoomTelescope, 0);
  EXPECT_EQ(collision_mask(kCollisionTanker) & kCollisionBoomTube, 0);
  EXPECT_NE(collision_mask(kCollisionBoomTube) & kCollisionOwnship, 0);
  EXPECT_NE(collision_mask(kCollisionOwnship) & kCollisionBoomTelescope, 0);
}

}  // namespace
}  // namespace aar::test
