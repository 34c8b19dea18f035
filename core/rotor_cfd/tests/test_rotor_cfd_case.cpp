// The `rotor_cfd` case kind end to end on a small Caradonna-Tung C-H mesh,
// the roe plugin loaded through the real loader: an untwisted symmetric blade
// at zero collective in hover carries no thrust (the flow is symmetric about
// the chord plane), positive collective gives positive thrust and torque, the outputs
// follow DESIGN.md §5, and stations outside the blade are refused.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "built_plugins.hpp"
#include "rotorflow/core/progress.hpp"
#include "rotorflow/rotor_cfd/rotor_cfd_case.hpp"
#include "rotorflow/sdk/errors.hpp"

using namespace rotorflow;
namespace fs = std::filesystem;

namespace {

// The built plugins through the real loader (tests/support/built_plugins.hpp).
struct Env {
  const Registry& registry;
  CaseKindTable kinds;
  Env() : registry(load_built_plugins()) { register_rotor_cfd_case_kinds(kinds); }
  static const Registry& load_built_plugins() {
    using test_support::load_built_plugin;
    load_built_plugin("flux", "roe");
    load_built_plugin("turbulence", "none");
    load_built_plugin("wake_model", "prescribed_wake");
    return load_built_plugin("wake", "direct");
  }
};

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("rf_rotor_cfd_" + std::to_string(getpid())) / name;
  fs::create_directories(dir);
  return dir;
}

fs::path write_case(const fs::path& dir) {
  const fs::path f = dir / "hover.info";
  std::ofstream(f) << "case   { name hover_small; kind rotor_cfd }\n"
                      "blade  { planform caradonna_tung; root_cutout 0.2286 }\n"
                      "mesh   { type blade_ch; wrap 49; normal 13; span 9; tip_span 5; farfield_chords 6 }\n"
                      "rotor  { blades 2; collective_deg 0 }\n"
                      "flow   { tip_mach 0.439 }\n"
                      "flux   { plugin roe; limiter koren }\n"
                      "solver { mode steady; cfl 5; cfl_start 1; cfl_ramp 20; max_iterations 150; residual_drop 8 }\n"
                      "output { stations \"0.5 0.8\"; vtk false; plot3d false }\n";
  return f;
}

RunStatus run(Env& env, const fs::path& file, const std::vector<std::string>& sets, const fs::path& out,
              nlohmann::json& summary) {
  const Case c = load_case(file.string(), sets, env.kinds, env.registry);
  Progress progress(true, false);
  RunContext ctx{c, env.registry, out, 2, std::nullopt, progress, summary};
  return env.kinds.get(c.kind).run(ctx);
}

}  // namespace

TEST(RotorCfdCase, ZeroCollectiveCarriesNoThrustAndPositiveCollectiveLifts) {
  Env env;
  const fs::path dir = scratch("thrust");
  const fs::path file = write_case(dir);
  nlohmann::json zero, lift;
  run(env, file, {}, dir / "zero", zero);
  run(env, file, {"rotor.collective_deg=6"}, dir / "lift", lift);
  ASSERT_GT(lift["ct"].get<double>(), 1e-4);
  EXPECT_GT(lift["cq"].get<double>(), 0.0);
  // Symmetric to the level the run converges to: the residual of these hover
  // runs stalls near 3 orders (validation/rotor_cfd/RESULTS.md), and at 150
  // iterations |CT(0)| was 0.05 % of CT(6 deg) (1.8 % at 40 iterations).
  EXPECT_LT(std::abs(zero["ct"].get<double>()), 0.01 * lift["ct"].get<double>());
  // Outputs: one header line, then data.
  for (const char* f : {"history.csv", "sections.csv", "airloads.csv", "strips.csv"}) {
    std::ifstream in(dir / "lift" / f);
    std::string header;
    ASSERT_TRUE(std::getline(in, header)) << f;
    EXPECT_NE(header[0], '#') << f;
  }
  std::ifstream air(dir / "lift" / "airloads.csv");
  std::string line;
  std::getline(air, line);
  EXPECT_EQ(line, "r_R,psi_deg,M2cn,M2cm,M2cc");
  std::ifstream sec(dir / "lift" / "sections.csv");
  std::getline(sec, line);
  EXPECT_EQ(line, "r_R,x_c,surface,cp");
  int upper = 0, lower = 0;
  while (std::getline(sec, line)) (line.find(",upper,") != std::string::npos ? upper : lower)++;
  EXPECT_GT(upper, 10);
  EXPECT_EQ(upper, lower);
}

TEST(RotorCfdCase, StationsOutsideTheBladeAreRefused) {
  Env env;
  const fs::path dir = scratch("bad");
  const fs::path file = write_case(dir);
  EXPECT_THROW(load_case(file.string(), {"output.stations=0.5 1.2"}, env.kinds, env.registry), ConfigError);
  // Forward flight and cyclic pitch need the time-accurate mode.
  EXPECT_THROW(load_case(file.string(), {"flow.mu=0.2"}, env.kinds, env.registry), ConfigError);
  EXPECT_THROW(load_case(file.string(), {"rotor.theta1s_deg=-5"}, env.kinds, env.registry), ConfigError);
  nlohmann::json s;
  // Inside (0, 1) but inboard of the root cut-out's first strip: refused at run time.
  try {
    run(env, file, {"output.stations=0.1"}, dir / "root", s);
    ADD_FAILURE() << "station 0.1 inboard of the root cut-out accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("output.stations: radius"), std::string::npos) << e.what();
  }
}

TEST(RotorCfdCase, WakeInflowIsDownwashInsideTheTipVortexAndLowersThrust) {
  // inflow { model wake }: the prescribed (Landgrebe) wake of the blades' tip
  // vortices, through the mirror map between the blade frame and the wake's
  // hub frame (hover_wake.hpp). Inside the contracted tip-vortex cylinder the
  // induced velocity points down the shaft (lambda > 0), so the thrust falls
  // against the run without a wake; a wrong mirror or sign gives upwash.
  Env env;
  const fs::path dir = scratch("wake");
  const fs::path file = write_case(dir);
  nlohmann::json plain, wake;
  const std::vector<std::string> common = {"rotor.collective_deg=8", "solver.max_iterations=120"};
  run(env, file, common, dir / "plain", plain);
  std::vector<std::string> sets = common;
  for (const char* s : {"inflow.model=wake", "inflow.first_update=60", "inflow.update_every=1000", "wake.ct=0.00459",
                        "wake.turns=4"})
    sets.push_back(s);
  run(env, file, sets, dir / "wake", wake);
  EXPECT_EQ(wake["wake_updates"].get<int>(), 1);
  EXPECT_LT(wake["ct"].get<double>(), plain["ct"].get<double>());
  std::ifstream in(dir / "wake" / "inflow.csv");
  std::string line;
  std::getline(in, line);
  ASSERT_EQ(line, "r_R,lambda,radial,inplane");
  int inboard = 0;
  while (std::getline(in, line)) {
    double r = 0, lambda = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf", &r, &lambda), 2);
    if (r > 0.3 && r < 0.7) {
      EXPECT_GT(lambda, 0.0) << "r/R " << r;
      ++inboard;
    }
  }
  EXPECT_GT(inboard, 0);
  std::ifstream wk(dir / "wake" / "wake.csv");
  ASSERT_TRUE(std::getline(wk, line));
  EXPECT_EQ(line, "blade,filament,age_deg,x,y,z,gamma,core_radius");
}
