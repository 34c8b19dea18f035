// The blade_frequencies case kind run end to end with the real plugin loader.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rotorflow/core/plugin_loader.hpp"
#include "rotorflow/core/progress.hpp"
#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/structure_case/blade_frequencies.hpp"

using namespace rotorflow;
namespace fs = std::filesystem;

namespace {

struct Env {
  Registry registry;
  CaseKindTable kinds;
  Env() {
    PluginLoader loader({fs::path(ROTORFLOW_PLUGIN_DIR)});
    for (const char* name : {"librf_structure_flap_torsion.so", "librf_structure_full_beam.so"})
      if (fs::exists(fs::path(ROTORFLOW_PLUGIN_DIR) / name))
        loader.load_file(fs::path(ROTORFLOW_PLUGIN_DIR) / name, registry);
    register_structure_case_kinds(kinds);
  }
};

struct Result {
  nlohmann::json summary;
  fs::path out;
};

Result run_text(Env& env, const std::string& text, const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("rf_blade_case_" + name);
  fs::create_directories(dir);
  const fs::path file = dir / (name + ".info");
  std::ofstream(file) << text;
  const Case c = load_case(file.string(), {}, env.kinds, env.registry);
  Progress progress(true, false);
  Result res;
  res.out = dir;
  RunContext ctx{c, env.registry, dir, 1, std::nullopt, progress, res.summary};
  EXPECT_EQ(env.kinds.get("blade_frequencies").run(ctx), RunStatus::Converged);
  return res;
}

}  // namespace

TEST(BladeFrequenciesCase, UniformRotatingCantileverNondimensional) {
  Env env;
  const Result r = run_text(env,
                            "case { kind blade_frequencies }\n"
                            "structure { plugin flap_torsion; elements 20; torsion false }\n"
                            "blade { type uniform; radius 2; mass_per_length 3; ei_flap 50 }\n"
                            "rotor { omega_nondim 6; root hingeless }\n"
                            "analysis { modes 3; fan_points 4 }\n",
                            "uniform");
  // Hamza-Cherif & Houmat (shared/data/README.md): mu = 6 -> 7.3603.
  EXPECT_NEAR(r.summary["frequencies_nondim"][0].get<double>(), 7.3603, 7.3603 * 5e-3);
  EXPECT_EQ(r.summary["mode_labels"][0], "flap1");
  EXPECT_NEAR(r.summary["frequencies_per_rev"][0].get<double>(), 7.3603 / 6, 5e-3);
  std::ifstream fan(r.out / "fan_plot.csv");
  std::string line;
  int rows = 0;
  std::getline(fan, line);
  EXPECT_EQ(line.rfind("omega_ratio,", 0), 0u) << line;  // the header first: no comment line
  for (rows = 1; std::getline(fan, line);) rows += 1;
  EXPECT_EQ(rows, 1 + 4 * 3);  // header + speeds x modes
  // Mode shapes: 3 modes x 21 stations; the first flap mode is zero at the
  // clamped root and largest at the tip.
  std::ifstream shapes(r.out / "mode_shapes.csv");
  rows = 0;
  double w_root = 1, w_tip = 0;
  std::getline(shapes, line);
  EXPECT_EQ(line.rfind("mode,label,", 0), 0u) << line;
  while (std::getline(shapes, line)) {
    ++rows;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) v.push_back(std::atof(cell.c_str()));
    if (v[0] == 1 && v[2] == 0.0) w_root = v[5];
    if (v[0] == 1 && std::abs(v[2] - 2.0) < 1e-9) w_tip = v[5];
  }
  EXPECT_EQ(rows, 3 * 21);
  EXPECT_EQ(w_root, 0.0);
  EXPECT_GT(std::abs(w_tip), 0.1);
}

TEST(BladeFrequenciesCase, ArticulatedRigidFlap) {
  Env env;
  const Result r = run_text(env,
                            "case { kind blade_frequencies }\n"
                            "structure { plugin flap_torsion; elements 10; torsion false }\n"
                            "blade { type uniform; radius 1; mass_per_length 1; ei_flap 1e5 }\n"
                            "rotor { omega_rad_s 1; root articulated; hinge_offset 0.05 }\n"
                            "analysis { modes 2; fan_points 0 }\n",
                            "articulated");
  EXPECT_NEAR(r.summary["frequencies_per_rev"][0].get<double>(), std::sqrt(1 + 1.5 * 0.05 / 0.95), 1e-4);
}

TEST(BladeFrequenciesCase, OmegaMustBeGivenOnce) {
  Env env;
  EXPECT_THROW(run_text(env,
                        "case { kind blade_frequencies }\n"
                        "blade { type uniform; radius 1; mass_per_length 1; ei_flap 1 }\n"
                        "rotor { omega_rad_s 1; omega_nondim 2 }\n",
                        "both"),
               ConfigError);
  EXPECT_THROW(run_text(env,
                        "case { kind blade_frequencies }\n"
                        "blade { type tables; folder " ROTORFLOW_SHARED_DIR "/data/uh60a }\n"
                        "rotor { omega_nondim 2 }\n",
                        "nondim_tables"),
               ConfigError);
}

TEST(BladeFrequenciesCase, UnknownKeysAreReportedAtLoad) {
  Env env;
  const fs::path file = fs::temp_directory_path() / "rf_blade_case_bad.info";
  std::ofstream(file) << "case { kind blade_frequencies }\n"
                         "blade { type uniform; radius 1; mass_per_length 1; ei_flp 1 }\n"
                         "rotor { omega_rad_s 1; root hingless }\n";
  try {
    load_case(file.string(), {}, env.kinds, env.registry);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("ei_flp"), std::string::npos) << msg;
    EXPECT_NE(msg.find("hingless"), std::string::npos) << msg;
  }
}

