// Blade planform: UH-60A tables, Caradonna-Tung, section blending, and the
// refusals of bad tables and airfoil files (message fragments).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "rotorflow/grid/blade_planform.hpp"
#include "rotorflow/sdk/errors.hpp"

using namespace rotorflow;
using namespace rotorflow::grid;
namespace fs = std::filesystem;

namespace {

const fs::path kUh60a = fs::path(ROTORFLOW_SHARED_DIR) / "data" / "uh60a";
const fs::path kAirfoils = fs::path(ROTORFLOW_SHARED_DIR) / "data" / "airfoils";

// A copy of the four UH-60A planform tables in a fresh temporary folder.
fs::path copy_tables(const std::string& tag) {
  const fs::path d = fs::temp_directory_path() / ("rf_blade_planform_" + tag);
  fs::remove_all(d);
  fs::create_directories(d);
  for (const char* f : {"chord.dat", "twist.dat", "quarter_line.dat", "airfoil.dat"})
    fs::copy_file(kUh60a / f, d / f);
  return d;
}

std::string read_text(const fs::path& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const fs::path& f, const std::string& t) { std::ofstream(f) << t; }

// Replaces the first occurrence of `from` in the file by `to`.
void edit(const fs::path& f, const std::string& from, const std::string& to) {
  std::string t = read_text(f);
  const auto at = t.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  t.replace(at, from.size(), to);
  write_text(f, t);
}

template <class E>
std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  ADD_FAILURE() << "no exception of the expected type";
  return "";
}

}  // namespace

