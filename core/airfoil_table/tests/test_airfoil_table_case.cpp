// The airfoil_table case kind end to end on a coarse 65x17 Euler C-mesh: table
// entries against standalone airfoil runs, the symmetry of a symmetric section,
// the C81 file read back by the lifting-line reader, and the time-accurate
// fallback for a point without a steady state (thesis Section 3.1.2).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "rotorflow/liftingline/c81_table.hpp"
#include "table_fixture.hpp"

using namespace rotorflow;
using namespace rotorflow::airfoil_table::testing;

namespace {

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

// table.csv rows as column -> text.
std::vector<std::map<std::string, std::string>> read_table_csv(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    // DESIGN.md §5: one header line, then data, no comment lines.
    EXPECT_FALSE(line.empty() || line[0] == '#') << file << ": " << line;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (header.empty()) {
      header = cells;
      continue;
    }
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

double num(const std::map<std::string, std::string>& row, const std::string& key) { return std::stod(row.at(key)); }

}  // namespace

TEST(AirfoilTableCase, EntryEqualsAStandaloneAirfoilRunAndTheC81ReadsBack) {
  Env env;
  const fs::path dir = temp_dir("entry");
  const std::string blocks = coarse_blocks(300, 10);
  const fs::path table = write_case(dir, "table.info",
                                    "case { name entry; kind airfoil_table }\n" + blocks +
                                        "table { machs 0.4,0.6; alphas_deg -2,3; airfoil_name TEST0012 }\n");
  const RunResult t = run_case(env, table, dir / "out", 2);
  EXPECT_EQ(t.status, RunStatus::MaxIterations);  // 300 iterations: the residual is still falling
  EXPECT_EQ(t.summary["points"].get<int>(), 4);
  EXPECT_EQ(t.summary["max_iterations"].get<int>(), 4);
  EXPECT_EQ(t.summary["averaged"].get<int>(), 0);  // still converging: no time-accurate rerun
  EXPECT_EQ(t.summary["failed"].get<int>(), 0);
  EXPECT_EQ(t.summary["c81_file"].get<std::string>(), "table.c81");
  for (const char* f : {"table.csv", "table.c81",
                        "points/M0.60_a3.00/history.csv", "points/M0.60_a3.00/surface.csv",
                        "points/M0.60_a3.00/case.info", "points/M0.60_a3.00/summary.json"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;

  // The same point as an `airfoil` case of its own, on one thread.
  const fs::path single = write_case(dir, "single.info",
                                     "case { name single; kind airfoil }\n" + blocks +
                                         "flow { mach 0.6; alpha_deg 3 }\n");
  const RunResult a = run_case(env, single, dir / "single", 1);
  EXPECT_EQ(a.status, RunStatus::MaxIterations);
  const nlohmann::json p = read_json(dir / "out/points/M0.60_a3.00/summary.json");
  for (const char* k : {"cl", "cd", "cm"}) EXPECT_EQ(p[k].get<double>(), a.summary[k].get<double>()) << k;
  EXPECT_EQ(p["iterations"].get<int>(), 300);

  // table.csv holds the same numbers (10 significant digits).
  const auto rows = read_table_csv(dir / "out/table.csv");
  ASSERT_EQ(rows.size(), 4u);
  const auto& row = rows[3];  // Mach-major: (0.4,-2) (0.4,3) (0.6,-2) (0.6,3)
  EXPECT_EQ(num(row, "mach"), 0.6);
  EXPECT_EQ(num(row, "alpha_deg"), 3.0);
  EXPECT_EQ(row.at("status"), "max_iterations");
  EXPECT_NE(row.at("steady_check"), "oscillating");  // early, still converging
  EXPECT_NEAR(num(row, "cl"), a.summary["cl"].get<double>(), 1e-9 * std::abs(a.summary["cl"].get<double>()));
  EXPECT_NEAR(num(row, "cm"), a.summary["cm"].get<double>(), 1e-9 * std::abs(a.summary["cm"].get<double>()) + 1e-15);

  // The lifting-line reader reads the C81 file back to the table's numbers, as
  // far as the 7-column fields hold them.
  const liftingline::C81Table c81 = liftingline::read_c81(dir / "out/table.c81");
  EXPECT_EQ(c81.title, "TEST0012");
  EXPECT_EQ(c81.cl.mach, (std::vector<double>{0.4, 0.6}));
  EXPECT_EQ(c81.cd.alpha_deg, (std::vector<double>{-2, 3}));
  for (std::size_t j = 0; j < 2; ++j)
    for (std::size_t i = 0; i < 2; ++i) {
      const nlohmann::json s = read_json(dir / "out/points" / rows[j * 2 + i].at("folder") / "summary.json");
      const liftingline::C81Coefficient* got[3] = {&c81.cl, &c81.cd, &c81.cm};
      const char* keys[3] = {"cl", "cd", "cm"};
      for (int k = 0; k < 3; ++k) {
        const double v = s[keys[k]].get<double>();
        EXPECT_EQ(got[k]->at(i, j), std::stod(liftingline::format_c81_field(v))) << keys[k];
        EXPECT_NEAR(got[k]->at(i, j), v, 5e-6) << keys[k];
      }
    }
  fs::remove_all(dir);
}

TEST(AirfoilTableCase, SymmetricSectionGivesAntisymmetricLiftAndMoment) {
  // NACA 0012 on a mesh symmetric about the chord line: the discrete solution
  // at -alpha is the mirror image of the one at +alpha, so CL and CM change
  // sign and CD does not, to the iteration error (residual down 9 orders).
  Env env;
  const fs::path dir = temp_dir("symmetry");
  const fs::path table = write_case(dir, "sym.info",
                                    "case { name sym; kind airfoil_table }\n" + coarse_blocks(4000, 9) +
                                        "table { machs 0.5; alphas_deg -3,3 }\n");
  const RunResult t = run_case(env, table, dir / "out", 2);
  EXPECT_EQ(t.status, RunStatus::Converged);
  EXPECT_EQ(t.summary["converged"].get<int>(), 2);
  const nlohmann::json m = read_json(dir / "out/points/M0.50_a-3.00/summary.json");
  const nlohmann::json p = read_json(dir / "out/points/M0.50_a3.00/summary.json");
  EXPECT_GT(p["cl"].get<double>(), 0.3);  // 2 pi alpha / sqrt(1 - M^2) = 0.38 thin-airfoil; thick coarse section less
  EXPECT_NEAR(p["cl"].get<double>() + m["cl"].get<double>(), 0.0, 1e-8);
  EXPECT_NEAR(p["cm"].get<double>() + m["cm"].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(p["cd"].get<double>() - m["cd"].get<double>(), 0.0, 1e-9);
  fs::remove_all(dir);
}

TEST(AirfoilTableCase, PointWithoutASteadyStateIsTimeAveraged) {
  // M 0.8 at 20 deg on the coarse Euler mesh: the steady iteration settles
  // into a limit cycle (residual flat, CL oscillating by ~5e-3); rerun
  // time-accurately from that iterate the flow oscillates with a period of
  // about 13 c/a_inf, and CL, CD, CM are averaged over the last half of the
  // time history, cut to whole periods.
  Env env;
  const fs::path dir = temp_dir("averaged");
  const std::string text = "case { name avg; kind airfoil_table }\n" +
                           std::string("geometry   { type airfoil; airfoil naca0012 }\n"
                                       // closed TE as in coarse_blocks: the shedding of this
                                       // point is the one the test was set up with
                                       "mesh       { type c_mesh; wrap 65; normal 17; farfield_chords 20; "
                                       "te_treatment close }\n"
                                       "flux       { plugin roe; limiter van_leer }\n"
                                       "solver     { cfl 20; max_iterations 2000; residual_drop 8; dt 0.1; "
                                       "subiterations 10 }\n"
                                       "output     { vtk false; plot3d false }\n"
                                       "table      { machs 0.8; alphas_deg 20; unsteady_chords 32 }\n");
  const fs::path file = write_case(dir, "avg.info", text);
  const RunResult t = run_case(env, file, dir / "out", 1);
  EXPECT_EQ(t.status, RunStatus::Converged);  // every point has its coefficients, none left at max_iterations
  EXPECT_EQ(t.summary["averaged"].get<int>(), 1);
  const auto rows = read_table_csv(dir / "out/table.csv");
  ASSERT_EQ(rows.size(), 1u);
  const auto& r = rows[0];
  EXPECT_EQ(r.at("status"), "averaged");
  EXPECT_EQ(r.at("steady_check"), "oscillating");
  EXPECT_EQ(r.at("averaged"), "1");
  EXPECT_EQ(num(r, "unsteady_steps"), 400);  // 32 chords / (0.8 x 0.1)
  EXPECT_GE(num(r, "average_periods"), 1);
  // The interval lies in the last half of the 40 c/a_inf history.
  EXPECT_GE(num(r, "average_t_start"), 20.0 - 1e-9);
  EXPECT_LE(num(r, "average_t_start") + num(r, "average_time"), 40.0 + 1e-9);
  EXPECT_NEAR(num(r, "average_chords"), 0.8 * num(r, "average_time"), 1e-3);
  // The average lies inside the CL excursion of the time-accurate history.
  std::ifstream loads(dir / "out/points/M0.80_a20.00/unsteady/loads.csv");
  std::string line;
  double lo = 1e9, hi = -1e9;
  int steps = 0;
  std::getline(loads, line);
  EXPECT_EQ(line, "s,time,cl,cd,cm,cn,alpha_deg");  // one header line, no comment (DESIGN.md §5)
  while (std::getline(loads, line)) {
    std::stringstream ss(line);
    std::string s, time, cl;
    std::getline(ss, s, ',');
    std::getline(ss, time, ',');
    std::getline(ss, cl, ',');
    ++steps;
    if (std::stod(time) >= num(r, "average_t_start")) lo = std::min(lo, std::stod(cl)), hi = std::max(hi, std::stod(cl));
  }
  EXPECT_EQ(steps, 400);
  EXPECT_GT(hi - lo, 1e-3);  // a real oscillation, not a settled flow
  EXPECT_GT(num(r, "cl"), lo);
  EXPECT_LT(num(r, "cl"), hi);
  EXPECT_NEAR(num(r, "cl_std"), (hi - lo) / (2 * std::sqrt(2.0)), 0.5 * (hi - lo));  // ~ sinusoid
  // The C81 file carries the averaged value.
  const liftingline::C81Table c81 = liftingline::read_c81(dir / "out/table.c81");
  EXPECT_NEAR(c81.cl.at(0, 0), num(r, "cl"), 5e-6);

  // With the fallback off, the same point keeps its last steady iterate.
  const RunResult off = run_case(env, file, dir / "off", 1, {"table.unsteady_fallback=none"});
  EXPECT_EQ(off.status, RunStatus::MaxIterations);
  const auto rows_off = read_table_csv(dir / "off/table.csv");
  EXPECT_EQ(rows_off[0].at("status"), "max_iterations");
  EXPECT_EQ(rows_off[0].at("averaged"), "0");
  EXPECT_FALSE(fs::exists(dir / "off/points/M0.80_a20.00/unsteady"));
  fs::remove_all(dir);
}

TEST(AirfoilTableCase, BadPointInputStopsTheTable) {
  // A mesh file that does not exist: the same error at every point, reported
  // once as bad input (not as a table of failed points).
  Env env;
  const fs::path dir = temp_dir("badmesh");
  const fs::path file = write_case(dir, "bad.info",
                                   "case { name bad; kind airfoil_table }\n"
                                   "geometry { type airfoil; airfoil file; file no_such_airfoil.dat }\n"
                                   "mesh { type c_mesh; wrap 65; normal 17 }\n"
                                   "table { machs 0.3,0.5; alphas_deg 0,2 }\n");
  try {
    run_case(env, file, dir / "out", 2);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_airfoil.dat"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(AirfoilTableCase, ViscousBlocksPassThroughAndARefusedRerunKeepsTheSteadyIterate) {
  // Laminar flow (flow.reynolds, no-slip walls) goes through the table
  // unchanged. Every max_iterations point is sent to the time-accurate rerun
  // (unconverged); where the airfoil kind refuses a time-accurate viscous run
  // (ConfigError), the point keeps its steady iterate and the table is still
  // written; where it runs it, the point is averaged.
  Env env;
  const fs::path dir = temp_dir("viscous");
  const fs::path file = write_case(dir, "lam.info",
                                   "case { name lam; kind airfoil_table }\n"
                                   "geometry { type airfoil; airfoil naca0012_sharp }\n"
                                   "mesh { type c_mesh; wrap 65; normal 17; farfield_chords 20; wall viscous }\n"
                                   "flow { reynolds 2000 }\n"
                                   "solver { cfl 10; max_iterations 60; dt 0.2; subiterations 3 }\n"
                                   "output { vtk false; plot3d false }\n"
                                   "table { machs 0.3; alphas_deg 2; unsteady_fallback unconverged; "
                                   "unsteady_chords 1.2 }\n");
  const RunResult t = run_case(env, file, dir / "out", 1);
  const auto rows = read_table_csv(dir / "out/table.csv");
  ASSERT_EQ(rows.size(), 1u);
  const nlohmann::json steady = read_json(dir / "out/points/M0.30_a2.00/summary.json");
  EXPECT_GT(steady["cd_friction"].get<double>(), 0.0);  // a viscous run
  const std::string rerun = rows[0].at("rerun");
  if (rerun == "refused") {
    EXPECT_EQ(t.status, RunStatus::MaxIterations);
    EXPECT_EQ(rows[0].at("status"), "max_iterations");
    EXPECT_EQ(t.summary["rerun_refused"].get<int>(), 1);
    EXPECT_NEAR(num(rows[0], "cl"), steady["cl"].get<double>(), 1e-9 * std::abs(steady["cl"].get<double>()));
    const nlohmann::json u = read_json(dir / "out/points/M0.30_a2.00/unsteady/summary.json");
    EXPECT_NE(u["error"].get<std::string>().find("unsteady"), std::string::npos);
  } else {
    EXPECT_EQ(rerun, "averaged");
    EXPECT_EQ(rows[0].at("status"), "averaged");
  }
  EXPECT_TRUE(fs::exists(dir / "out/table.c81"));
  fs::remove_all(dir);
}
