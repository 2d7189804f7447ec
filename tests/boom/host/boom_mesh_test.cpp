// The boom's mesh: its lengths from the pivot and nozzle nodes, against docs/references.md, and
// what a longer boom does to the paper's tip forces.
#include "aar/boom/host/boom_mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "support/gltf_writer.hpp"
#include "support/test_support.hpp"

namespace aar::test {
namespace {

using boom::boom_geometry;
using boom::BoomMeshGeometry;
using boom::load_boom_mesh;

constexpr double kNodeTol_m = 1e-3;  // node positions within 1 mm of the documented dimensions

std::string asset(const std::string& name) {
  return source_path("assets/meshes/" + name).string();
}

void expect_near_vec(const Vec3& got, const Vec3& want, double tol, const std::string& what) {
  EXPECT_LE((got - want).norm(), tol)
      << what << ": got " << format_vec3(got) << ", want " << format_vec3(want);
}

TEST(BoomMesh, LengthsComeFromThePivotAndNozzleNodes) {
  const MeshAsset a = load_boom_mesh(asset("arbs_boom.glb"));
  const BoomMeshGeometry g = boom_geometry(a);
  // sec 1.3: 17 m fully extended; retracted 11 m, travel 6 m (E). The boom lies aft along -x.
  EXPECT_NEAR(g.length_full_m, 17.0, kNodeTol_m);
  EXPECT_NEAR(g.length_retracted_m, 11.0, kNodeTol_m);
  EXPECT_NEAR(g.telescope_travel_m, 6.0, kNodeTol_m);
  expect_near_vec(g.p_BB_nozzle, Vec3(-17.0, 0, 0), kNodeTol_m, "nozzle");
  // telescope_root is the parent of nozzle in the file: the hierarchy is composed.
  expect_near_vec(g.p_BB_telescope_root, Vec3(-8.5, 0, 0), kNodeTol_m, "telescope_root");
  // The telescope and nozzle-head meshes hang under telescope_root too; the head ends at the
  // nozzle.
  double x_min = 0;
  for (const auto& v : a.part("nozzle_head").vertices_m) {
    x_min = std::min(x_min, v.x());
  }
  EXPECT_NEAR(x_min, -17.0, kNodeTol_m);
}

TEST(BoomMesh, ALongerBoomMeshGivesALongerLength) {
  // d_b comes from the nodes: a boom whose nozzle is 1 m further out gives L_full + 1 m.
  TempDir tmp;
  std::vector<GltfNode> nodes(4);
  nodes[0] = {"boom", {0, 0, 0}, {0, 0, 0, 1}, -1, {1, 2, 3}};
  nodes[1] = {"pivot", {0, 0, 5}, {0, 0, 0, 1}, -1, {}};
  // glTF Z forward: nozzle 18 m aft of the pivot along -Z.
  nodes[2] = {"telescope_root", {0, 0, 5 - 8.5}, {0, 0, 0, 1}, -1, {}};
  nodes[3] = {"nozzle", {0, 0, 5 - 18.0}, {0, 0, 0, 1}, 0, {}};
  write_gltf(tmp / "b.gltf", nodes, {tetrahedron_mesh()}, {0});
  const BoomMeshGeometry g = boom_geometry(load_boom_mesh((tmp / "b.gltf").string()));
  EXPECT_NEAR(g.length_full_m, 18.0, 1e-6);
  expect_near_vec(g.p_BB_nozzle, Vec3(-18.0, 0, 0), 1e-6, "nozzle");
  EXPECT_TRUE(std::isnan(g.telescope_travel_m));
  // d_b = L_full - x feeds the paper's tip forces F_TRy = tau_psi / d_b: at x = 2.5 m and
  // tau_psi = 2e4 N m, the committed 17 m boom gives 2e4 / 14.5 = 1379.31 N, this 18 m one
  // 2e4 / 15.5 = 1290.32 N.
  const double L17 = boom_geometry(load_boom_mesh(asset("arbs_boom.glb"))).length_full_m;
  const double x = 2.5, tau_psi = 2e4;
  EXPECT_NEAR(tau_psi / (L17 - x), 1379.31, 0.01);
  EXPECT_NEAR(tau_psi / (g.length_full_m - x), 1290.32, 0.01);
}

TEST(BoomMesh, AMissingFileIsAnInputError) {
  EXPECT_THROW(load_boom_mesh("/nonexistent/boom.glb"), InputError);
}

}  // namespace
}  // namespace aar::test
