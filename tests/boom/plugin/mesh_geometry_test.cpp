// Mesh-driven geometry through the real boom plugin (build/aar_plugin_boom.so, loaded as boomsim
// loads it): the UARRSI of the ownship's mesh sets the boom's moment arm, the boom mesh's nozzle
// node sets the boom length d_b, and a number that the boom section repeats must agree with them.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "aar/aircraft/aircraft_params.hpp"
#include "aar/assets/mesh_asset.hpp"
#include "aar/boom/model/boom_kinematics.hpp"
#include "aar/sim/plugin_loader.hpp"
#include "support/step_inputs_filler.hpp"
#include "support/test_support.hpp"

namespace aar {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::string mesh_path(const std::string& name) {
  return test::source_path("assets/meshes/" + name).string();
}

/// One latched analytical boom on an ownship at rest behind a tanker at rest (W = TB = OB), with
/// the UARRSI put where `p_TB_uarrsi` says; one substep, then the recorded boom loads.
struct LatchedBoom {
  World world{WorldParams{}};
  TimeSeries outputs;
  EventLog events;
  RigidBody* ownship = nullptr;
  std::unique_ptr<PluginModel> model;
  std::unique_ptr<test::StepInputsFiller> filler;
  std::unique_ptr<PluginInstance> plugin;

