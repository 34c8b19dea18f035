#include "rotorflow/grid/blade_planform.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "rotorflow/sdk/errors.hpp"

namespace rotorflow::grid {

double RadialTable::at(double radius) const {
  if (r.empty()) return 0.0;
  if (radius <= r.front()) return value.front();
  if (radius >= r.back()) return value.back();
  // Last station <= radius: at a step (repeated r) the outboard value holds.
  const auto it = std::upper_bound(r.begin(), r.end(), radius);
  const std::size_t k = static_cast<std::size_t>(it - r.begin());
  const double r0 = r[k - 1], r1 = r[k];
  if (r1 <= r0) return value[k];
  const double t = (radius - r0) / (r1 - r0);
  return (1 - t) * value[k - 1] + t * value[k];
}

AirfoilCoordinates resample_section(const AirfoilCoordinates& a, int n_per_side) {
  if (n_per_side < 5) throw GridError(fmt::format("resample_section '{}': need >= 5 points per side", a.name));
  const AirfoilSurface surf(a);
  const double l_le = surf.arc_length(surf.s_leading_edge()), l = surf.length();
  AirfoilCoordinates out;
  out.name = a.name;
  // Cosine-clustered fractions of each side's arc length, identical for every section.
  std::vector<double> f(static_cast<std::size_t>(n_per_side));
  for (int k = 0; k < n_per_side; ++k) f[k] = 0.5 * (1 - std::cos(std::numbers::pi * k / (n_per_side - 1)));
  auto emit = [&](double arc) {
    const auto p = surf.point(surf.parameter_at(arc));
    out.x.push_back(p[0]);
    out.y.push_back(p[1]);
  };
  for (int k = 0; k < n_per_side; ++k) emit(l_le * f[k]);  // lower TE -> LE
  for (int k = 1; k < n_per_side; ++k) emit(l_le + (l - l_le) * f[k]);  // LE -> upper TE
  const auto c = surf.coordinates();
  out.x.front() = c.x.front();
  out.y.front() = c.y.front();
  out.x.back() = c.x.back();
  out.y.back() = c.y.back();
  return out;
}

AirfoilCoordinates blend_sections(const AirfoilCoordinates& a, const AirfoilCoordinates& b, double w) {
  if (a.size() != b.size())
    throw GridError(fmt::format("blend_sections: '{}' has {} points, '{}' {}; resample both alike", a.name, a.size(),
                                b.name, b.size()));
  if (w <= 0) return a;
  if (w >= 1) return b;
  AirfoilCoordinates c;
  c.name = fmt::format("{} {:.3f} / {} {:.3f}", a.name, 1 - w, b.name, w);
  c.x.resize(a.size());
  c.y.resize(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    c.x[k] = (1 - w) * a.x[k] + w * b.x[k];
    c.y[k] = (1 - w) * a.y[k] + w * b.y[k];
  }
  return c;
}

SectionBlend BladePlanform::blend_at(double r) const {
  const auto& s = airfoil_stations;
  if (s.empty()) throw ConfigError(fmt::format("planform '{}': no airfoil stations", name));
  if (r <= s.front().r) return {s.front().airfoil, s.front().airfoil, 0.0};
  if (r >= s.back().r) return {s.back().airfoil, s.back().airfoil, 0.0};
  std::size_t k = 1;
  while (k < s.size() && s[k].r <= r) ++k;  // s[k-1].r <= r < s[k].r
  const auto& lo = s[k - 1];
  const auto& hi = s[k];
  if (lo.airfoil == hi.airfoil || hi.r <= lo.r) return {lo.airfoil, lo.airfoil, 0.0};
  return {lo.airfoil, hi.airfoil, (r - lo.r) / (hi.r - lo.r)};
}

AirfoilCoordinates BladePlanform::section(double r) const {
  const SectionBlend b = blend_at(r);
  auto get = [&](const std::string& n) -> const AirfoilCoordinates& {
    const auto it = airfoils.find(n);
    if (it == airfoils.end()) throw ConfigError(fmt::format("planform '{}': airfoil '{}' not loaded", name, n));
    return it->second;
  };
  if (b.weight == 0) return get(b.a);
  return blend_sections(get(b.a), get(b.b), b.weight);
}

AirfoilCoordinates planform_airfoil(const std::string& name, const std::filesystem::path& airfoil_dir,
                                    const std::string& where) {
  const std::string pre = where.empty() ? "" : where + ": ";
  std::string l = name;
  for (char& ch : l) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (l == "naca0012_sharp") return naca0012_sharp();
  if (l.rfind("naca", 0) == 0 && l.size() >= 8 &&
      std::all_of(l.begin() + 4, l.begin() + 8, [](char ch) { return std::isdigit(static_cast<unsigned char>(ch)); })) {
    const std::string digits = l.substr(4, 4), rest = l.substr(8);
    if (rest.empty()) return naca4(digits, false);
    if (rest == "_sharp") return naca4(digits, true);
  }
  std::vector<std::filesystem::path> tried;
  const std::filesystem::path given(name);
  if (given.has_extension()) tried.push_back(given.is_absolute() || airfoil_dir.empty() ? given : airfoil_dir / given);
  if (!airfoil_dir.empty()) {
    tried.push_back(airfoil_dir / (name + ".dat"));
    tried.push_back(airfoil_dir / (l + ".dat"));
  }
  for (const auto& p : tried)
    if (std::filesystem::is_regular_file(p)) return read_airfoil_file(p);
  std::string looked;
  for (const auto& p : tried) looked += (looked.empty() ? "" : ", ") + p.string();
  throw ConfigError(fmt::format("{}unknown airfoil '{}' (not naca<4 digits>[_sharp], and no coordinate file {})", pre,
                                name, looked.empty() ? "(no airfoil folder given)" : looked));
}

void check_planform(const BladePlanform& p) {
  const std::string who = p.name.empty() ? "planform" : "planform '" + p.name + "'";
  if (!(p.radius > 0)) throw ConfigError(fmt::format("{}: radius {} must be > 0", who, p.radius));
  if (!(p.root_cutout >= 0 && p.root_cutout < p.radius))
    throw ConfigError(fmt::format("{}: root cut-out {} must be in [0, R = {})", who, p.root_cutout, p.radius));
  const double tol = 1e-9 * p.radius;
  for (const RadialTable* t : {&p.chord, &p.twist_deg, &p.sweep, &p.droop}) {
    if (t->r.empty() || t->r.size() != t->value.size())
      throw ConfigError(fmt::format("{}: table {} is empty", who, t->source));
    for (std::size_t k = 1; k < t->r.size(); ++k)
      if (t->r[k] < t->r[k - 1])
        throw ConfigError(fmt::format("{}: table {}: radius {} after {}: radii must be sorted (non-decreasing)", who,
                                      t->source, t->r[k], t->r[k - 1]));
    if (t->r.front() > p.root_cutout + tol)
      throw ConfigError(fmt::format("{}: table {} starts at r = {} after the root cut-out r_root = {}", who, t->source,
                                    t->r.front(), p.root_cutout));
    if (t->r.back() < p.radius - tol)
      throw ConfigError(fmt::format("{}: table {} ends at r = {} before the tip R = {}", who, t->source, t->r.back(),
                                    p.radius));
  }
  for (std::size_t k = 0; k < p.chord.value.size(); ++k)
    if (!(p.chord.value[k] > 0))
      throw ConfigError(fmt::format("{}: table {}: chord {} at r = {} must be > 0", who, p.chord.source,
                                    p.chord.value[k], p.chord.r[k]));
  if (p.airfoil_stations.empty()) throw ConfigError(fmt::format("{}: no airfoil stations", who));
  for (std::size_t k = 1; k < p.airfoil_stations.size(); ++k)
    if (p.airfoil_stations[k].r < p.airfoil_stations[k - 1].r)
      throw ConfigError(fmt::format("{}: airfoil stations must be sorted by radius ({} after {})", who,
                                    p.airfoil_stations[k].r, p.airfoil_stations[k - 1].r));
  if (p.airfoil_stations.front().r > p.root_cutout + tol || p.airfoil_stations.back().r < p.radius - tol)
    throw ConfigError(fmt::format("{}: airfoil stations cover r = {}..{}, not the blade {}..{}", who,
                                  p.airfoil_stations.front().r, p.airfoil_stations.back().r, p.root_cutout, p.radius));
  for (const auto& s : p.airfoil_stations)
    if (!p.airfoils.count(s.airfoil))
      throw ConfigError(fmt::format("{}: unknown airfoil '{}' at r = {}", who, s.airfoil, s.r));
}

namespace {

RadialTable constant_table(double r0, double r1, double v, const std::string& source) {
  RadialTable t;
  t.r = {r0, r1};
  t.value = {v, v};
  t.source = source;
  return t;
}

}  // namespace

BladePlanform rectangular_planform(double radius, double chord, double root_cutout, const std::string& airfoil,
                                   const std::filesystem::path& airfoil_dir) {
  BladePlanform p;
  p.name = fmt::format("rectangular R {} c {} {}", radius, chord, airfoil);
  p.radius = radius;
  p.root_cutout = root_cutout;
  const std::string src = "rectangular_planform";
  p.chord = constant_table(0.0, radius, chord, src + " chord");
  p.twist_deg = constant_table(0.0, radius, 0.0, src + " twist");
  p.sweep = constant_table(0.0, radius, 0.0, src + " sweep");
  p.droop = constant_table(0.0, radius, 0.0, src + " droop");
  if (!(chord > 0)) throw ConfigError(fmt::format("{}: chord {} must be > 0", src, chord));
  p.airfoil_stations = {{0.0, airfoil}, {radius, airfoil}};
  p.airfoils[airfoil] = resample_section(planform_airfoil(airfoil, airfoil_dir, src));
  check_planform(p);
  return p;
}

BladePlanform caradonna_tung_planform(double root_cutout) {
  BladePlanform p = rectangular_planform(1.143, 0.1905, root_cutout, "naca0012");
  p.name = "caradonna_tung";
  return p;
}

// ---------------------------------------------------------------------------
// UH-60A-style tables.

namespace {

struct TableRow {
  int line = 0;
  std::vector<std::string> tokens;
};

std::vector<TableRow> read_rows(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ConfigError(fmt::format("{}: cannot open planform table", file.string()));
  std::vector<TableRow> rows;
  std::string line;
  int ln = 0;
  while (std::getline(in, line)) {
    ++ln;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    for (char& c : line)
      if (c == ',' || c == '\t' || c == '\r') c = ' ';
    std::istringstream s(line);
    TableRow r;
    r.line = ln;
    std::string tok;
    while (s >> tok) r.tokens.push_back(tok);
    rows.push_back(std::move(r));
  }
  if (rows.empty()) throw ConfigError(fmt::format("{}: no data lines", file.string()));
  return rows;
}

double number(const std::filesystem::path& file, const TableRow& row, std::size_t col, const char* what) {
  if (col >= row.tokens.size())
    throw ConfigError(fmt::format("{}:{}: missing column {} ({})", file.string(), row.line, col + 1, what));
  const std::string& t = row.tokens[col];
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end == t.c_str() || *end != '\0' || !std::isfinite(v))
    throw ConfigError(fmt::format("{}:{}: column {} ({}): '{}' is not a number", file.string(), row.line, col + 1,
                                  what, t));
  return v;
}

// Radii sorted (a repeated radius is a step), covering [r_root, R] (table units).
void check_radii(const std::filesystem::path& file, const std::vector<TableRow>& rows, const std::vector<double>& r,
                 double r_root, double radius) {
  for (std::size_t k = 1; k < r.size(); ++k)
    if (r[k] < r[k - 1])
      throw ConfigError(fmt::format("{}:{}: radius {} is smaller than {} on line {}: the table must be sorted by "
                                    "radius",
                                    file.string(), rows[k].line, r[k], r[k - 1], rows[k - 1].line));
  const double tol = 1e-9 * radius;
  if (r.front() > r_root + tol)
    throw ConfigError(fmt::format("{}:{}: the table starts at r = {} after the root cut-out r_root = {}",
                                  file.string(), rows.front().line, r.front(), r_root));
  if (r.back() < radius - tol)
    throw ConfigError(fmt::format("{}:{}: the table ends at r = {} before the tip R = {}", file.string(),
                                  rows.back().line, r.back(), radius));
}

}  // namespace

