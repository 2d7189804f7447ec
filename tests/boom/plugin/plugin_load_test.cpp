// Loads build/aar_plugin_boom.so exactly as boomsim does (aar/sim/plugin_loader.hpp, dlopen): this
// executable links the engine only, never the boom. The plugin reads its scenario section, adds
// its action, columns and events.
#include "aar/sim/plugin_loader.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "aar/io/input_error.hpp"
#include "support/step_inputs_filler.hpp"
#include "support/test_support.hpp"

namespace aar {
namespace {

struct Host {
  World world{WorldParams{1.0 / 240.0, 0.0}};
  RigidBody* ownship = nullptr;
  TimeSeries outputs;
  EventLog events;
  Host() {
    RigidBodyState s;
    // UARRSI (10.8, 0, -2) on the nominal nozzle point: pivot (-24.5, 0, 0) + 14.5 m at 30 deg.
    const double c = std::cos(30 * M_PI / 180), sn = std::sin(30 * M_PI / 180);
    s.p_W_m = Vec3(-24.5 - 14.5 * c, 0, 14.5 * sn) - Vec3(10.8, 0, -2.0);
    ownship = &world.add_body(std::make_unique<RigidBody>(test::e7a_reference_mass(), s));
  }
  PluginContext context() {
    filler = std::make_unique<test::StepInputsFiller>(ownship, nullptr);
    world.add_action(filler.get());
    return PluginContext{world, *ownship, filler->inputs, outputs, events};
  }
  std::unique_ptr<test::StepInputsFiller> filler;
};

TEST(PluginLoad, LoadsTheBoomAndRunsIt) {
  const PluginLibrary lib = PluginLibrary::load("boom");
  EXPECT_EQ(lib.path().filename(), "aar_plugin_boom.so");
  const YamlFile f = YamlFile::parse(
      "boom:\n  model: analytical\n  initial_state: latched\n  disconnect_at_s: [0.5]\n", "s.yaml");
  Host host;
  PluginSetup setup{f.root().map("boom")};
  const std::unique_ptr<PluginModel> model = lib.load_model(setup);
  EXPECT_EQ(model->model_name(), "analytical");
  PluginContext ctx = host.context();
  auto plugin = model->instantiate(ctx);
  for (const char* col :
       {"boom_theta_rad", "boom_psi_rad", "boom_x_m", "boom_theta_dot_radps", "boom_psi_dot_radps",
        "boom_x_dot_mps", "F_OB_boom_x_N", "F_OB_boom_y_N", "F_OB_boom_z_N", "M_OB_boom_x_Nm",
        "M_OB_boom_y_Nm", "M_OB_boom_z_Nm", "F_rmp", "M_rmp", "state"}) {
    EXPECT_GE(host.outputs.index_of(col), 0) << col;
  }
  host.world.step_substeps(1);
  host.outputs.sample();
  const auto value = [&](const char* col) {
    return host.outputs.values(host.outputs.index_of(col)).back();
  };
  // A scenario that starts latched starts in steady contact: the ramp is already complete.
  EXPECT_EQ(value("F_rmp"), 1.0);
  EXPECT_NEAR(value("boom_x_m"), 2.5, 1e-9);
  // K_x x = 5 kN up the boom, cos 30 deg of that aft.
  EXPECT_NEAR(value("F_OB_boom_x_N"), -5000 * std::cos(30 * M_PI / 180), 1e-6);
  // The force reached the body: after one substep from rest, v = F h / m.
  EXPECT_NEAR(host.ownship->v_W().x(), value("F_OB_boom_x_N") / 240.0 / 65000, 1e-12);
  host.world.step(1.0);
  host.outputs.sample();
  EXPECT_NE(host.outputs.to_csv().find(",disconnect\n"), std::string::npos);
  EXPECT_EQ(host.events.count("latched", "initial"), 1);
  EXPECT_EQ(host.events.count("disconnect", "command"), 1);
  plugin.reset();  // unregisters its action; the world steps on without it
  host.world.step_substeps(1);
}

TEST(PluginLoad, BadSectionIsAnInputErrorFromThePlugin) {
  const PluginLibrary lib = PluginLibrary::load("boom");
  const YamlFile f = YamlFile::parse("boom:\n  model: analytical\n  K_x_N_per_m: -1\n", "s.yaml");
  PluginSetup setup{f.root().map("boom")};
  try {
    lib.load_model(setup);  // no World needed to validate the section
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml:3:16: boom.K_x_N_per_m: found -1"),
              std::string::npos)
        << e.what();
  }
}

TEST(PluginLoad, TheModelDeclaresItsParametersAndChecksChangesWithoutAWorld) {
  const PluginLibrary lib = PluginLibrary::load("boom");
  const YamlFile f = YamlFile::parse("boom:\n  model: analytical\n", "s.yaml");
  PluginSetup setup{f.root().map("boom")};
  const std::unique_ptr<PluginModel> model = lib.load_model(setup);
  const std::vector<ParameterInfo> params = model->parameters();
  ASSERT_EQ(params.size(), 9u);
  EXPECT_EQ(params[4].key, "K_x_N_per_m");
  EXPECT_EQ(params[4].unit, "N/m");
  EXPECT_EQ(params[6].key, "F_rmpinit");
  EXPECT_EQ(params[6].max, 1.0);
  // Every declared range is the one the model enforces: its ends are taken, a step beyond refused.
  for (const ParameterInfo& p : params) {
    EXPECT_TRUE(p.tunable) << p.key;
    const double step = 1e-9 * (1.0 + std::abs(p.min));
    EXPECT_FALSE(model->first_refused_change({{p.key, p.min}})) << p.key;
    EXPECT_TRUE(model->first_refused_change({{p.key, p.min - step}})) << p.key;
    if (std::isfinite(p.max)) {
      EXPECT_FALSE(model->first_refused_change({{p.key, p.max}})) << p.key;
      EXPECT_TRUE(model->first_refused_change({{p.key, p.max + 1e-9}})) << p.key;
    }
  }
  // Changes are checked in their order, and the first refused one is named.
  const auto refused = model->first_refused_change(
      {{"K_x_N_per_m", 4000.0}, {"F_rmpinit", 2.0}, {"B_x_Ns_per_m", -1}});
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->first, 1u);
  EXPECT_NE(refused->second.find("F_rmpinit: found 2"), std::string::npos) << refused->second;
  const auto unknown = model->first_refused_change({{"geometry.full_length_m", 20.0}});
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->first, 0u);
}