  LatchedBoom(const PluginLibrary& lib, const std::string& section_yaml, const Vec3& p_OB_uarrsi,
              const std::string& uarrsi_source, const Vec3& p_TB_uarrsi) {
    RigidBodyState s;
    s.p_W_m = p_TB_uarrsi - p_OB_uarrsi;  // level, at rest, tanker at the origin
    ownship = &world.add_body(std::make_unique<RigidBody>(test::e7a_reference_mass(), s));
    const YamlFile f = YamlFile::parse(section_yaml, "s.yaml");
    PluginSetup setup{f.root().map("boom")};
    setup.scenario_dir = ".";
    setup.p_OB_uarrsi_m = p_OB_uarrsi;
    setup.uarrsi_source = uarrsi_source;
    model = lib.load_model(setup);
    filler = std::make_unique<test::StepInputsFiller>(ownship, nullptr);
    world.add_action(filler.get());
    PluginContext ctx{world, *ownship, filler->inputs, outputs, events};
    plugin = model->instantiate(ctx);
    world.step_substeps(1);
    outputs.sample();
  }
  double at(const std::string& column) const {
    const int i = outputs.index_of(column);
    EXPECT_GE(i, 0) << column;
    return i < 0 ? NAN : outputs.values(i).back();
  }
  Vec3 vec(const std::string& stem, const std::string& unit) const {
    return Vec3(at(stem + "_x_" + unit), at(stem + "_y_" + unit), at(stem + "_z_" + unit));
  }
};

std::string section(const std::string& boom_mesh, const std::string& extra) {
  return "boom:\n  model: analytical\n  initial_state: latched\n  mesh: " + boom_mesh + "\n" +
         extra;
}

// The variant E-7A mesh has its `uarrsi` node 1 m further forward. With the UARRSI at the same
// place behind the tanker the boom is in the same state and pushes with the same force F; only
// the arm changes, by dr = (1, 0, 0) m, so the moment about the CG changes by dr x F =
// (0, -F_z, F_y) * 1 m: the pitching moment by -F_z [N m per N].
TEST(MeshGeometry, UarrsiNodeMovedForwardChangesThePitchingMomentByRCrossF) {
  test::TempDir tmp;
  std::string text = test::read_file(test::source_path("assets/aircraft/e7a.yaml"));
  const std::string from = "mesh: ../meshes/e7a.glb";
  text.replace(text.find(from), from.size(),
               "mesh: " + mesh_path("variants/e7a_uarrsi_fwd_1m.glb"));
  test::write_file(tmp / "fwd.yaml", text);
  const AircraftParams base = load_aircraft(test::source_path("assets/aircraft/e7a.yaml").string());
  const AircraftParams fwd = load_aircraft((tmp / "fwd.yaml").string());
  const Vec3 dr = fwd.p_OB_uarrsi_m - base.p_OB_uarrsi_m;
  ASSERT_LT((dr - Vec3(1, 0, 0)).norm(), 1e-6) << dr.transpose();

  const PluginLibrary lib = PluginLibrary::load("boom");
  // Springs on all three axes and the UARRSI 0.4 m aft, 0.3 m low and 0.2 m right of the nominal
  // contact point, so that F has all three components.
  const std::string s = section(mesh_path("arbs_boom.glb"),
                                "  K_rtheta_Nm_per_rad: 2.0e6\n  K_rpsi_Nm_per_rad: 2.0e6\n");
  const Vec3 p_TB_contact(-24.5 - 14.5 * std::cos(30 * kDeg), 0.0, 14.5 * std::sin(30 * kDeg));
  const Vec3 p_TB_uarrsi = p_TB_contact + Vec3(-0.4, 0.2, 0.3);
  const LatchedBoom a(lib, s, base.p_OB_uarrsi_m, "the base mesh", p_TB_uarrsi);
  const LatchedBoom b(lib, s, fwd.p_OB_uarrsi_m, "the variant mesh", p_TB_uarrsi);
  const Vec3 F_a = a.vec("F_OB_boom", "N"), F_b = b.vec("F_OB_boom", "N");
  ASSERT_GT(std::abs(F_a.z()), 1000.0) << F_a.transpose();
  ASSERT_GT(std::abs(F_a.y()), 100.0) << F_a.transpose();
  EXPECT_LT((F_b - F_a).norm(), 1e-9 * F_a.norm()) << "same boom state, same force";
  const Vec3 dM = b.vec("M_OB_boom", "Nm") - a.vec("M_OB_boom", "Nm");
  const Vec3 expected = dr.cross(F_a);
  EXPECT_NEAR(dM.y(), -F_a.z() * dr.x(), 1e-6 * F_a.norm());  // the pitching moment
  EXPECT_LT((dM - expected).norm(), 1e-6 * F_a.norm()) << dM.transpose();
  // And the moment itself is r x F about the CG, r = the mesh's UARRSI.
  EXPECT_LT((a.vec("M_OB_boom", "Nm") - base.p_OB_uarrsi_m.cross(F_a)).norm(), 1e-6 * F_a.norm());
}

// The 18 m variant boom (nozzle node 1 m further out) at the same angles and the same retraction
// x = 2.5 m has d_b = L_full - x = 15.5 m instead of 14.5 m. With only the yaw spring loaded
// (psi = 0.02 rad, K_rpsi = 1e6 N m/rad, everything at rest, K_x = 0), the nozzle force is the
// paper's lateral F_TRy = tau_psi / d_b with tau_psi = -K_rpsi psi = -2e4 N m: |F| = 2e4 / d_b.
TEST(MeshGeometry, BoomLengthFromTheMeshSetsDbAndTheLateralForce) {
  const PluginLibrary lib = PluginLibrary::load("boom");
  const double psi = 0.02, K = 1.0e6, x = 2.5;
  double F_mag[2] = {0, 0};
  const double L_full[2] = {17.0, 18.0};
  const char* meshes[2] = {"arbs_boom.glb", "variants/arbs_boom_18m.glb"};
  for (int k = 0; k < 2; ++k) {
    const MeshAsset m = load_mesh_asset(mesh_path(meshes[k]), "pivot", {"nozzle"});
    ASSERT_NEAR(m.point("nozzle").norm(), L_full[k], 1e-6);
    boom::BoomGeometry g;  // pivot (-24.5, 0, 0), 30 deg
    g.full_length_m = L_full[k];
    const Vec3 p_TB_uarrsi = boom::p_TB_nozzle(g, 0.0, psi, x);
    // The envelope within this boom's reach [L_full - 6 m, L_full].
    const std::string envelope = "  envelope: {length_min_m: " + std::to_string(L_full[k] - 6.0) +
                                 ", length_max_m: " + std::to_string(L_full[k]) + "}\n";
    const LatchedBoom b(
        lib,
        section(mesh_path(meshes[k]), "  K_rpsi_Nm_per_rad: 1.0e6\n  K_x_N_per_m: 0\n" + envelope),
        Vec3(10.8, 0, -2), "the test", p_TB_uarrsi);
    EXPECT_NEAR(b.at("boom_psi_rad"), psi, 1e-9) << meshes[k];
    EXPECT_NEAR(b.at("boom_x_m"), x, 1e-9) << meshes[k];
    EXPECT_NEAR(b.at("boom_theta_rad"), 0.0, 1e-9) << meshes[k];
    F_mag[k] = b.vec("F_OB_boom", "N").norm();
    EXPECT_NEAR(F_mag[k], K * psi / (L_full[k] - x), 1e-6 * F_mag[k]) << meshes[k];
  }
  EXPECT_NEAR(F_mag[0] / F_mag[1], 15.5 / 14.5, 1e-9);
}

TEST(MeshGeometry, ABoomSectionNumberThatDisagreesWithTheMeshOrTheHostIsRefused) {
  const PluginLibrary lib = PluginLibrary::load("boom");
  const Vec3 p_TB(-24.5 - 14.5 * std::cos(30 * kDeg), 0.0, 14.5 * std::sin(30 * kDeg));
  auto error_of_section = [&](const std::string& extra) {
    return test::error_of([&] {
      const LatchedBoom b(lib, section(mesh_path("arbs_boom.glb"), extra), Vec3(10.8, 0, -2),
                          "the mesh e7a.glb node 'uarrsi'", p_TB);
    });
  };
  const std::string length = error_of_section("  geometry: {full_length_m: 16.5}\n");
  EXPECT_NE(length.find("s.yaml:5:29: boom.geometry.full_length_m: found 16.5, expected 17 as "
                        "the mesh "),
            std::string::npos)
      << length;
  EXPECT_NE(length.find("arbs_boom.glb node 'nozzle' gives it (within 0.001 m; the two differ "
                        "by 0.5 m)"),
            std::string::npos)
      << length;
  const std::string uarrsi = error_of_section("  geometry: {uarrsi_OB_m: [10.0, 0, -2]}\n");
  EXPECT_NE(uarrsi.find("boom.geometry.uarrsi_OB_m: found (10, 0, -2), expected (10.8, 0, -2) "
                        "as the mesh e7a.glb node 'uarrsi' gives it"),
            std::string::npos)
      << uarrsi;
  // Agreeing numbers are accepted.
  EXPECT_EQ(error_of_section("  geometry: {full_length_m: 17.0, uarrsi_OB_m: [10.8, 0, -2]}\n"),
            "(no error)");
  const std::string missing = error_of_section("  strike: {check_rate_hz: 0}\n");
  EXPECT_NE(missing.find("boom.strike.check_rate_hz: found 0"), std::string::npos) << missing;
}

}  // namespace
}  // namespace aar