BladePlanform read_planform_tables(const std::filesystem::path& dir, const std::filesystem::path& airfoil_dir,
                                   const PlanformTableOptions& o) {
  const auto chord_file = dir / "chord.dat", twist_file = dir / "twist.dat", line_file = dir / "quarter_line.dat",
             airfoil_file = dir / "airfoil.dat";
  const auto chord_rows = read_rows(chord_file);
  std::vector<double> cr, cv;
  for (const auto& row : chord_rows) {
    cr.push_back(number(chord_file, row, 0, "radius"));
    cv.push_back(number(chord_file, row, 1, "chord"));
    if (!(cv.back() > 0))
      throw ConfigError(fmt::format("{}:{}: chord {} must be > 0", chord_file.string(), row.line, cv.back()));
  }
  const double radius = o.radius > 0 ? o.radius : cr.back();
  const double r_root = o.root_cutout > 0 ? o.root_cutout : cr.front();
  if (!(r_root < radius))
    throw ConfigError(fmt::format("{}: root cut-out {} must be smaller than the radius {}", dir.string(), r_root,
                                  radius));
  check_radii(chord_file, chord_rows, cr, r_root, radius);

  auto two_col = [&](const std::filesystem::path& f, std::size_t col, const char* what, double scale) {
    const auto rows = read_rows(f);
    RadialTable t;
    t.source = f.string();
    for (const auto& row : rows) {
      t.r.push_back(number(f, row, 0, "radius"));
      t.value.push_back(number(f, row, col, what));
    }
    check_radii(f, rows, t.r, r_root, radius);
    for (double& v : t.r) v *= o.length_scale;
    for (double& v : t.value) v *= scale;
    return t;
  };

  BladePlanform p;
  p.name = dir.filename().string();
  if (p.name.empty()) p.name = dir.parent_path().filename().string();
  p.length_unit = o.length_unit;
  p.radius = radius * o.length_scale;
  p.root_cutout = r_root * o.length_scale;
  p.chord.source = chord_file.string();
  for (std::size_t k = 0; k < cr.size(); ++k) {
    p.chord.r.push_back(cr[k] * o.length_scale);
    p.chord.value.push_back(cv[k] * o.length_scale);
  }
  p.twist_deg = two_col(twist_file, 1, "twist (deg)", 1.0);
  // quarter_line.dat y is positive forward: sweep (positive aft) = -y.
  p.sweep = two_col(line_file, 1, "chordwise offset y", -o.length_scale);
  p.droop = two_col(line_file, 2, "normal offset z", o.length_scale);

  const auto arows = read_rows(airfoil_file);
  std::vector<double> ar;
  for (const auto& row : arows) {
    ar.push_back(number(airfoil_file, row, 0, "radius"));
    if (row.tokens.size() < 2)
      throw ConfigError(fmt::format("{}:{}: missing column 2 (airfoil name)", airfoil_file.string(), row.line));
    const std::string& name = row.tokens[1];
    p.airfoil_stations.push_back({ar.back() * o.length_scale, name});
    if (!p.airfoils.count(name))
      p.airfoils[name] =
          resample_section(planform_airfoil(name, airfoil_dir, fmt::format("{}:{}", airfoil_file.string(), row.line)));
  }
  check_radii(airfoil_file, arows, ar, r_root, radius);
  check_planform(p);
  return p;
}

}  // namespace rotorflow::grid
