// The `wake` case kind end to end: case file -> validated blocks -> plugin from
// the real loader -> velocities.csv and summary keys; analytic ring values from
// the CSV; all problems of a bad case file reported.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "rotorflow/core/plugin_loader.hpp"
#include "rotorflow/wake_case/wake_case.hpp"

using namespace rotorflow;
namespace fs = std::filesystem;

namespace {

struct Fixture {
  Registry registry;
  CaseKindTable table;
  fs::path dir;
  Fixture() {
    PluginLoader loader({fs::path(ROTORFLOW_PLUGIN_DIR)});
    loader.load_all(registry);
    register_wake_case_kinds(table);
    dir = fs::temp_directory_path() / ("rf_wake_case_" + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  ~Fixture() { fs::remove_all(dir); }
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir / name;
    std::ofstream(p) << text;
    return p;
  }
  nlohmann::json run(const fs::path& file, const fs::path& out) {
    const Case c = load_case(file.string(), {}, table, registry);
    Progress progress(true, false);
    nlohmann::json summary = nlohmann::json::object();
    RunContext ctx{c, registry, out, 1, std::nullopt, progress, summary};
    fs::create_directories(out);
    EXPECT_EQ(table.get("wake").run(ctx), RunStatus::Converged);
    return summary;
  }
};

std::vector<std::vector<double>> read_csv(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    EXPECT_FALSE(line.empty() || line[0] == '#') << p << ": " << line;  // DESIGN.md §5
    if (line[0] == 'x') continue;  // the header
    std::vector<double> r;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) r.push_back(std::stod(cell));
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

// On the axis of a ring: w = Gamma R^2 / (2 (R^2 + z^2)^1.5); the 512-gon is
// within (pi/512)^2 ~ 4e-5 relative of the circle.
TEST(WakeCase, RingOnAxisWritesVelocitiesAndSummary) {
  Fixture f;
  const auto file = f.write("ring.info",
                            "case { kind wake; name ring }\n"
                            "geometry { type vortex_ring; radius 2.0; segments 512; circulation 3.0 }\n"
                            "core { model vatistas1; radius 0.01 }\n"
                            "targets { type axis; count 11; extent 3.0 }\n"
                            "wake { plugin direct }\n"
                            "compare { reference direct }\n");
  const auto summary = f.run(file, f.dir / "out");
  const auto rows = read_csv(f.dir / "out" / "velocities.csv");
  ASSERT_EQ(rows.size(), 11u);
  for (const auto& r : rows) {
    ASSERT_EQ(r.size(), 6u);
    const double exact = 3.0 * 4.0 / (2.0 * std::pow(4.0 + r[2] * r[2], 1.5));
    EXPECT_NEAR(r[5], exact, 5e-5 * exact) << "z=" << r[2];
    EXPECT_NEAR(r[3], 0.0, 1e-9);
  }
  EXPECT_EQ(summary["segments"], 512);
  EXPECT_EQ(summary["targets"], 11);
  for (const char* key : {"seconds", "reference_seconds", "max_abs_error", "max_rel_error", "rms_error"})
    EXPECT_TRUE(summary.contains(key)) << key;
  EXPECT_EQ(summary["max_abs_error"].get<double>(), 0.0);  // direct against itself
}

TEST(WakeCase, HelixAndRandomGeometriesWithoutCompare) {
  Fixture f;
  const auto helix = f.write("helix.info",
                             "case { kind wake }\n"
                             "geometry { type helix; blades 3; turns 1.5; radius 1.0; pitch 0.3; segments_per_turn 24 }\n"
                             "targets { type random_box; count 50; seed 3; half_width 1.2 }\n");
  const auto s1 = f.run(helix, f.dir / "h");
  EXPECT_EQ(s1["segments"], 3 * 36);
  EXPECT_FALSE(s1.contains("max_abs_error"));
  const auto random = f.write("random.info",
                              "case { kind wake }\n"
                              "geometry { type random; count 77; seed 5 }\n"
                              "core { model lamb_oseen; radius 0.02 }\n"
                              "targets { type random_box; count 20; half_width 0.5; half_height 0.1; center 0,0,1 }\n");
  const auto s2 = f.run(random, f.dir / "r");
  EXPECT_EQ(s2["segments"], 77);
  const auto rows = read_csv(f.dir / "r" / "velocities.csv");
  ASSERT_EQ(rows.size(), 20u);
  for (const auto& r : rows) EXPECT_LE(std::abs(r[2] - 1.0), 0.1);
}

TEST(WakeCase, SegmentFileGeometry) {
  Fixture f;
  f.write("segs.csv", "x0,y0,z0,x1,y1,z1,gamma\n0,0,-1e6,0,0,1e6,6.283185307179586\n");
  const auto file = f.write("file.info",
                            "case { kind wake }\ngeometry { type file; path segs.csv }\n"
                            "core { model none }\ntargets { type random_box; count 5; half_width 0.5; center 2,0,0 }\n");
  f.run(file, f.dir / "f");
  for (const auto& r : read_csv(f.dir / "f" / "velocities.csv")) {
    const double h = std::hypot(r[0], r[1]);
    EXPECT_NEAR(std::hypot(r[3], r[4]), 1.0 / h, 1e-9);  // Gamma/(2 pi h) with Gamma = 2 pi
  }
}

TEST(WakeCase, BadCaseFileReportsEveryProblem) {
  Fixture f;
  const auto file = f.write("bad.info",
                            "case { kind wake }\n"
                            "geometry { type helx }\n"
                            "core { model vatistas3; radius -1 }\n"
                            "targets { type axis; count 10; extnt 2 }\n"
                            "wake { plugin dirct }\n");
  try {
    load_case(file.string(), {}, f.table, f.registry);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    for (const char* want : {"geometry.type", "helx", "core.model", "core.radius", "extnt", "dirct", "direct"})
      EXPECT_NE(m.find(want), std::string::npos) << want << " in\n" << m;
  }
}
