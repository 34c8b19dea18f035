// The `wing` case kind end to end: case text -> validated blocks -> summary
// keys and sections.csv; bad keys reported by the framework.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "rotorflow/liftingline/case_kinds.hpp"
#include "rotorflow/liftingline/wing_solver.hpp"
#include "rotorflow/sdk/errors.hpp"

using namespace rotorflow;
namespace fs = std::filesystem;

namespace {

struct Fixture {
  Registry registry;
  CaseKindTable table;
  fs::path dir;
  Fixture() {
    register_liftingline_case_kinds(table);
    dir = fs::temp_directory_path() / ("rf_liftingline_case_" + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  ~Fixture() { fs::remove_all(dir); }
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir / name;
    std::ofstream(p) << text;
    return p;
  }
  nlohmann::json run(const fs::path& file, const std::string& kind, const fs::path& out,
                     const std::vector<std::string>& overrides = {}) {
    const Case c = load_case(file.string(), overrides, table, registry);
    Progress progress(true, false);
    nlohmann::json summary = nlohmann::json::object();
    RunContext ctx{c, registry, out, 1, std::nullopt, progress, summary};
    fs::create_directories(out);
    EXPECT_EQ(table.get(kind).run(ctx), RunStatus::Converged);
    return summary;
  }
};

std::vector<std::vector<double>> read_csv(const fs::path& p, std::string* header = nullptr) {
  std::ifstream in(p);
  std::string line;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    EXPECT_FALSE(line.empty() || line[0] == '#') << p << ": " << line;  // DESIGN.md §5
    if (std::isalpha(static_cast<unsigned char>(line[0]))) {
      if (header) *header = line;
      continue;
    }
    std::vector<double> r;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) r.push_back(std::stod(cell));
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

TEST(WingCase, EllipticWingSummaryAndSections) {
  Fixture f;
  const fs::path file = f.write("wing.info",
                                "; elliptic wing\n"
                                "case { kind wing; name ell }\n"
                                "geometry { type wing; planform elliptic; aspect_ratio 8; sweep_deg 0; taper 1 }\n"
                                "aerodynamics { model weissinger_l; panels 60 }\n"
                                "flow { alpha_deg 5; mach 0.3 }\n");
  const auto s = f.run(file, "wing", f.dir / "out");
  const double cla = s.at("cl_alpha_per_rad").get<double>();
  const double ll = 2 * std::numbers::pi / std::sqrt(1 - 0.09) / (1 + 2 / (8 * std::sqrt(1 - 0.09)));
  EXPECT_LT(cla, ll);           // lifting line with Prandtl-Glauert is the upper bound
  EXPECT_GT(cla, 0.93 * ll);
  EXPECT_NEAR(s.at("cl").get<double>(), cla * 5 * std::numbers::pi / 180, 1e-12);
  const double cl = s.at("cl").get<double>();
  EXPECT_NEAR(s.at("cdi").get<double>(), cl * cl / (std::numbers::pi * 8), 0.01 * s.at("cdi").get<double>());
  std::string header;
  const auto rows = read_csv(f.dir / "out" / "sections.csv", &header);
  EXPECT_EQ(header, "eta,y,chord,gamma,cl,cl_over_CL");
  ASSERT_EQ(rows.size(), 60u);
  // Sum of strip lifts reproduces CL: 2 sum(gamma dy) / S with S = AR (mean chord 1).
  EXPECT_NEAR(rows[30][4] / cl, rows[30][5], 1e-9);
}

TEST(WingCase, SetOverridesAndBadKeys) {
  Fixture f;
  const fs::path file = f.write("wing.info",
                                "case { kind wing; name rect }\n"
                                "geometry { type wing; planform rectangular; aspect_ratio 5; sweep_deg 45 }\n"
                                "aerodynamics { panels 8; spacing uniform }\n"
                                "flow { alpha_deg 1 }\n");
  const auto s = f.run(file, "wing", f.dir / "o1");
  EXPECT_NEAR(s.at("cl_alpha_per_rad").get<double>(), 3.443, 0.01);  // Bertin & Smith example
  const auto s2 = f.run(file, "wing", f.dir / "o2", {"geometry.sweep_deg=0"});
  EXPECT_GT(s2.at("cl_alpha_per_rad").get<double>(), s.at("cl_alpha_per_rad").get<double>());

  const fs::path bad = f.write("bad.info",
                               "case { kind wing; name bad }\n"
                               "geometry { type wing; planform trapezoid; aspect_ratio -2; sweep_dge 10 }\n"
                               "aerodynamics { model vlm; panels 1 }\n"
                               "flow { alpha_deg 3; mach 1.2 }\n");
  try {
    load_case(bad.string(), {}, f.table, f.registry);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    for (const char* key : {"geometry.planform", "geometry.aspect_ratio", "sweep_dge", "aerodynamics.model",
                            "aerodynamics.panels", "flow.mach"})
      EXPECT_NE(m.find(key), std::string::npos) << key << " not in:\n" << m;
  }
  const fs::path tapered = f.write("tap.info",
                                   "case { kind wing; name t }\n"
                                   "geometry { type wing; planform elliptic; aspect_ratio 6; taper 0.5 }\n"
                                   "flow { alpha_deg 3 }\n");
  const Case c = load_case(tapered.string(), {}, f.table, f.registry);
  Progress progress(true, false);
  nlohmann::json summary = nlohmann::json::object();
  RunContext ctx{c, f.registry, f.dir / "o3", 1, std::nullopt, progress, summary};
  fs::create_directories(f.dir / "o3");
  EXPECT_THROW(f.table.get("wing").run(ctx), ConfigError);
}

TEST(RotorLiftingLineCase, HoverSummaryAndAirloadsCsv) {
  Fixture f;
  const fs::path file = f.write("rotor.info",
                                "case { kind rotor_lifting_line; name hover }\n"
                                "rotor { blades 4; chord 0.06; root_cutout 0.3; ideal_twist true; tip_mach 0.6 }\n"
                                "controls { theta0_deg 6 }\n"
                                "aerodynamics { stations 40; azimuth_step_deg 10 }\n");
  const auto s = f.run(file, "rotor_lifting_line", f.dir / "out");
  const double ct = s.at("ct").get<double>(), sigma = 4 * 0.06 / std::numbers::pi;
  EXPECT_NEAR(s.at("ct_sigma").get<double>(), ct / sigma, 1e-14);
  EXPECT_NEAR(s.at("cq").get<double>(), std::pow(ct, 1.5) / std::sqrt(2.0), 2e-3 * s.at("cq").get<double>());
  std::string header;
  const auto rows = read_csv(f.dir / "out" / "airloads.csv", &header);
  EXPECT_EQ(header, "r_R,psi_deg,M2cn,M2cm,M2cc,alpha_eff_deg,inflow");
  ASSERT_EQ(rows.size(), 36u * 40u);
  // Hover is axisymmetric: every azimuth carries the same loads.
  EXPECT_NEAR(rows[20][2], rows[20 + 40 * 17][2], 1e-12);
  // Thrust from the CSV: CT = N/pi int dT; dT/dr = M2cn / (2 M_tip^2) * c (normal ~ thrust at small angles).
  double ct_csv = 0;
  for (int i = 0; i < 40; ++i) ct_csv += rows[i][2] / (0.36) * 0.5 * 0.06 * (0.7 / 40);
  EXPECT_NEAR(ct_csv * 4 / std::numbers::pi, ct, 0.02 * ct);
}

TEST(RotorLiftingLineCase, ForwardFlightWithC81TableAndWeissinger) {
  Fixture f;
  const std::string table = std::string(ROTORFLOW_SHARED_DIR) + "/data/c81/c81utils_sample1_NPL9615.C81";
  const fs::path file = f.write("ff.info",
                                "case { kind rotor_lifting_line; name ff }\n"
                                "rotor { blades 4; chord 0.06; root_cutout 0.2; twist_deg -10; twist_ref 0.75; tip_mach 0.65 }\n"
                                "airfoil { model c81; file " + table + " }\n"
                                "controls { theta0_deg 8; theta1c_deg 1; theta1s_deg -5 }\n"
                                "flight { mu 0.3; alpha_s_deg -4 }\n"
                                "inflow { model drees }\n"
                                "aerodynamics { near_wake weissinger_l; unsteady leishman_beddoes }\n");
  const auto s = f.run(file, "rotor_lifting_line", f.dir / "ff");
  const double ct_sigma = s.at("ct_sigma").get<double>();
  EXPECT_GT(ct_sigma, 0.03);  // a normal working state, not a sign error
  EXPECT_LT(ct_sigma, 0.15);
  EXPECT_GT(s.at("reversed_flow_points").get<int>(), 0);
  EXPECT_GT(s.at("cq").get<double>(), 0.0);  // profile drag from the table costs power
  const fs::path bad = f.write("bad.info",
                               "case { kind rotor_lifting_line; name b }\n"
                               "rotor { blades 0 }\n"
                               "controls { theta0_dge 8 }\n"
                               "aerodynamics { near_wake vortex_lattice }\n");
  try {
    load_case(bad.string(), {}, f.table, f.registry);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    for (const char* key : {"rotor.blades", "theta0_dge", "aerodynamics.near_wake"})
      EXPECT_NE(m.find(key), std::string::npos) << key << " not in:\n" << m;
  }
}
