// The blade_response case kind end to end: force-summation loads and hub
// loads against analytic references, the two plugins agreeing on a flap-only
// blade, and the shipped case files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "rotorflow/core/plugin_loader.hpp"
#include "rotorflow/core/progress.hpp"
#include "rotorflow/structure_case/blade_response.hpp"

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

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("rf_blade_response_" + std::to_string(getpid())) / name;
  fs::create_directories(dir);
  return dir;
}

nlohmann::json run(Env& env, const fs::path& file, const std::vector<std::string>& sets, const fs::path& out) {
  const Case c = load_case(file.string(), sets, env.kinds, env.registry);
  Progress progress(true, false);
  nlohmann::json summary;
  RunContext ctx{c, env.registry, out, 1, std::nullopt, progress, summary};
  EXPECT_EQ(env.kinds.get(c.kind).run(ctx), RunStatus::Converged);
  return summary;
}

nlohmann::json run_text(Env& env, const std::string& text, const std::string& name) {
  const fs::path dir = scratch(name);
  std::ofstream(dir / (name + ".info")) << text;
  return run(env, dir / (name + ".info"), {}, dir);
}

const std::string kCases = std::string(ROTORFLOW_SOURCE_DIR) + "/cases/";
const std::string kTables = "blade.folder=" ROTORFLOW_SHARED_DIR "/data/uh60a";

}  // namespace

TEST(BladeResponseCase, HoverLockNumberFlapping) {
  // cases/blade_response_hover_lock.info: rigid hinged blade (e = 0), Lock
  // number gamma = rho a c R^4 / I_b = 8 from the case's numbers; beta0 =
  // gamma theta0 / 8 (nu = 1), beta1c = -theta1s (1/rev resonance limited by
  // the aerodynamic damping of the state-dependent airload), beta1s = 0.
  Env env;
  const nlohmann::json s = run(env, kCases + "blade_response_hover_lock.info", {}, scratch("hover"));
  const double gamma = s["lock_number"].get<double>(), deg = std::numbers::pi / 180;
  EXPECT_NEAR(gamma, 8.0, 1e-3);
  const auto& tip = s["tip_flap_harmonics_m"];
  EXPECT_NEAR(tip["cos"][0].get<double>(), gamma * 6 * deg / 8, 1e-4 * 6 * deg);
  EXPECT_NEAR(tip["cos"][1].get<double>(), 2 * deg, 1e-4 * 2 * deg);
  EXPECT_NEAR(tip["sin"][1].get<double>(), 0.0, 1e-4 * 2 * deg);
  EXPECT_LT(s["hub_filter_leak"].get<double>(), 1e-12);
}