namespace {

nlohmann::json run_file(Env& env, const std::string& file, const std::vector<std::string>& sets = {}) {
  const Case c = load_case(file, sets, env.kinds, env.registry);
  Progress progress(true, false);
  nlohmann::json summary;
  const fs::path out = fs::temp_directory_path() / ("rf_blade_case_" + c.name);
  fs::create_directories(out);
  RunContext ctx{c, env.registry, out, 1, std::nullopt, progress, summary};
  EXPECT_EQ(env.kinds.get(c.kind).run(ctx), RunStatus::Converged);
  return summary;
}

double per_rev(const nlohmann::json& s, const std::string& label) {
  for (std::size_t i = 0; i < s["mode_labels"].size(); ++i)
    if (s["mode_labels"][i] == label) return s["frequencies_per_rev"][i].get<double>();
  ADD_FAILURE() << "no mode " << label << " in " << s["mode_labels"].dump();
  return 0;
}

const std::string kCases = std::string(ROTORFLOW_SOURCE_DIR) + "/cases/";
// The case files find the tables beside the clone (../../shared from cases/);
// tests point at the configured shared folder so any checkout layout works.
const std::string kTables = "blade.folder=" ROTORFLOW_SHARED_DIR "/data/uh60a";

}  // namespace

TEST(BladeFrequenciesCase, PluginsAgreeOnAFlapOnlyUniformBlade) {
  // Same flap physics (no twist, no offsets): flap_torsion with torsion off and
  // the flap modes of full_beam must agree to round-off, hingeless and hinged.
  Env env;
  ASSERT_NE(env.registry.find("structure", "full_beam"), nullptr);
  for (const std::string root : {"hingeless", "articulated"}) {
    const std::string blade = "blade { type uniform; radius 5; mass_per_length 8; ei_flap 3e4; ei_lag 2e5; gj 1e4; "
                              "polar_inertia_per_length 0.05 }\n";
    const std::string rotor = "rotor { omega_rad_s 30; root " + root + "; hinge_offset 0.25 }\nanalysis { modes 8; fan_points 0 }\n";
    const Result a = run_text(env, "case { kind blade_frequencies }\nstructure { plugin flap_torsion; elements 16; torsion false }\n" + blade + rotor, "agree_ft_" + root);
    const Result b = run_text(env, "case { kind blade_frequencies }\nstructure { plugin full_beam; elements 16 }\n" + blade + rotor, "agree_fb_" + root);
    for (int k = 1; k <= 3; ++k) {
      const std::string label = "flap" + std::to_string(k);
      EXPECT_NEAR(per_rev(b.summary, label) / per_rev(a.summary, label), 1.0, 1e-8) << root << " " << label;
    }
  }
}

TEST(BladeFrequenciesCase, Uh60aNearPublishedFrequencies) {
  // Published UH-60A values quoted by issue 8: 1st lag ~0.27, 1st flap ~1.04,
  // 2nd flap ~2.8, 1st torsion ~4.3 per rev (the last with the pitch-link
  // flexibility, see below). The digitised fan
  // plot (shared/data/uh60a/fanplot_uh60a_bowen-davies-PhD.txt, Hz at
  // Omega = 27 rad/s): l1 1.2017, f1 4.4863, f2 12.2069, "f4" 20.9763 (a lag
  // mode by its slow growth with Omega), t1 22.3592.
  Env env;
  const nlohmann::json s = run_file(env, kCases + "uh60a_frequencies.info", {kTables});
  EXPECT_NEAR(per_rev(s, "lag1"), 0.27, 0.27 * 0.03);
  EXPECT_NEAR(per_rev(s, "flap1"), 1.04, 1.04 * 0.01);
  EXPECT_NEAR(per_rev(s, "flap2"), 2.8, 2.8 * 0.04);
  const double hz = 27.0 / (2 * 3.14159265358979);
  EXPECT_NEAR(per_rev(s, "torsion1") * hz, 22.3592, 22.3592 * 0.01);
  EXPECT_NEAR(per_rev(s, "lag2") * hz, 20.9763, 20.9763 * 0.01);
  EXPECT_NEAR(per_rev(s, "flap2") * hz, 12.2069, 12.2069 * 0.015);
  // With the fitted pitch-link spring of RESULTS.md, torsion1 comes to 4.3/rev.
  const nlohmann::json p = run_file(env, kCases + "uh60a_frequencies.info", {kTables, "rotor.pitch_link_stiffness=4e4"});
  EXPECT_NEAR(per_rev(p, "torsion1"), 4.3, 0.02);
}

TEST(BladeFrequenciesCase, ShippedCaseFilesRun) {
  Env env;
  const nlohmann::json a = run_file(env, kCases + "blade_articulated_rigid.info");
  EXPECT_NEAR(per_rev(a, "flap1"), std::sqrt(1 + 1.5 * 0.05 / 0.95), 1e-4);
  EXPECT_NEAR(per_rev(a, "lag1"), std::sqrt(1.5 * 0.05 / 0.95), 1e-4);
  const nlohmann::json u = run_file(env, kCases + "blade_uniform_rotating.info");
  EXPECT_NEAR(u["frequencies_nondim"][1].get<double>(), 7.3603, 7.3603 * 5e-3);  // flap1 (lag1 is lower)
  const nlohmann::json f = run_file(env, kCases + "blade_flap_torsion.info", {kTables});
  EXPECT_NEAR(per_rev(f, "flap1"), 1.04, 0.01);
}
