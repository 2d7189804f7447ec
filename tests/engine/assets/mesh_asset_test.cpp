// The mesh loader: attachment nodes in body axes against docs/references.md, the glTF -> body
// axis conversion, hierarchies, the error messages, and "overriding nothing silently" (the boom's
// mesh: tests/boom/host/boom_mesh_test.cpp).
#include "aar/assets/mesh_asset.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "support/gltf_writer.hpp"
#include "support/test_support.hpp"

namespace aar::test {
namespace {

// The acceptance tolerance: node positions agree with the documented dimensions within 1 mm.
// (The files store node translations as JSON doubles but assimp reads them as float: about 1e-6 m
// of rounding at 30 m, far inside this.)
constexpr double kNodeTol_m = 1e-3;

std::string asset(const std::string& name) {
  return source_path("assets/meshes/" + name).string();
}

void expect_near_vec(const Vec3& got, const Vec3& want, double tol, const std::string& what) {
  EXPECT_LE((got - want).norm(), tol)
      << what << ": got " << format_vec3(got) << ", want " << format_vec3(want);
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const MeshError& e) {
    return e.what();
  }
  return "(no MeshError thrown)";
}

TEST(MeshAxes, GltfToBodyIsAProperRotationMappingForwardLeftUp) {
  const Mat3 R = R_body_gltf();
  EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
  // glTF +Z (forward) is body +x, glTF +X (left) is body -y, glTF +Y (up) is body -z.
  EXPECT_EQ(R * Vec3(0, 0, 1), Vec3(1, 0, 0));
  EXPECT_EQ(R * Vec3(1, 0, 0), Vec3(0, -1, 0));
  EXPECT_EQ(R * Vec3(0, 1, 0), Vec3(0, 0, -1));
}

// docs/references.md values, body axes from the CG, and
// the generator's documented estimates (docs/meshes.md, node table):
TEST(OwnshipMesh, AttachmentNodesEqualTheDocumentedDimensions) {
  const MeshAsset a = load_ownship_mesh(asset("e7a.glb"));
  const OwnshipMeshGeometry g = ownship_geometry(a);
  expect_near_vec(a.point("cg"), Vec3(0, 0, 0), 1e-9, "cg");
  // sec 2.4 / 6: UARRSI (+10.8, 0, -2.0): ahead of and above the CG.
  expect_near_vec(g.p_OB_uarrsi, Vec3(10.8, 0.0, -2.0), kNodeTol_m, "uarrsi");
  // sec 2.1: engines at y = +-4.92, 1.1 m below and 0.29 m ahead of the CG; right is +y.
  expect_near_vec(g.p_OB_engine_left, Vec3(0.29, -4.92, 1.1), kNodeTol_m, "engine_left");
  expect_near_vec(g.p_OB_engine_right, Vec3(0.29, 4.92, 1.1), kNodeTol_m, "engine_right");
  // Nose 16.3 m ahead of the CG (sec 2.4), tail cone 33.6 m behind the nose (length, sec 2.1).
  expect_near_vec(g.p_OB_nose, Vec3(16.3, 0.0, 0.3), kNodeTol_m, "nose");
  expect_near_vec(g.p_OB_tail, Vec3(16.3 - 33.6, 0.0, -1.3), kNodeTol_m, "tail");
  // Wing tips at half the 34.31 m span (sec 2.1), tip quarter chord at x = -6.1, z = -0.4 (E).
  expect_near_vec(g.p_OB_wingtip_left, Vec3(-6.1, -34.31 / 2, -0.4), kNodeTol_m, "wingtip_left");
  expect_near_vec(g.p_OB_wingtip_right, Vec3(-6.1, 34.31 / 2, -0.4), kNodeTol_m, "wingtip_right");
  // Fin tip 12.5 m (height, sec 2.1) above a ground line 2.45 m below the CG (E).
  expect_near_vec(g.p_OB_fin_top, Vec3(-16.15, 0.0, 2.45 - 12.5), kNodeTol_m, "fin_top");
}

TEST(OwnshipMesh, GeometryIsAtTrueScaleInBodyAxes) {
  const MeshAsset a = load_ownship_mesh(asset("e7a.glb"));
  Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
  for (const auto& p : a.parts) {
    for (const auto& v : p.vertices_m) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
  }
  // Length 33.6 m from the nose at +16.3; span 34.31 m; fin top 12.5 - 2.45 m above the CG; a
  // belly (nacelles) below the CG. A mirrored axis would swap these signs.
  EXPECT_NEAR(hi.x(), 16.3, kNodeTol_m);
  EXPECT_NEAR(lo.x(), 16.3 - 33.6, 0.3);  // the fin's tip trailing edge reaches 0.2 m past it
  EXPECT_NEAR(hi.y() - lo.y(), 34.31, 0.05);
  EXPECT_NEAR(lo.z(), 2.45 - 12.5, 0.01);
  EXPECT_GT(hi.z(), 1.5);
  // The fuselage crown is where the UARRSI sits: z = -2.0 over the cabin.
  const MeshPart& fus = a.part("fuselage");
  double crown = 1e9, half_width = 0;
  for (const auto& v : fus.vertices_m) {
    if (v.x() < -7.0 || v.x() > 12.3) {
      continue;  // the constant section: 12.3 m ahead to 7 m behind the CG (docs/meshes.md)
    }
    crown = std::min(crown, v.z());
    half_width = std::max(half_width, std::abs(v.y()));
  }
  EXPECT_NEAR(crown, -2.0, kNodeTol_m);
  EXPECT_NEAR(half_width, 3.76 / 2, kNodeTol_m);
  // The dorsal radar is 10.7 m long and 2.35 m high, above the crown.
  const MeshPart& radar = a.part("radar_beam");
  Vec3 rlo = Vec3::Constant(1e9), rhi = Vec3::Constant(-1e9);
  for (const auto& v : radar.vertices_m) {
    rlo = rlo.cwiseMin(v);
    rhi = rhi.cwiseMax(v);
  }
  EXPECT_NEAR(rhi.x() - rlo.x(), 10.7, kNodeTol_m);
  EXPECT_NEAR(rhi.z() - rlo.z(), 2.35, kNodeTol_m);
  EXPECT_LT(rhi.z(), -2.0);
}

TEST(TankerMesh, BoomPivotIsWhereTheReferenceSheetPutsIt) {
  const MeshAsset a = load_tanker_mesh(asset("kc30a.glb"));
  // sec 1.3 / 6: pivot (-24.5, 0, 0) m from the tanker CG.
  expect_near_vec(tanker_geometry(a).p_TB_boom_pivot, Vec3(-24.5, 0, 0), kNodeTol_m, "boom_pivot");
  // Span 60.3 m (sec 4.1), wing tips left at -y.
  EXPECT_NEAR(a.point("wingtip_right").y() - a.point("wingtip_left").y(), 60.3, kNodeTol_m);
  EXPECT_GT(a.point("wingtip_right").y(), 0.0);
  EXPECT_NEAR(a.point("nose").x() - a.point("tail").x(), 58.8, kNodeTol_m);  // length, sec 4.1
}

TEST(OwnshipMesh, UarrsiOneMetreForwardChangesTheMomentExactlyAsRCrossF) {
  const Vec3 r0 = ownship_geometry(load_ownship_mesh(asset("e7a.glb"))).p_OB_uarrsi;
  const Vec3 r1 =
      ownship_geometry(load_ownship_mesh(asset("variants/e7a_uarrsi_fwd_1m.glb"))).p_OB_uarrsi;
  // A boom force on the ownship at the UARRSI [N, OB]: push aft and down, some side load.
  const Vec3 F(-5000.0, 800.0, 12000.0);
  const Vec3 dM = r1.cross(F) - r0.cross(F);
  // By hand: r1 - r0 = (1, 0, 0), so dM = (1,0,0) x F = (0, -F_z, F_y) = (0, -12000, 800) N m:
  // only pitch and yaw change, and moving the receptacle forward makes a downward force pitch the
  // nose further down.
  // Tolerance: each node translation is rounded to float in the file read (~1e-6 m at 16 m), so
  // the lever arm is exact to ~2e-6 m, i.e. 2e-6 * |F| N m.
  const double tol = 2e-6 * F.norm();
  EXPECT_NEAR(dM.x(), 0.0, tol);
  EXPECT_NEAR(dM.y(), -12000.0, tol);
  EXPECT_NEAR(dM.z(), 800.0, tol);
  expect_near_vec(r1 - r0, Vec3(1, 0, 0), 2e-6, "uarrsi shift");
}

TEST(MeshLoader, NodesUnderARotatedParentAreRotatedIntoBodyAxes) {
  // A parent turned +90 deg about glTF +Y (up): that takes glTF +Z (forward) to glTF +X (left).
  // So a child 1 m "forward" in the parent's axes is 1 m to the LEFT in the file's axes: body
  // (0, -1, 0) from the cg at the origin. A sign error in the conversion of y or in the order of
  // the transforms gives (0, +1, 0) or (1, 0, 0).
  TempDir tmp;
  const double s = std::sqrt(0.5);
  std::vector<GltfNode> nodes(4);
  nodes[0] = {"root", {0, 0, 0}, {0, 0, 0, 1}, -1, {1, 2, 3}};
  nodes[1] = {"cg", {0, 0, 0}, {0, 0, 0, 1}, -1, {}};
  nodes[2] = {"turned", {0, 2, 0}, {0, s, 0, s}, 0, {}};
  nodes.push_back({"probe", {0, 0, 1}, {0, 0, 0, 1}, -1, {}});
  nodes[2].children = {4};
  nodes[3] = {"other", {0, 0, 0}, {0, 0, 0, 1}, -1, {}};
  write_gltf(tmp / "r.gltf", nodes, {tetrahedron_mesh()}, {0});
  const MeshAsset a = load_mesh_asset((tmp / "r.gltf").string(), "cg", {"probe"});
  // "turned" is 2 m up (glTF +Y) = body z -2; the probe is 1 m left of it.
  expect_near_vec(a.point("probe"), Vec3(0, -1, -2), 1e-6, "probe");
  // Its axes: body x of the probe (its forward) points left in the cg's body axes.
  expect_near_vec(a.node("probe").R * Vec3(1, 0, 0), Vec3(0, -1, 0), 1e-6, "probe forward");
}

// ---- error cases: each gives its message ---------------------------------------------------

TEST(MeshLoaderErrors, MissingFile) {
  EXPECT_EQ(error_of([] { load_ownship_mesh("/nonexistent/e7a.glb"); }),
            "/nonexistent/e7a.glb: mesh file not found");
}

TEST(MeshLoaderErrors, FormatAssimpCannotRead) {
  TempDir tmp;
  write_file(tmp / "junk.gltf", "{\"asset\": {\"version\": \"1.0\"}, \"nodes\": 5}\n");
  const std::string msg = error_of([&] { load_ownship_mesh((tmp / "junk.gltf").string()); });
  EXPECT_EQ(msg.rfind((tmp / "junk.gltf").string() + ": assimp cannot read it: ", 0), 0u) << msg;
}

TEST(MeshLoaderErrors, OnlyGltf2GoesToAssimp) {
  TempDir tmp;
  write_file(tmp / "junk.glb", "this is not a mesh\n");
  const std::string junk = (tmp / "junk.glb").string();
  EXPECT_EQ(error_of([&] { load_ownship_mesh(junk); }),
            junk +
                ": not a binary glTF 2.0 file (expected the header 'glTF', version 2, the file's "
                "length, then a JSON chunk within the file)");
  write_file(tmp / "m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(
      error_of([&] { load_ownship_mesh((tmp / "m.obj").string()); }),
      (tmp / "m.obj").string() + ": not a glTF 2.0 file (expected the extension .glb or .gltf)");
  write_file(tmp / "bad.gltf", "{\"asset\": ");
  EXPECT_NE(error_of([&] {
              load_ownship_mesh((tmp / "bad.gltf").string());
            }).find("bad.gltf: not a glTF 2.0 file: its JSON does not parse ("),
            std::string::npos);
}

TEST(MeshLoaderErrors, BuffersMustBeEmbeddedOrRegularFilesBeside) {
  TempDir tmp;
  for (const std::string uri : {"/dev/zero", "../x.bin", "missing.bin"}) {
    write_file(tmp / "b.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"buffers\": [{\"uri\": \"" +
                                   uri + "\", \"byteLength\": 4}]}");
    const std::string msg = error_of([&] { load_ownship_mesh((tmp / "b.gltf").string()); });
    EXPECT_NE(msg.find("b.gltf: the buffers URI '" + uri + "' "), std::string::npos) << msg;
  }
}

TEST(MeshLoaderErrors, ADirectoryIsNotAMesh) {
  TempDir tmp;
  std::filesystem::create_directory(tmp / "d.glb");
  EXPECT_EQ(error_of([&] { load_ownship_mesh((tmp / "d.glb").string()); }),
            (tmp / "d.glb").string() + ": cannot be read as a mesh file: it is a directory");
}

TEST(MeshLoaderErrors, RequiredNodeMissingListsTheNodesThereAre) {
  TempDir tmp;
  std::vector<GltfNode> nodes(3);
  nodes[0] = {"plane", {0, 0, 0}, {0, 0, 0, 1}, 0, {1, 2}};
  nodes[1] = {"cg", {0, 0, 0}, {0, 0, 0, 1}, -1, {}};
  nodes[2] = {"nose", {0, 0, 10}, {0, 0, 0, 1}, -1, {}};
  write_gltf(tmp / "o.gltf", nodes, {tetrahedron_mesh()}, {0});
  const std::string file = (tmp / "o.gltf").string();
  EXPECT_EQ(error_of([&] { load_ownship_mesh(file); }),
            file + ": required node 'uarrsi' not found; the file has nodes: cg, nose, plane");
}

TEST(MeshLoaderErrors, DuplicateAttachmentNode) {
  TempDir tmp;
  std::vector<GltfNode> nodes(4);
  nodes[0] = {"tanker", {0, 0, 0}, {0, 0, 0, 1}, 0, {1, 2, 3}};
  nodes[1] = {"cg", {0, 0, 0}, {0, 0, 0, 1}, -1, {}};
  nodes[2] = {"boom_pivot", {0, 0, -24.5}, {0, 0, 0, 1}, -1, {}};
  nodes[3] = {"boom_pivot", {0, 0, -20}, {0, 0, 0, 1}, -1, {}};
  write_gltf(tmp / "t.gltf", nodes, {tetrahedron_mesh()}, {0});
  const std::string file = (tmp / "t.gltf").string();
  EXPECT_EQ(error_of([&] { load_tanker_mesh(file); }),
            file + ": node 'boom_pivot' appears 2 times; attachment node names must be unique");
}

TEST(MeshLoaderErrors, NoGeometryAtAll) {
  TempDir tmp;
  std::vector<GltfNode> nodes(2);
  nodes[0] = {"cg", {0, 0, 0}, {0, 0, 0, 1}, -1, {1}};
  nodes[1] = {"boom_pivot", {0, 0, -24.5}, {0, 0, 0, 1}, -1, {}};
  write_gltf(tmp / "e.gltf", nodes, {}, {0});
  const std::string file = (tmp / "e.gltf").string();
  EXPECT_EQ(error_of([&] { load_tanker_mesh(file); }),
            file + ": no triangle mesh in the file (only empty nodes: boom_pivot, cg)");
}

TEST(MeshLoaderErrors, DegeneratePart) {
  TempDir tmp;
  std::vector<GltfNode> nodes(3);
  nodes[0] = {"cg", {0, 0, 0}, {0, 0, 0, 1}, -1, {1, 2}};
  nodes[1] = {"boom_pivot", {0, 0, -24.5}, {0, 0, 0, 1}, -1, {}};
  nodes[2] = {"fuselage", {0, 0, 0}, {0, 0, 0, 1}, 0, {}};
  write_gltf(tmp / "d.gltf", nodes, {degenerate_mesh()}, {0});
  const std::string file = (tmp / "d.gltf").string();
  EXPECT_EQ(error_of([&] { load_tanker_mesh(file); }),
            file +
                ": part 'fuselage' is degenerate: its 1 triangles have a total area of 0 m^2 "
                "(expected at least 1e-06)");
}

TEST(MeshLoaderErrors, ALoaderErrorIsAnInputError) {
  // So boomsim reports it with exit status 2, like any other bad input.
  EXPECT_THROW(load_tanker_mesh("/nonexistent/tanker.glb"), InputError);
}

// ---- overriding nothing silently ------------------------------------------------------------

TEST(AgreeWithMesh, ReturnsTheMeshValueWhenTheFileIsSilentOrAgrees) {
  const Vec3 mesh(10.8, 0.0, -2.0);
  const SourceLocation where{"s.yaml", 12, 5};
  EXPECT_EQ(agree_with_mesh(mesh, std::nullopt, where, "ownship.uarrsi_m", "e7a.glb", "uarrsi"),
            mesh);
  // 0.9 mm apart: agrees (and the mesh value is the one used).
  EXPECT_EQ(agree_with_mesh(mesh, Vec3(10.8009, 0.0, -2.0), where, "ownship.uarrsi_m", "e7a.glb",
                            "uarrsi"),
            mesh);
  EXPECT_EQ(agree_with_mesh(17.0, 17.0005, where, "boom.length_full_m", "arbs_boom.glb", "nozzle"),
            17.0);
}

TEST(AgreeWithMesh, RefusesWithBothValuesWhenTheyDisagreeByMoreThanAMillimetre) {
  const SourceLocation where{"s.yaml", 12, 5};
  try {
    // (Binary-exact numbers, so the printed difference is exactly 0.125.)
    agree_with_mesh(Vec3(10.75, 0.0, -2.0), Vec3(10.875, 0.0, -2.0), where, "ownship.uarrsi_m",
                    "e7a.glb", "uarrsi");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "s.yaml:12:5: ownship.uarrsi_m: found (10.875, 0, -2), expected (10.75, 0, -2) as "
              "the mesh e7a.glb node 'uarrsi' gives it (within 0.001 m; the two differ by 0.125 "
              "m): remove the key or make the two agree");
  }
  try {
    agree_with_mesh(17.0, 14.5, where, "boom.length_full_m", "arbs_boom.glb", "nozzle");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "s.yaml:12:5: boom.length_full_m: found 14.5, expected 17 as the mesh arbs_boom.glb "
              "node 'nozzle' gives it (within 0.001 m; the two differ by 2.5 m): remove the key "
              "or make the two agree");
  }
}

}  // namespace
}  // namespace aar::test