TEST(PluginLoad, TheModelSaysWhichSolverItsBodiesNeed) {
  const PluginLibrary lib = PluginLibrary::load("boom");
  for (const auto& [yaml, solver] :
       {std::pair{"boom:\n  model: analytical\n", SolverKind::kSequentialImpulse},
        std::pair{"boom:\n  model: none\n", SolverKind::kSequentialImpulse},
        std::pair{"boom:\n  model: constraint\n", SolverKind::kMlcpDantzig}}) {
    const YamlFile f = YamlFile::parse(yaml, "s.yaml");
    PluginSetup setup{f.root().map("boom")};
    setup.has_tanker_path = true;
    EXPECT_EQ(lib.load_model(setup)->solver(), solver) << yaml;
  }
}

TEST(PluginLoad, MissingPluginNamesItAndEveryPathSearched) {
  test::TempDir dir;
  ASSERT_EQ(setenv("BOOMSIM_PLUGIN_PATH", dir.path().c_str(), 1), 0);
  try {
    PluginLibrary::load("no_such_boom", {"/opt/elsewhere"});
    FAIL() << "no error";
  } catch (const PluginError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("plugin 'no_such_boom' not found: no file aar_plugin_no_such_boom.so"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find((dir.path() / "aar_plugin_no_such_boom.so").string()), std::string::npos) << m;
    EXPECT_NE(m.find(std::string(AAR_BUILD_DIR) + "/aar_plugin_no_such_boom.so"),
              std::string::npos)
        << m;  // the executable's directory
    EXPECT_NE(m.find("/opt/elsewhere/aar_plugin_no_such_boom.so"), std::string::npos) << m;
    EXPECT_NE(m.find("BOOMSIM_PLUGIN_PATH"), std::string::npos) << m;
  }
  // A file of the right name that is not a shared object: dlopen's reason is passed on.
  test::write_file(dir / "aar_plugin_broken.so", "not an ELF file");
  try {
    PluginLibrary::load("broken");
    FAIL() << "no error";
  } catch (const PluginError& e) {
    EXPECT_NE(std::string(e.what()).find("plugin 'broken': cannot load"), std::string::npos)
        << e.what();
  }
  unsetenv("BOOMSIM_PLUGIN_PATH");
}

}  // namespace
}  // namespace aar