TEST(BladePlanform, Uh60aTablesInMetres) {
  const BladePlanform p = read_planform_tables(kUh60a, kAirfoils);
  EXPECT_EQ(p.length_unit, "m");
  EXPECT_DOUBLE_EQ(p.radius, 8.178);
  EXPECT_DOUBLE_EQ(p.root_cutout, 1.22);
  EXPECT_NEAR(p.chord.at(5.0), 0.540, 1e-12);
  EXPECT_NEAR(p.chord.at(1.22), 0.325779, 1e-12);
  EXPECT_NEAR(p.twist_deg.at(1.22), 9.8035, 1e-12);
  EXPECT_NEAR(p.twist_deg.at(8.178), -2.4746, 1e-12);
  // quarter_line.dat y is positive forward: the swept-back tip is +x (aft) here.
  EXPECT_NEAR(p.sweep.at(8.178), 0.19579, 1e-12);
  EXPECT_NEAR(p.sweep.at(5.0), 0.0, 1e-12);
  const double tip_sweep_deg = std::atan(0.19579 / (8.178 - 7.60554)) * 180 / M_PI;
  EXPECT_NEAR(tip_sweep_deg, 18.9, 0.1);  // the "20 deg" swept tip of the quarter-chord line
  EXPECT_NEAR(p.droop.at(8.0), 0.0, 1e-12);
  ASSERT_EQ(p.airfoils.size(), 2u);
  EXPECT_TRUE(p.airfoils.count("sc1095") && p.airfoils.count("sc1094r8"));
  const auto b = p.blend_at(0.5 * (3.84366 + 4.089));
  EXPECT_EQ(b.a, "sc1095");
  EXPECT_EQ(b.b, "sc1094r8");
  EXPECT_NEAR(b.weight, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(p.blend_at(5.0).weight, 0.0);
  EXPECT_EQ(p.blend_at(5.0).a, "sc1094r8");
  // In mm when asked.
  PlanformTableOptions mm;
  mm.length_scale = 1;
  mm.length_unit = "mm";
  const BladePlanform q = read_planform_tables(kUh60a, kAirfoils, mm);
  EXPECT_DOUBLE_EQ(q.radius, 8178);
  EXPECT_NEAR(q.chord.at(5000), 540, 1e-9);
}

TEST(BladePlanform, MidwaySectionIsTheAverage) {
  const BladePlanform p = read_planform_tables(kUh60a, kAirfoils);
  const auto& a = p.airfoils.at("sc1095");
  const auto& b = p.airfoils.at("sc1094r8");
  ASSERT_EQ(a.size(), b.size());
  const AirfoilCoordinates m = p.section(0.5 * (3.84366 + 4.089));
  ASSERT_EQ(m.size(), a.size());
  double worst = 0;
  for (std::size_t k = 0; k < m.size(); ++k)
    worst = std::max({worst, std::abs(m.x[k] - 0.5 * (a.x[k] + b.x[k])), std::abs(m.y[k] - 0.5 * (a.y[k] + b.y[k]))});
  EXPECT_LT(worst, 1e-15);
  // The resampled sections share the surface distribution: LE at the middle
  // point (x = 0), TE at the ends (x = 1).
  const std::size_t le = (a.size() - 1) / 2;
  EXPECT_NEAR(a.x[le], 0.0, 1e-5);
  EXPECT_NEAR(b.x[le], 0.0, 1e-5);
  EXPECT_NEAR(a.x.front(), 1.0, 1e-9);
  EXPECT_NEAR(b.x.back(), 1.0, 1e-9);
  // Thickness of the blend = average thickness (same x distribution to 1e-3).
  auto thickness = [](const AirfoilCoordinates& s) {
    double t = 0;
    for (std::size_t k = 0; k < s.size(); ++k) t = std::max(t, s.y[s.size() - 1 - k] - s.y[k]);
    return t;
  };
  EXPECT_NEAR(thickness(m), 0.5 * (thickness(a) + thickness(b)), 1e-4);
}

TEST(BladePlanform, CaradonnaTungAndRectangular) {
  const BladePlanform p = caradonna_tung_planform(0.25);
  EXPECT_DOUBLE_EQ(p.radius, 1.143);
  EXPECT_DOUBLE_EQ(p.root_cutout, 0.25);
  EXPECT_DOUBLE_EQ(p.chord.at(0.7), 0.1905);
  EXPECT_DOUBLE_EQ(p.reference_chord(), 0.1905);
  EXPECT_DOUBLE_EQ(p.twist_deg.at(1.0), 0.0);
  EXPECT_EQ(p.blend_at(0.8).a, "naca0012");
  EXPECT_NEAR(p.section(0.8).y[200], 0.0, 1e-12);  // symmetric: LE on the chord line
  EXPECT_THROW(rectangular_planform(1.0, -0.1, 0.2), ConfigError);
  EXPECT_THROW(rectangular_planform(1.0, 0.1, 1.2), ConfigError);
  const std::string m = message_of<ConfigError>([] { rectangular_planform(1.0, 0.1, 0.2, "naca00x2"); });
  EXPECT_NE(m.find("unknown airfoil 'naca00x2'"), std::string::npos) << m;
}

TEST(BladePlanform, RefusesUnsortedTables) {
  const fs::path d = copy_tables("unsorted");
  edit(d / "twist.dat", "1683.44\t9.823", "6100\t9.823");  // line 3 now after line 4 (6052.4)
  const std::string m = message_of<ConfigError>([&] { read_planform_tables(d, kAirfoils); });
  EXPECT_NE(m.find("twist.dat:4"), std::string::npos) << m;
  EXPECT_NE(m.find("must be sorted by radius"), std::string::npos) << m;
}

TEST(BladePlanform, RefusesTableEndingBeforeTheTip) {
  const fs::path d = copy_tables("short");
  edit(d / "twist.dat", "8178.00\t-2.4746", "");
  const std::string m = message_of<ConfigError>([&] { read_planform_tables(d, kAirfoils); });
  EXPECT_NE(m.find("twist.dat:8"), std::string::npos) << m;
  EXPECT_NE(m.find("ends at r = 7871.22 before the tip R = 8178"), std::string::npos) << m;
}

TEST(BladePlanform, RefusesTableStartingAfterTheRoot) {
  const fs::path d = copy_tables("late");
  edit(d / "quarter_line.dat", "1220.00\t50 0", "1500\t50 0");
  const std::string m = message_of<ConfigError>([&] { read_planform_tables(d, kAirfoils); });
  EXPECT_NE(m.find("quarter_line.dat:2"), std::string::npos) << m;
  EXPECT_NE(m.find("starts at r = 1500 after the root cut-out r_root = 1220"), std::string::npos) << m;
  // A root cut-out inboard of every table.
  PlanformTableOptions o;
  o.root_cutout = 1000;
  const std::string m2 = message_of<ConfigError>([&] { read_planform_tables(kUh60a, kAirfoils, o); });
  EXPECT_NE(m2.find("chord.dat:2: the table starts at r = 1220 after the root cut-out r_root = 1000"),
            std::string::npos)
      << m2;
}

TEST(BladePlanform, RefusesUnknownAirfoilAndNegativeChord) {
  const fs::path d = copy_tables("airfoil");
  edit(d / "airfoil.dat", "4089 \tsc1094r8", "4089 \tsc1096");
  const std::string m = message_of<ConfigError>([&] { read_planform_tables(d, kAirfoils); });
  EXPECT_NE(m.find("airfoil.dat:4: unknown airfoil 'sc1096'"), std::string::npos) << m;
  const fs::path e = copy_tables("chord");
  edit(e / "chord.dat", "1988.39\t530.00", "1988.39\t-530.00");
  const std::string m2 = message_of<ConfigError>([&] { read_planform_tables(e, kAirfoils); });
  EXPECT_NE(m2.find("chord.dat:3: chord -530 must be > 0"), std::string::npos) << m2;
  const fs::path f = copy_tables("number");
  edit(f / "twist.dat", "6052.4\t0.2548", "6052.4\tabc");
  const std::string m3 = message_of<ConfigError>([&] { read_planform_tables(f, kAirfoils); });
  EXPECT_NE(m3.find("twist.dat:4: column 2 (twist (deg)): 'abc' is not a number"), std::string::npos) << m3;
}

TEST(BladePlanform, RefusesAirfoilFilesThatDoNotCloseOrSelfIntersect) {
  const fs::path d = fs::temp_directory_path() / "rf_blade_planform_airfoils";
  fs::remove_all(d);
  fs::create_directories(d);
  // Upper surface only (Selig order TE -> LE): the contour does not close.
  std::string open = "HALF\n";
  for (int k = 0; k <= 20; ++k) {
    const double x = 1.0 - k / 20.0;
    open += std::to_string(x) + " " + std::to_string(0.6 * (0.2969 * std::sqrt(x) - 0.126 * x)) + "\n";
  }
  write_text(d / "half.dat", open);
  const std::string m = message_of<GridError>([&] { planform_airfoil("half", d); });
  EXPECT_NE(m.find("half.dat:"), std::string::npos) << m;
  EXPECT_NE(m.find("does not close"), std::string::npos) << m;
  // Two points of the sc1095 upper surface swapped: the contour crosses itself.
  std::string sc = read_text(kAirfoils / "sc1095.dat");
  std::istringstream in(sc);
  std::string line, out;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  std::swap(lines[10], lines[12]);  // file lines 11 and 13
  for (const auto& s : lines) out += s + "\n";
  write_text(d / "crossed.dat", out);
  const std::string m2 = message_of<GridError>([&] { planform_airfoil("crossed", d); });
  EXPECT_NE(m2.find("crossed.dat:"), std::string::npos) << m2;
  EXPECT_NE(m2.find("intersects itself"), std::string::npos) << m2;
  // The real files pass.
  for (const char* a : {"sc1095", "sc1094r8", "sc1095r8", "sc1012r8"}) EXPECT_NO_THROW(planform_airfoil(a, kAirfoils)) << a;
}