TEST(BladeResponseCase, UniformBladeHubMeansAndFilter) {
  // cases/blade_response_uniform.info: normal force 600 r/R N/m (mean), chord
  // force 30 r/R N/m (mean), r from 0.4 to 8 m, 4 blades: mean thrust
  // 4 int q dr = 9576 N, mean torque -4 int c r dr = -2559.68 N m (inertial
  // loads of a periodic motion average out); only 0 and 4/rev in the hub.
  Env env;
  const fs::path out = scratch("uniform");
  const nlohmann::json s = run(env, kCases + "blade_response_uniform.info", {}, out);
  EXPECT_NEAR(s["hub_mean"]["Fz_N"].get<double>(), 4 * 600.0 / 8 * (64 - 0.16) / 2, 1e-8 * 9576);
  EXPECT_NEAR(s["hub_mean"]["Mz_Nm"].get<double>(), -4 * 30.0 / 8 * (512 - 0.064) / 3, 1e-8 * 2560);
  EXPECT_NEAR(s["root_loads_mean"]["flap_shear_N"].get<double>(), 600.0 / 8 * (64 - 0.16) / 2, 1e-8 * 2394);
  EXPECT_LT(s["hub_filter_leak"].get<double>(), 1e-12);
  EXPECT_GT(s["hub_vibratory"]["Fz_N"].get<double>(), 1.0);
  // Centrifugal tension at the root: Omega^2 m (R^2 - r0^2) / 2.
  EXPECT_NEAR(s["root_loads_mean"]["radial_N"].get<double>(), 27.0 * 27 * 10 * (64 - 0.16) / 2, 1e-3);
  for (const char* f : {"response.csv", "sectional_loads.csv", "root_loads.csv", "hub_loads.csv", "hub_harmonics.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  // sectional_loads.csv: 72 azimuths x 21 stations + header.
  std::ifstream csv(out / "sectional_loads.csv");
  std::string line;
  int rows = 0;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("r_m,psi_deg,", 0), 0u) << line;  // the header first: no comment line
  for (rows = 1; std::getline(csv, line);) rows += 1;
  EXPECT_EQ(rows, 1 + 72 * 21);
}

TEST(BladeResponseCase, PluginsAgreeOnFlapOnlyLoads) {
  // No twist, no offsets, normal load only: flap_torsion (torsion off, 3 flap
  // modes) and full_beam (4 modes: flap1-3 and the unexcited lag1)
  // must give the same flap loads and hub loads, hingeless and hinged.
  Env env;
  for (const std::string root : {"hingeless", "articulated"}) {
    const std::string rest =
        "blade { type uniform; radius 5; mass_per_length 8; ei_flap 3e4; ei_lag 2e6; gj 1e5; polar_inertia_per_length 0.05 }\n"
        "rotor { omega_rad_s 30; root " + root + "; hinge_offset 0.25; blades 4 }\n"
        "airloads { type harmonic; azimuths 48; span linear; normal_cos 300,60,20,10,8,5; normal_sin 0,90,15,8,4,3 }\n";
    const nlohmann::json a = run_text(env, "case { kind blade_response }\nstructure { plugin flap_torsion; elements 16; torsion false; response_modes 3 }\n" + rest, "ft_" + root);
    const nlohmann::json b = run_text(env, "case { kind blade_response }\nstructure { plugin full_beam; elements 16; response_modes 4 }\n" + rest, "fb_" + root);
    ASSERT_EQ(b["mode_labels"][2], "flap2") << b["mode_labels"].dump();
    ASSERT_EQ(b["mode_labels"][3], "flap3") << b["mode_labels"].dump();
    for (const char* q : {"flap_shear_N", "flap_moment_Nm", "radial_N"})
      EXPECT_NEAR(a["root_loads_mean"][q].get<double>(), b["root_loads_mean"][q].get<double>(),
                  1e-7 * std::abs(b["root_loads_mean"]["flap_shear_N"].get<double>()) * 5) << root << " " << q;
    for (const char* q : {"Fz_N", "Mx_Nm", "My_Nm"}) {
      const double va = a["hub_vibratory"][q].get<double>(), vb = b["hub_vibratory"][q].get<double>();
      EXPECT_NEAR(va / vb, 1.0, 1e-6) << root << " " << q;
    }
    for (int h = 0; h < 5; ++h)
      EXPECT_NEAR(a["tip_flap_harmonics_m"]["cos"][h].get<double>(), b["tip_flap_harmonics_m"]["cos"][h].get<double>(),
                  1e-8) << root << " " << h;
  }
}

TEST(BladeResponseCase, DeformedFrameAndBadInput) {
  // The frame key reaches the model: on the uniform case the deformed frame
  // (Eq. 2.43) changes the loads at second order and needs Newton iterations.
  Env env;
  const nlohmann::json u = run(env, kCases + "blade_response_uniform.info", {}, scratch("und"));
  const nlohmann::json d = run(env, kCases + "blade_response_uniform.info", {"airloads.frame=deformed"}, scratch("def"));
  EXPECT_EQ(d["airload_frame"], "deformed");
  EXPECT_GE(d["newton_iterations"].get<int>(), 1);
  const double fu = u["hub_mean"]["Fz_N"].get<double>(), fd = d["hub_mean"]["Fz_N"].get<double>();
  EXPECT_NE(fu, fd);
  EXPECT_NEAR(fd / fu, 1.0, 1e-2);
  EXPECT_THROW(load_case(kCases + "blade_response_uniform.info", {"airloads.azimuths=70"}, env.kinds, env.registry);
               run(env, kCases + "blade_response_uniform.info", {"airloads.azimuths=70"}, scratch("bad")),
               ConfigError);
}

TEST(BladeResponseCase, Uh60aForwardFlightCaseRuns) {
  // cases/uh60a_response.info (hand-set controls, quasi-steady airload with the
  // response in the loop, deformed frame): the loads path on the real blade.
  // Only 0 and 4/rev reach the hub; the thrust is in the UH-60A range
  // (60-90 kN at these controls); Newton iterates on the state-dependent load.
  Env env;
  const nlohmann::json s = run(env, kCases + "uh60a_response.info", {kTables}, scratch("uh60a"));
  EXPECT_LT(s["hub_filter_leak"].get<double>(), 1e-12);
  EXPECT_GT(s["hub_mean"]["Fz_N"].get<double>(), 6e4);
  EXPECT_LT(s["hub_mean"]["Fz_N"].get<double>(), 9e4);
  EXPECT_GT(s["hub_vibratory"]["Fz_N"].get<double>(), 0.0);
  EXPECT_GE(s["newton_iterations"].get<int>(), 2);
  EXPECT_LT(s["hub_mean"]["Mz_Nm"].get<double>(), 0.0);  // drag torque opposes the rotation
}

TEST(BladeResponseCase, LinearisedForceSummationZeroHingeMomentsOnUh60a) {
  // The hinge moments of the full force summation in uh60a_response (1.6 and
  // 1.0 kN m, second-order terms) vanish with force_summation linear (up to the modal truncation); the
  // hub thrust changes little (it is a force sum, not a moment).
  Env env;
  const fs::path out = scratch("uh60a_linear");
  const nlohmann::json s = run(env, kCases + "uh60a_response.info", {kTables, "airloads.force_summation=linear"}, out);
  EXPECT_EQ(s["force_summation"], "linear");
  std::ifstream csv(out / "root_loads.csv");
  std::string line;
  double flap = 0, lag = 0, shear = 0;
  std::getline(csv, line);  // header
  while (std::getline(csv, line)) {
    std::stringstream ss(line);
    std::vector<double> v;
    for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
    shear = std::max(shear, std::abs(v[3]));
    flap = std::max(flap, std::abs(v[5]));
    lag = std::max(lag, std::abs(v[6]));
  }
  EXPECT_GT(shear, 1e4);
  // Left: the modal truncation (8 modes), 0.8 and 1.4 N m, against 1.6 and
  // 1.0 kN m with the full summation: < 1e-5 of shear x radius.
  EXPECT_LT(flap, 1e-5 * shear * 8.178);
  EXPECT_LT(lag, 1e-5 * shear * 8.178);
}
