#include "rotorflow/structure_case/blade_tables.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/sdk/input_file.hpp"

namespace rotorflow {
namespace fs = std::filesystem;

double SpanTable::value(double at) const {
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  auto it = std::upper_bound(x.begin(), x.end(), at);
  const std::size_t k = std::size_t(it - x.begin());
  const double x0 = x[k - 1], x1 = x[k];
  return x1 > x0 ? y[k - 1] + (y[k] - y[k - 1]) * (at - x0) / (x1 - x0) : y[k];
}

double SpanTable::mean(double a, double b) const {
  if (!(b > a)) return value(a);
  // Integrate the polyline (with constant extensions) over [a, b].
  double sum = 0.0;
  auto piece = [&](double lo, double hi, double ylo, double yhi) {
    const double l = std::max(lo, a), h = std::min(hi, b);
    if (h <= l) return;
    auto at = [&](double t) { return hi > lo ? ylo + (yhi - ylo) * (t - lo) / (hi - lo) : ylo; };
    sum += 0.5 * (at(l) + at(h)) * (h - l);
  };
  piece(-1e300, x.front(), y.front(), y.front());
  for (std::size_t k = 0; k + 1 < x.size(); ++k) piece(x[k], x[k + 1], y[k], y[k + 1]);
  piece(x.back(), 1e300, y.back(), y.back());
  return sum / (b - a);
}

SpanTable read_span_table(const fs::path& file, double x_scale, double y_scale, const std::string& expect_unit) {
  // Not a regular file (a FIFO, a directory, /dev/zero): refused before opening.
  require_regular_file(file, "blade table");
  std::ifstream in(file);
  if (!in) throw IoError(file.string() + ": cannot open blade table");
  SpanTable t;
  t.file = file.string();
  std::string line, units;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    if (line[first] == '#') {
      units += line + "\n";
      continue;
    }
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream is(line);
    double xv, yv;
    if (!(is >> xv >> yv))
      throw IoError(file.string() + ":" + std::to_string(lineno) + ": expected two numbers 'x value', got '" + line + "'");
    if (!std::isfinite(xv) || !std::isfinite(yv))
      throw IoError(file.string() + ":" + std::to_string(lineno) + ": non-finite value in '" + line + "'");
    // Masses, stiffnesses and inertias are magnitudes: a negative one is a
    // typo or a sign convention the model does not have.
    if (yv < 0 && (expect_unit == "kg/m" || expect_unit == "N-m^2" || expect_unit == "kg-m"))
      throw IoError(file.string() + ":" + std::to_string(lineno) + ": negative value " + std::to_string(yv) + " (" +
                    expect_unit + "); a mass, stiffness or inertia cannot be negative");
    if (!t.x.empty() && xv * x_scale < t.x.back())
      throw IoError(file.string() + ":" + std::to_string(lineno) + ": x decreases (" + std::to_string(xv) + ")");
    t.x.push_back(xv * x_scale);
    t.y.push_back(yv * y_scale);
  }
  if (t.x.size() < 2) throw IoError(file.string() + ": blade table needs at least two rows");
  // Header lines such as "#mm  kg/m": when units are stated they must be the expected ones.
  const bool states_units = units.find("mm") != std::string::npos || units.find("N-m") != std::string::npos ||
                            units.find("kg") != std::string::npos;
  if (!expect_unit.empty() && states_units && units.find(expect_unit) == std::string::npos)
    throw IoError(file.string() + ": header does not state the expected unit '" + expect_unit + "'");
  return t;
}

BladeProperties read_blade_tables(const fs::path& folder, const BladeTableOptions& opt) {
  if (!fs::is_directory(folder)) throw IoError(folder.string() + ": blade table folder not found");
  // x: mm -> m everywhere. Values: kg/m, N m^2, kg m as stated in the headers;
  // cg / ea positions mm -> m; twist in degrees.
  constexpr double mm = 1e-3;
  const SpanTable mass = read_span_table(folder / "mass.dat", mm, 1.0, "kg/m");
  const SpanTable flap = read_span_table(folder / "flapping_stiffness.dat", mm, 1.0, "N-m^2");
  const SpanTable lag = read_span_table(folder / opt.lag_stiffness_file, mm, 1.0, "N-m^2");
  const SpanTable gj = read_span_table(folder / "torsional_stiffness.dat", mm, 1.0, "N-m^2");
  const SpanTable inertia = read_span_table(folder / "torsional_inertia.dat", mm, 1.0, "kg-m");
  const SpanTable cg = read_span_table(folder / "cg.dat", mm, mm, "mm");
  const SpanTable ea = read_span_table(folder / "ea.dat", mm, mm, "mm");
  const SpanTable twist = read_span_table(folder / "twist.dat", mm, 1.0, "");

  std::vector<double> breaks;
  for (const SpanTable* t : {&mass, &flap, &lag, &gj, &inertia, &cg, &ea, &twist})
    breaks.insert(breaks.end(), t->x.begin(), t->x.end());
  breaks.push_back(opt.radius);
  std::sort(breaks.begin(), breaks.end());
  // Merge stations closer than 0.1 mm (digitising noise), keep those inside the blade.
  std::vector<double> r;
  for (double b : breaks)
    if (b <= opt.radius + 1e-9 && (r.empty() || b - r.back() > 1e-4)) r.push_back(b);
  if (r.back() < opt.radius - 1e-4) r.push_back(opt.radius);
  else r.back() = opt.radius;

  // First tabulated torsional inertia, for the zero (no data) root region.
  double first_inertia = 0.0;
  for (double v : inertia.y)
    if (v > 0) {
      first_inertia = v;
      break;
    }

  BladeProperties b;
  b.radius = opt.radius;
  bool started = false;
  for (std::size_t k = 0; k + 1 < r.size(); ++k) {
    const double a = r[k], c = r[k + 1];
    const double m = mass.mean(a, c), ef = flap.mean(a, c), el = lag.mean(a, c), g = gj.mean(a, c);
    if (!started) {
      if (!(m > 0 && ef > 0 && el > 0 && g > 0)) continue;
      started = true;
      b.r.push_back(a);
    }
    b.r.push_back(c);
    b.mass.push_back(m);
    b.ei_flap.push_back(ef);
    b.ei_lag.push_back(el);
    b.gj.push_back(g);
    const double ip = inertia.mean(a, c);
    b.polar_inertia.push_back(ip > 0 ? ip : first_inertia);
    // The tables give cg and elastic axis as chordwise positions (mm) on the
    // same reference; the offset of the cg ahead of the elastic axis is their
    // difference (both increase towards the leading edge in the tables).
    b.cg_offset.push_back(opt.offsets ? cg.mean(a, c) - ea.mean(a, c) : 0.0);
    b.tc_offset.push_back(0.0);  // no tension-centre table: taken on the elastic axis
    b.twist_deg.push_back(twist.mean(a, c));
    b.ea_axial.push_back(0.0);   // no axial stiffness table: inextensible
  }
  if (!started || b.r.size() < 2)
    throw IoError(folder.string() + ": no blade segment with positive mass and stiffness below r = " +
                  std::to_string(opt.radius) + " m");
  // Zero-valued properties inside the blade (not only at the root) are bad data.
  for (std::size_t k = 0; k < b.mass.size(); ++k)
    if (!(b.mass[k] > 0 && b.ei_flap[k] > 0 && b.ei_lag[k] > 0 && b.gj[k] > 0))
      throw IoError(folder.string() + ": zero mass or stiffness between r = " + std::to_string(b.r[k]) + " and " +
                    std::to_string(b.r[k + 1]) + " m");
  return b;
}

}  // namespace rotorflow
