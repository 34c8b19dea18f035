// The `airfoil` case kind end to end: a case file through the framework's
// validation, the run, and the outputs of DESIGN.md §5.
#include <gtest/gtest.h>
#include <string>
#include <unistd.h>

#include <filesystem>
#include <optional>
#include <utility>
#include <fstream>

#include "airfoil_fixture.hpp"
#include "rotorflow/core/plugin_loader.hpp"
#include "rotorflow/core/case_kind.hpp"
#include "rotorflow/flow/airfoil_case.hpp"
#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/sdk/turbulence_model.hpp"

using namespace rotorflow;

namespace {
// The Euler case never calls the turbulence model; the framework only needs a
// `none` entry to validate the default turbulence block. (Two plugin object
// libraries cannot be linked into one test: each defines the manifest.)
class NoTurbulenceDouble final : public TurbulenceModel {
 public:
  static ParamSchema valid_params() { return {}; }
  explicit NoTurbulenceDouble(const Params&) {}
  int transport_equations() const override { return 0; }
  void eddy_viscosity(const TurbulenceBlock&, double*) override {}
  double advance(const TurbulenceBlock&, const double*) override { return 0.0; }
};

struct Env {
  CaseKindTable table;
  Registry registry;
  Env() {
    register_flow_case_kinds(table);
    // The built roe plugin through the real loader (core tests link no plugin).
    PluginLoader({std::filesystem::path(ROTORFLOW_PLUGIN_DIR)})
        .load_file(std::filesystem::path(ROTORFLOW_PLUGIN_DIR) / "librf_flux_roe.so", registry);
    registry.add<TurbulenceModel, NoTurbulenceDouble>("none", "test", "none");
  }
};

std::filesystem::path write_case(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / ("rotorflow_airfoil_case_test_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / name;
  std::ofstream(file) << text;
  return file;
}

// Writes NAME.info, runs it as an unsteady airfoil case of `steps` steps
// (optionally from a checkpoint) and returns its output folder and summary.
std::pair<std::filesystem::path, nlohmann::json> run_unsteady(Env& env, const std::string& name,
                                                              const std::string& text, int steps,
                                                              std::optional<std::filesystem::path> restart) {
  const auto file = write_case(name + ".info", text);
  const Case c = load_case(file.string(), {}, env.table, env.registry);
  const auto out = file.parent_path() / ("out_" + name);
  std::filesystem::create_directories(out);
  Progress progress(true, false);
  nlohmann::json summary = nlohmann::json::object();
  RunContext ctx{c, env.registry, out, 1, restart, progress, summary};
  const RunStatus status = env.table.get("airfoil").run(ctx);
  EXPECT_EQ(summary.at("steps").get<int>(), steps);
  // Converged only if every step of this run met the subiteration tolerance.
  const int total = summary.at("steps_total").get<int>(), met = summary.at("steps_converged").get<int>();
  EXPECT_LE(met, total);
  EXPECT_EQ(status, met == total ? RunStatus::Converged : RunStatus::MaxIterations);
  return {out, summary};
}
}  // namespace

TEST(AirfoilCase, RunsAndWritesTheOutputs) {
  Env env;
  const auto file = write_case("small.info",
                               "; small\n"
                               "case       { name small; kind airfoil }\n"
                               "geometry   { type airfoil; airfoil naca0012_sharp }\n"
                               "mesh       { type c_mesh; wrap 65; normal 17; farfield_chords 20 }\n"
                               "flow       { mach 0.5; alpha_deg 1.25 }\n"
                               "flux       { plugin roe; limiter van_leer }\n"
                               "turbulence { plugin none }\n"
                               "solver     { mode steady; cfl 20; max_iterations 60; residual_drop 10 }\n"
                               "output     { every 20 }\n");
  const Case c = load_case(file.string(), {}, env.table, env.registry);
  const auto out = file.parent_path() / "out";
  std::filesystem::create_directories(out);
  Progress progress(true, false);
  nlohmann::json summary = nlohmann::json::object();
  RunContext ctx{c, env.registry, out, 1, std::nullopt, progress, summary};
  const RunStatus st = env.table.get("airfoil").run(ctx);
  EXPECT_EQ(st, RunStatus::MaxIterations);
  for (const char* key : {"cl", "cd", "cm", "cd_pressure", "cd_friction", "iterations", "residual_drop"})
    EXPECT_TRUE(summary.contains(key)) << key;
  EXPECT_EQ(summary["iterations"].get<int>(), 60);
  EXPECT_GT(summary["cl"].get<double>(), 0.05);
  EXPECT_EQ(summary["cd_friction"].get<double>(), 0.0);
  for (const char* f : {"history.csv", "surface.csv", "grid.xyz", "solution.q", "flow.vts", "checkpoint.bin"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  // history.csv: header and one row per iteration.
  std::ifstream h(out / "history.csv");
  std::string line;
  int rows = 0;
  bool header = false;
  while (std::getline(h, line)) {
    if (line.rfind("iteration,time,residual", 0) == 0) header = true;
    if (!line.empty() && std::isdigit(static_cast<unsigned char>(line[0]))) ++rows;
  }
  EXPECT_TRUE(header);
  EXPECT_EQ(rows, 60);

  // Restart from the checkpoint continues the iteration count.
  const auto out2 = file.parent_path() / "out2";
  std::filesystem::create_directories(out2);
  const Case c2 = load_case(file.string(), {"solver.max_iterations=80"}, env.table, env.registry);
  nlohmann::json summary2 = nlohmann::json::object();
  RunContext ctx2{c2, env.registry, out2, 1, out / "checkpoint.bin", progress, summary2};
  env.table.get("airfoil").run(ctx2);
  EXPECT_EQ(summary2["iterations"].get<int>(), 80);
  std::filesystem::remove_all(file.parent_path());
}

TEST(AirfoilCase, UnknownFlowKeyIsReported) {
  Env env;
  const auto file = write_case("bad.info",
                               "case { name bad; kind airfoil }\n"
                               "geometry { type airfoil; airfoil naca0012 }\n"
                               "mesh { type c_mesh; wrap 65; normal 17 }\n"
                               "flow { mach 0.5; alpha 1.25 }\n");
  try {
    load_case(file.string(), {}, env.table, env.registry);
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("alpha"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(file.parent_path());
}

TEST(AirfoilCase, SurfaceCpOfTheSymmetricSectionAtZeroLift) {
  // NACA 0012 at alpha = 0, M = 0.5: no lift, no moment, and the leading-edge
  // Cp near the isentropic stagnation value Cp0 = ((1 + 0.2 M^2)^3.5 - 1) /
  // (0.7 M^2) = 1.064. On this coarse mesh the leading-edge wall pressure
  // overshoots Cp0: by 0.17 with the flux (Riemann) wall pressure, by 0.11 with
  // the extrapolated one (the stagnation point lies between cell centres, and
  // the first cell's velocity is not tangent to the wall face there), hence the
  // one-sided tolerance. The residual stalls near 5 orders at alpha = 0 (van
  // Leer limiter), enough for the symmetry checks.
  const grid::Grid g = flow::fixtures::naca0012_c_mesh(97, 25);
  const double m2 = 0.25, cp0 = (std::pow(1 + 0.2 * m2, 3.5) - 1) / (0.7 * m2);
  for (auto wp : {flow::FlowConditions::WallPressure::Flux, flow::FlowConditions::WallPressure::Extrapolated}) {
    flow::FlowConditions fc = flow::fixtures::naca_flow(0.5, 0.0);
    fc.wall_pressure = wp;
    flow::FlowSolver s(g, fc, flow::fixtures::roe("van_leer"));
    flow::SteadySettings st;
    st.max_iterations = 2000;
    st.residual_drop = 9;
    flow::SteadyDriver d(s, st);
    const auto res = d.run();
    double cp_max = -1e9;
    for (const auto& p : s.surface()) {
      cp_max = std::max(cp_max, p.cp);
      EXPECT_EQ(p.z, 0.0);
    }
    std::printf("drop %.2f CL %.2e CM %.2e CD %.5f Cp max %.4f (Cp0 %.4f)\n", res.residual_drop, s.forces().cl,
                s.forces().cm, s.forces().cd, cp_max, cp0);
    EXPECT_GE(res.residual_drop, 4.5);
    EXPECT_GT(cp_max, cp0 - 0.05);
    EXPECT_LT(cp_max, cp0 + 0.2);
    EXPECT_NEAR(s.forces().cl, 0.0, 1e-6);
    EXPECT_NEAR(s.forces().cm, 0.0, 1e-6);
  }
}

// Unsteady case through the case kind: a pitching airfoil, loads.csv columns
// and rows, alpha_deg following the prescribed pitch, and --restart of the
// checkpoint of a shorter run giving the same final loads.
TEST(AirfoilCase, UnsteadyStatusSaysWhichStepsMetTheSubiterationTolerance) {
  // A step converges when its subiterations reduce R* by the tolerance; one
  // subiteration can never show a drop, so with subiterations 1 no step
  // converges and the run must not say "converged". With a loose tolerance
  // (a factor 2) and room to reach it, every step does.
  Env env;
  auto text = [](const std::string& sub) {
    return "case       { name pitch_status; kind airfoil }\n"
           "geometry   { type airfoil; airfoil naca0012_sharp }\n"
           "mesh       { type c_mesh; wrap 49; normal 13; farfield_chords 20 }\n"
           "flow       { mach 0.6; alpha_deg 0 }\n"
           "flux       { plugin roe; limiter van_leer }\n"
           "turbulence { plugin none }\n"
           "motion     { type pitch; mean_deg 2; amplitude_deg 2; reduced_frequency 0.1; pivot_x 0.25 }\n"
           "solver     { mode unsteady; dt 0.5; steps 3; steady_start 20; " + sub + " }\n"
           "output     { vtk false; plot3d false }\n";
  };
  for (const auto& [sub, expect_all] : {std::pair<std::string, bool>{"subiterations 1; subiteration_tolerance 1e-6", false},
                                        std::pair<std::string, bool>{"subiterations 40; subiteration_tolerance 0.5", true}}) {
    // run_unsteady checks the status: converged exactly when every step met the tolerance.
    const auto summary = run_unsteady(env, "status", text(sub), 3, std::nullopt).second;
    EXPECT_EQ(summary.at("steps_total").get<int>(), 3) << sub;
    EXPECT_EQ(summary.at("steps_converged").get<int>(), expect_all ? 3 : 0) << sub;
  }
}

TEST(AirfoilCase, UnsteadyPitchWritesLoadsAndRestarts) {
  Env env;
  auto text = [](int steps) {
    return "case       { name pitch; kind airfoil }\n"
           "geometry   { type airfoil; airfoil naca0012_sharp }\n"
           "mesh       { type c_mesh; wrap 49; normal 13; farfield_chords 20 }\n"
           "flow       { mach 0.6; alpha_deg 0 }\n"
           "flux       { plugin roe; limiter van_leer }\n"
           "turbulence { plugin none }\n"
           "motion     { type pitch; mean_deg 2; amplitude_deg 2; reduced_frequency 0.1; pivot_x 0.25 }\n"
           "solver     { mode unsteady; dt 0.5; steps " +
           std::to_string(steps) +
           "; subiterations 5; steady_start 20 }\n"
           "output     { every 2; vtk false; plot3d false }\n";
  };
  auto run = [&](const std::string& name, int steps, std::optional<std::filesystem::path> restart) {
    return run_unsteady(env, name, text(steps), steps, restart);
  };
  const auto [out_full, sum_full] = run("full", 6, std::nullopt);
  std::ifstream loads(out_full / "loads.csv");
  std::string line, header;
  std::vector<std::string> rows;
  // One header line, then data (DESIGN.md §5: no comment lines).
  std::getline(loads, header);
  while (std::getline(loads, line)) rows.push_back(line);
  EXPECT_EQ(header, "s,time,cl,cd,cm,cn,alpha_deg");
  ASSERT_EQ(rows.size(), 6u);
  // Last row: t = 3, s = 2 M t = 3.6, alpha = 2 + 2 sin(2 k M t) deg.
  double s, t, cl, cd, cm, cn, al;
  ASSERT_EQ(std::sscanf(rows.back().c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf", &s, &t, &cl, &cd, &cm, &cn, &al), 7);
  EXPECT_NEAR(s, 3.6, 1e-9);
  EXPECT_NEAR(al, 2.0 + 2.0 * std::sin(2 * 0.1 * 0.6 * 3.0), 1e-9);
  EXPECT_GT(cl, 0.1);  // pitched nose-up: positive lift
  const auto [out_a, sum_a] = run("first", 4, std::nullopt);
  const auto [out_b, sum_b] = run("rest", 6, out_a / "checkpoint.bin");
  EXPECT_EQ(sum_b.at("cl").get<double>(), sum_full.at("cl").get<double>());
  EXPECT_EQ(sum_b.at("cm").get<double>(), sum_full.at("cm").get<double>());
}

TEST(AirfoilCase, LaminarRunReportsFrictionAndCf) {
  // flow.reynolds makes the run viscous (no-slip wall from `mesh.wall
  // viscous`, turbulence none = laminar): cd_friction > 0, cd = cd_pressure +
  // cd_friction, cf in surface.csv (positive on most of the wall at alpha 2),
  // cf_at_x in summary.json. A turbulence model without reynolds is refused.
  Env env;
  const auto file = write_case("laminar.info",
                               "case       { name laminar; kind airfoil }\n"
                               "geometry   { type airfoil; airfoil naca0012_sharp }\n"
                               "mesh       { type c_mesh; wrap 65; normal 33; farfield_chords 20; wall viscous; "
                               "wall_spacing 2e-3 }\n"
                               "flow       { mach 0.5; alpha_deg 2; reynolds 5000; temperature_k 300 }\n"
                               "flux       { plugin roe; limiter van_leer }\n"
                               "turbulence { plugin none }\n"
                               "solver     { cfl 20; max_iterations 300; residual_drop 12 }\n"
                               "output     { vtk false; plot3d false; cf_at_x 0.5 }\n");
  const Case c = load_case(file.string(), {}, env.table, env.registry);
  const auto out = file.parent_path() / "out_laminar";
  std::filesystem::create_directories(out);
  Progress progress(true, false);
  nlohmann::json summary = nlohmann::json::object();
  RunContext ctx{c, env.registry, out, 1, std::nullopt, progress, summary};
  env.table.get("airfoil").run(ctx);
  const double cd = summary["cd"].get<double>(), cdf = summary["cd_friction"].get<double>();
  std::printf("laminar NACA 0012 Re 5000: CL %.4f CD %.5f (friction %.5f), cf(0.5) %.5f\n",
              summary["cl"].get<double>(), cd, cdf, summary["cf_at_x0.5"].get<double>());
  // Blasius on both sides at Re_c = 5000: CD_f ~ 2 x 1.328 / sqrt(5000) = 0.0376;
  // the thick laminar layer of the airfoil after 300 iterations: same order
  // (measured 0.0329, CD 0.068, cf(0.5) 0.0117).
  EXPECT_GT(cdf, 0.015);
  EXPECT_LT(cdf, 0.08);
  EXPECT_NEAR(summary["cd_pressure"].get<double>() + cdf, cd, 1e-15);
  EXPECT_GT(summary["cf_at_x0.5"].get<double>(), 0.0);
  std::ifstream sf(out / "surface.csv");
  std::string line;
  int positive = 0, rows = 0;
  while (std::getline(sf, line)) {
    if (line.empty() || !(std::isdigit(static_cast<unsigned char>(line[0])) || line[0] == '-')) continue;
    const double cf = std::stod(line.substr(line.rfind(',') + 1));
    ++rows;
    if (cf > 0) ++positive;
  }
  EXPECT_GE(rows, 40);  // the wall faces of the 65-point wrap
  EXPECT_GT(positive, rows / 2);

  const auto bad = write_case("turbulent_euler.info",
                              "case { name t; kind airfoil }\n"
                              "geometry { type airfoil; airfoil naca0012 }\n"
                              "mesh { type c_mesh; wrap 65; normal 17 }\n"
                              "flow { mach 0.5 }\n"
                              "turbulence { plugin none }\n");
  // (a stand-in registered under the model's name: the check is the case kind's)
  env.registry.add<TurbulenceModel, NoTurbulenceDouble>("spalart_allmaras", "test", "stand-in");
  const Case cb = load_case(bad.string(), {"turbulence.plugin=spalart_allmaras"}, env.table, env.registry);
  nlohmann::json s2 = nlohmann::json::object();
  RunContext ctx2{cb, env.registry, out, 1, std::nullopt, progress, s2};
  EXPECT_THROW(env.table.get("airfoil").run(ctx2), ConfigError);
  std::filesystem::remove_all(file.parent_path());
}

TEST(AirfoilCase, ViscousUnsteadyPitchRunsAndRestarts) {
  // solver.mode unsteady with flow.reynolds (was a ConfigError before viscous
  // dual time stepping): a laminar pitching airfoil with its no-slip wall
  // moving with the grid; friction in the summary, restart bit for bit.
  Env env;
  auto text = [](int steps) {
    return "case       { name vpitch; kind airfoil }\n"
           "geometry   { type airfoil; airfoil naca0012_sharp }\n"
           "mesh       { type c_mesh; wrap 49; normal 17; farfield_chords 20; wall viscous; wall_spacing 2e-3 }\n"
           "flow       { mach 0.5; alpha_deg 0; reynolds 5000; temperature_k 300 }\n"
           "flux       { plugin roe; limiter van_leer }\n"
           "turbulence { plugin none }\n"
           "motion     { type pitch; mean_deg 2; amplitude_deg 2; reduced_frequency 0.1; pivot_x 0.25 }\n"
           "solver     { mode unsteady; dt 0.5; steps " +
           std::to_string(steps) +
           "; subiterations 5; steady_start 50 }\n"
           "output     { every 2; vtk false; plot3d false }\n";
  };
  auto run = [&](const std::string& name, int steps, std::optional<std::filesystem::path> restart) {
    return run_unsteady(env, name, text(steps), steps, restart);
  };
  const nlohmann::json full = run("vfull", 6, std::nullopt).second;
  const double cdf = full.at("cd_friction").get<double>();
  std::printf("laminar pitching NACA 0012 Re 5000: CL %.4f CD %.5f (friction %.5f)\n", full.at("cl").get<double>(),
              full.at("cd").get<double>(), cdf);
  // Blasius order 2 x 1.328 / sqrt(5000) = 0.038 (measured 0.050 on this coarse 48x16 grid).
  EXPECT_GT(cdf, 0.01);
  EXPECT_LT(cdf, 0.1);
  EXPECT_NEAR(full.at("cd_pressure").get<double>() + cdf, full.at("cd").get<double>(), 1e-15);
  EXPECT_GT(full.at("cl").get<double>(), 0.05);
  const auto first_out = run("vfirst", 4, std::nullopt).first;
  const nlohmann::json rest = run("vrest", 6, first_out / "checkpoint.bin").second;
  EXPECT_EQ(rest.at("cl").get<double>(), full.at("cl").get<double>());
  EXPECT_EQ(rest.at("cd_friction").get<double>(), cdf);
}
