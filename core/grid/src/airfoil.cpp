#include "rotorflow/grid/airfoil.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/sdk/input_file.hpp"

namespace rotorflow::grid {

bool AirfoilCoordinates::closed_trailing_edge(double tol) const {
  if (x.empty()) return false;
  return std::hypot(x.front() - x.back(), y.front() - y.back()) <= tol;
}

double naca4_half_thickness(double x, double t, bool closed_te) {
  // NACA Report 824 (Abbott, von Doenhoff & Stivers); -0.1036 closes the TE.
  const double a4 = closed_te ? -0.1036 : -0.1015;
  return 5.0 * t * (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x +
                    a4 * x * x * x * x);
}

double naca0012_sharp_half_thickness(double x) {
  // NASA TMR sharp-TE NACA 0012 (shared/data/README.md); the bracket sums to 0 at x = 1.
  return 0.594689181 * (0.298222773 * std::sqrt(x) - 0.127125232 * x - 0.357907906 * x * x +
                        0.291984971 * x * x * x - 0.105174606 * x * x * x * x);
}

namespace {

// Lower TE -> LE -> upper TE from a camber line and a thickness law, thickness
// applied normal to the camber line, cosine spacing in x.
template <class Thickness, class Camber>
AirfoilCoordinates sample_section(const std::string& name, int n_per_side, Thickness yt,
                                  Camber camber) {
  if (n_per_side < 3) throw ConfigError(fmt::format("airfoil {}: need >= 3 points per side", name));
  AirfoilCoordinates a;
  a.name = name;
  const int n = n_per_side;
  std::vector<double> xs(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) xs[k] = 0.5 * (1.0 - std::cos(std::numbers::pi * k / (n - 1)));
  auto push = [&](double x, int side) {
    const auto [yc, dyc] = camber(x);
    const double th = std::atan(dyc), t = yt(x);
    a.x.push_back(x - side * t * std::sin(th));
    a.y.push_back(yc + side * t * std::cos(th));
  };
  for (int k = n - 1; k >= 0; --k) push(xs[k], -1);  // lower, TE -> LE
  for (int k = 1; k < n; ++k) push(xs[k], +1);       // upper, LE -> TE
  return a;
}

}  // namespace

AirfoilCoordinates naca4(const std::string& digits, bool closed_te, int n_per_side) {
  if (digits.size() != 4 || !std::all_of(digits.begin(), digits.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c));
      }))
    throw ConfigError(fmt::format("NACA 4-digit code '{}': expected 4 digits, e.g. 0012 or 2412", digits));
  const double m = (digits[0] - '0') / 100.0, p = (digits[1] - '0') / 10.0;
  const double t = std::stoi(digits.substr(2)) / 100.0;
  if (t <= 0) throw ConfigError(fmt::format("NACA '{}': thickness must be > 0", digits));
  if ((m > 0) != (p > 0))
    throw ConfigError(fmt::format("NACA '{}': camber and its position must both be zero or both non-zero", digits));
  auto camber = [m, p](double x) -> std::pair<double, double> {
    if (m == 0) return {0.0, 0.0};
    if (x < p) return {m / (p * p) * (2 * p * x - x * x), 2 * m / (p * p) * (p - x)};
    const double q = (1 - p) * (1 - p);
    return {m / q * (1 - 2 * p + 2 * p * x - x * x), 2 * m / q * (p - x)};
  };
  return sample_section(fmt::format("NACA {}{}", digits, closed_te ? " (closed TE)" : ""), n_per_side,
                        [t, closed_te](double x) { return naca4_half_thickness(x, t, closed_te); }, camber);
}

AirfoilCoordinates naca0012_sharp(int n_per_side) {
  auto a = sample_section("NACA 0012 (TMR sharp TE)", n_per_side, naca0012_sharp_half_thickness,
                          [](double) { return std::pair<double, double>{0.0, 0.0}; });
  // The formula is zero at x = 1 to ~1e-10: close it exactly.
  a.y.front() = 0.0;
  a.y.back() = 0.0;
  return a;
}

// ---------------------------------------------------------------------------
// Coordinate files.

namespace {

struct NumberLine {
  int line = 0;
  std::vector<double> v;
};

bool parse_numbers(const std::string& s, std::vector<double>& out) {
  out.clear();
  std::string t = s;
  for (char& c : t)
    if (c == ',' || c == '\t' || c == '\r') c = ' ';
  std::istringstream in(t);
  std::string tok;
  while (in >> tok) {
    for (char& c : tok)
      if (c == 'D' || c == 'd') c = 'e';
    char* end = nullptr;
    const double v = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0') return false;
    out.push_back(v);
  }
  return true;
}

}  // namespace

void check_airfoil_contour(const AirfoilCoordinates& a, const std::string& where, const std::vector<int>& lines) {
  const std::size_t n = a.size();
  auto at = [&](std::size_t k) {
    return lines.size() == n ? fmt::format("{}:{}", where, lines[k]) : fmt::format("{}: point {}", where, k + 1);
  };
  if (n < 4) throw GridError(fmt::format("{}: only {} points in the contour", where, n));
  // A blunt base is the straight segment last -> first point: it may be thick,
  // but not a missing part of the contour.
  const double gap = std::hypot(a.x.back() - a.x.front(), a.y.back() - a.y.front());
  if (gap > kMaxTrailingEdgeGap)
    throw GridError(fmt::format("{}: the contour does not close: its ends (line {} and {}) are {:.4g} chords apart "
                                "(a blunt trailing edge may be at most {} chords thick)",
                                at(0), lines.size() == n ? lines.front() : 1, lines.size() == n ? lines.back() : int(n),
                                gap, kMaxTrailingEdgeGap));
  // Self-intersection: every pair of non-adjacent segments, the base segment
  // (n-1 -> 0) included when the trailing edge is open.
  const bool open = gap > 0;
  const std::size_t nseg = open ? n : n - 1;
  auto seg = [&](std::size_t s) {
    const std::size_t e = s + 1 == n ? 0 : s + 1;
    return std::array<double, 4>{a.x[s], a.y[s], a.x[e], a.y[e]};
  };
  auto cross = [](double ax, double ay, double bx, double by) { return ax * by - ay * bx; };
  for (std::size_t s = 0; s < nseg; ++s) {
    const auto p = seg(s);
    for (std::size_t t = s + 2; t < nseg; ++t) {
      if (s == 0 && t + 1 == nseg && (open || a.closed_trailing_edge(0.0))) continue;  // adjacent through the TE
      const auto q = seg(t);
      const double d1 = cross(p[2] - p[0], p[3] - p[1], q[0] - p[0], q[1] - p[1]);
      const double d2 = cross(p[2] - p[0], p[3] - p[1], q[2] - p[0], q[3] - p[1]);
      const double d3 = cross(q[2] - q[0], q[3] - q[1], p[0] - q[0], p[1] - q[1]);
      const double d4 = cross(q[2] - q[0], q[3] - q[1], p[2] - q[0], p[3] - q[1]);
      if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
        throw GridError(fmt::format("{}: the contour intersects itself: the segment from this point crosses the "
                                    "segment from {}",
                                    at(s), at(t)));
    }
  }
}

AirfoilCoordinates read_airfoil_file(const std::filesystem::path& file) {
  // Not a regular file (a FIFO, a directory, /dev/zero): refused before opening.
  require_regular_file(file, "airfoil coordinate file");
  std::ifstream in(file);
  if (!in) throw IoError(fmt::format("{}: cannot open airfoil coordinate file", file.string()));
  AirfoilCoordinates a;
  std::vector<NumberLine> rows;
  std::vector<int> blank_after;  // indices into rows where a blank line preceded
  std::string line;
  int ln = 0;
  bool have_name = false, pending_blank = false;
  std::vector<double> v;
  while (std::getline(in, line)) {
    ++ln;
    const bool blank = line.find_first_not_of(" \t\r") == std::string::npos;
    if (blank) {
      pending_blank = true;
      continue;
    }
    if (!parse_numbers(line, v)) {
      if (!have_name && rows.empty()) {
        a.name = line.substr(0, line.find_last_not_of(" \t\r") + 1);
        have_name = true;
        continue;
      }
      throw IoError(fmt::format("{}:{}: expected two numbers 'x y', got '{}'", file.string(), ln, line));
    }
    if (v.size() != 2)
      throw IoError(fmt::format("{}:{}: expected two numbers 'x y', got {} values", file.string(), ln, v.size()));
    if (pending_blank) blank_after.push_back(static_cast<int>(rows.size()));
    pending_blank = false;
    rows.push_back({ln, v});
  }
  if (rows.size() < 5)
    throw IoError(fmt::format("{}: only {} coordinate lines, need at least 5", file.string(), rows.size()));

  std::vector<double> xs, ys;
  std::vector<int> ls;  // file line of each point (for messages)
  // Lednicer: the first numeric line holds the point counts of both surfaces.
  const auto& h = rows.front().v;
  const bool lednicer = h[0] >= 2 && h[1] >= 2 && std::floor(h[0]) == h[0] && std::floor(h[1]) == h[1];
  if (lednicer) {
    const auto nu = static_cast<std::size_t>(h[0]), nl = static_cast<std::size_t>(h[1]);
    if (rows.size() - 1 != nu + nl)
      throw IoError(fmt::format("{}:{}: Lednicer header announces {} + {} points, the file has {}",
                                file.string(), rows.front().line, nu, nl, rows.size() - 1));
    // Lower surface LE->TE reversed (TE->LE), then upper LE->TE without the shared LE.
    for (std::size_t k = nu + nl; k > nu; --k) {
      xs.push_back(rows[k].v[0]);
      ys.push_back(rows[k].v[1]);
      ls.push_back(rows[k].line);
    }
    const bool shared_le = std::hypot(rows[1].v[0] - rows[nu + 1].v[0], rows[1].v[1] - rows[nu + 1].v[1]) < 1e-12;
    for (std::size_t k = shared_le ? 2 : 1; k <= nu; ++k) {
      xs.push_back(rows[k].v[0]);
      ys.push_back(rows[k].v[1]);
      ls.push_back(rows[k].line);
    }
  } else {
    // Selig: TE -> upper -> LE -> lower -> TE; reverse to lower-first order.
    for (auto it = rows.rbegin(); it != rows.rend(); ++it) {
      xs.push_back(it->v[0]);
      ys.push_back(it->v[1]);
      ls.push_back(it->line);
    }
    // Selig runs counter-clockwise (upper first); after reversal the first half
    // must be the lower surface. Check with the signed area.
  }
  // Remove exact duplicate consecutive points (some files repeat the LE).
  std::vector<int> lines;
  for (std::size_t k = 0; k < xs.size(); ++k) {
    if (!a.x.empty() && a.x.back() == xs[k] && a.y.back() == ys[k]) continue;
    a.x.push_back(xs[k]);
    a.y.push_back(ys[k]);
    lines.push_back(ls[k]);
  }
  double area2 = 0;  // twice the signed area; clockwise (lower first) is negative
  for (std::size_t k = 0; k + 1 < a.size(); ++k) area2 += a.x[k] * a.y[k + 1] - a.x[k + 1] * a.y[k];
  area2 += a.x.back() * a.y.front() - a.x.front() * a.y.back();
  if (area2 > 0) {
    std::reverse(a.x.begin(), a.x.end());
    std::reverse(a.y.begin(), a.y.end());
    std::reverse(lines.begin(), lines.end());
  }
  const double xmin = *std::min_element(a.x.begin(), a.x.end());
  const double xmax = *std::max_element(a.x.begin(), a.x.end());
  if (!(xmax - xmin > 0)) throw IoError(fmt::format("{}: zero chord", file.string()));
  const double c = xmax - xmin;
  for (std::size_t k = 0; k < a.size(); ++k) {
    a.x[k] = (a.x[k] - xmin) / c;
    a.y[k] /= c;
  }
  if (a.name.empty()) a.name = file.filename().string();
  check_airfoil_contour(a, file.string(), lines);
  return a;
}

AirfoilCoordinates close_trailing_edge(const AirfoilCoordinates& a, double blend) {
  if (a.closed_trailing_edge(1e-12)) return a;
  if (!(blend > 0 && blend <= 1))
    throw ConfigError(fmt::format("airfoil '{}': trailing-edge closure length {} must be in (0, 1]", a.name, blend));
  const std::size_t le = static_cast<std::size_t>(std::min_element(a.x.begin(), a.x.end()) - a.x.begin());
  const double gx = a.x.back() - a.x.front(), gy = a.y.back() - a.y.front();  // lower -> upper TE
  const double xb = 1.0 - blend;
  AirfoilCoordinates c = a;
  c.name = a.name + " (TE closed)";
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a.x[k] <= xb) continue;
    const double t = (a.x[k] - xb) / blend, f = t * t * t;
    const double sgn = k < le ? 0.5 : -0.5;  // lower surface moves up, upper down
    c.x[k] += sgn * gx * f;
    c.y[k] += sgn * gy * f;
  }
  c.x.back() = c.x.front() = 0.5 * (a.x.front() + a.x.back());
  c.y.back() = c.y.front() = 0.5 * (a.y.front() + a.y.back());
  return c;
}

// ---------------------------------------------------------------------------
// Spline surface.

namespace {

// Natural cubic spline second derivatives (tridiagonal solve).
std::vector<double> spline_second_derivatives(const std::vector<double>& s, const std::vector<double>& f) {
  const std::size_t n = s.size();
  std::vector<double> m(n, 0.0), c(n, 0.0), d(n, 0.0);
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double h0 = s[k] - s[k - 1], h1 = s[k + 1] - s[k];
    const double a = h0 / 6, b = (h0 + h1) / 3, cc = h1 / 6;
    const double r = (f[k + 1] - f[k]) / h1 - (f[k] - f[k - 1]) / h0;
    const double den = b - a * c[k - 1];
    c[k] = cc / den;
    d[k] = (r - a * d[k - 1]) / den;
  }
  for (std::size_t k = n - 2; k >= 1; --k) {
    m[k] = d[k] - c[k] * m[k + 1];
    if (k == 1) break;
  }
  return m;
}

struct SplineEval {
  double f, df;
};

SplineEval eval_spline(const std::vector<double>& s, const std::vector<double>& f,
                       const std::vector<double>& m, double t) {
  t = std::clamp(t, s.front(), s.back());
  std::size_t k = static_cast<std::size_t>(std::upper_bound(s.begin(), s.end(), t) - s.begin());
  k = std::clamp<std::size_t>(k, 1, s.size() - 1) - 1;
  const double h = s[k + 1] - s[k];
  const double a = (s[k + 1] - t) / h, b = (t - s[k]) / h;
  const double val = a * f[k] + b * f[k + 1] + ((a * a * a - a) * m[k] + (b * b * b - b) * m[k + 1]) * h * h / 6;
  const double der = (f[k + 1] - f[k]) / h + (-(3 * a * a - 1) * m[k] + (3 * b * b - 1) * m[k + 1]) * h / 6;
  return {val, der};
}

// Solves g(x) = target for x in (lo, hi), g increasing, by bisection.
template <class G>
double bisect(G g, double target, double lo, double hi) {
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

AirfoilSurface::AirfoilSurface(const AirfoilCoordinates& p) : name_(p.name) {
  if (p.size() < 5 || p.x.size() != p.y.size())
    throw GridError(fmt::format("airfoil '{}': need at least 5 points", p.name));
  s_.push_back(0.0);
  x_.push_back(p.x[0]);
  y_.push_back(p.y[0]);
  for (std::size_t k = 1; k < p.size(); ++k) {
    const double d = std::hypot(p.x[k] - p.x[k - 1], p.y[k] - p.y[k - 1]);
    if (d <= 0) continue;  // coincident points carry no shape
    s_.push_back(s_.back() + d);
    x_.push_back(p.x[k]);
    y_.push_back(p.y[k]);
  }
  const double total = s_.back();
  for (double& v : s_) v /= total;
  mx_ = spline_second_derivatives(s_, x_);
  my_ = spline_second_derivatives(s_, y_);
  // Arc length of the spline (Simpson on a fine parameter table) and the LE.
  const std::size_t m = 40 * (s_.size() - 1);
  table_s_.resize(m + 1);
  table_l_.resize(m + 1);
  double best_x = 1e300;
  for (std::size_t k = 0; k <= m; ++k) {
    const double t = static_cast<double>(k) / m;
    table_s_[k] = t;
    if (k > 0) {
      auto speed = [&](double u) {
        const auto d = tangent(u);
        return std::hypot(d[0], d[1]);
      };
      const double t0 = table_s_[k - 1];
      table_l_[k] = table_l_[k - 1] + (t - t0) / 6 * (speed(t0) + 4 * speed(0.5 * (t0 + t)) + speed(t));
    }
    const double xv = point(t)[0];
    if (xv < best_x) {
      best_x = xv;
      s_le_ = t;
    }
  }
  length_ = table_l_.back();
  // Refine the LE: dx/ds = 0 near the coarse minimum (bisection on the derivative).
  const double h = 1.0 / m;
  double lo = std::max(0.0, s_le_ - h), hi = std::min(1.0, s_le_ + h);
  if (tangent(lo)[0] < 0 && tangent(hi)[0] > 0) s_le_ = bisect([&](double u) { return tangent(u)[0]; }, 0.0, lo, hi);
}

AirfoilCoordinates AirfoilSurface::coordinates() const {
  AirfoilCoordinates c;
  c.name = name_;
  c.x = x_;
  c.y = y_;
  return c;
}

bool AirfoilSurface::sharp_trailing_edge() const {
  return std::hypot(x_.back() - x_.front(), y_.back() - y_.front()) <= 1e-9;
}

std::array<double, 2> AirfoilSurface::point(double s) const {
  return {eval_spline(s_, x_, mx_, s).f, eval_spline(s_, y_, my_, s).f};
}

std::array<double, 2> AirfoilSurface::tangent(double s) const {
  return {eval_spline(s_, x_, mx_, s).df, eval_spline(s_, y_, my_, s).df};
}

double AirfoilSurface::arc_length(double s) const {
  s = std::clamp(s, 0.0, 1.0);
  const auto k = std::min<std::size_t>(static_cast<std::size_t>(s * (table_s_.size() - 1)), table_s_.size() - 2);
  const double w = (s - table_s_[k]) / (table_s_[k + 1] - table_s_[k]);
  return table_l_[k] + w * (table_l_[k + 1] - table_l_[k]);
}

double AirfoilSurface::parameter_at(double arc) const {
  arc = std::clamp(arc, 0.0, length_);
  auto k = static_cast<std::size_t>(std::upper_bound(table_l_.begin(), table_l_.end(), arc) - table_l_.begin());
  k = std::clamp<std::size_t>(k, 1, table_l_.size() - 1) - 1;
  double t = table_s_[k] + (arc - table_l_[k]) / (table_l_[k + 1] - table_l_[k]) * (table_s_[k + 1] - table_s_[k]);
  // One Newton step on the true arc length removes the table's linear error.
  const auto d = tangent(t);
  const double speed = std::hypot(d[0], d[1]);
  if (speed > 0) t += (arc - arc_length(t)) / speed;
  return std::clamp(t, 0.0, 1.0);
}

AirfoilCoordinates AirfoilSurface::redistribute(int n, double ds_le, double ds_te) const {
  if (n < 5) throw GridError(fmt::format("airfoil '{}': redistribute needs >= 5 points", name_));
  const int n_lower = (n + 1) / 2, n_upper = n - n_lower + 1;
  const double l_le = arc_length(s_le_);
  const double l_lower = l_le, l_upper = length_ - l_le;
  AirfoilCoordinates out;
  out.name = name_;
  auto emit = [&](double arc) {
    const auto p = point(parameter_at(arc));
    out.x.push_back(p[0]);
    out.y.push_back(p[1]);
  };
  const auto lower = vinokur_two_sided(n_lower, ds_te / l_lower, ds_le / l_lower);
  for (int k = 0; k < n_lower; ++k) emit(lower[k] * l_lower);
  const auto upper = vinokur_two_sided(n_upper, ds_le / l_upper, ds_te / l_upper);
  for (int k = 1; k < n_upper; ++k) emit(l_le + upper[k] * l_upper);
  // Keep the exact end points (the spline interpolates them).
  out.x.front() = x_.front();
  out.y.front() = y_.front();
  out.x.back() = x_.back();
  out.y.back() = y_.back();
  return out;
}

// ---------------------------------------------------------------------------
// Stretching functions (Vinokur, J. Comput. Phys. 50, 1983).

namespace {

double solve_sinh_over_x(double b) {  // sinh(x)/x = b, b > 1
  return bisect([](double x) { return std::sinh(x) / x; }, b, 1e-12, 100.0);
}
double solve_sin_over_x(double b) {  // sin(x)/x = b, 0 < b < 1, x in (0, pi)
  return bisect([](double x) { return -std::sin(x) / x; }, -b, 1e-12, std::numbers::pi - 1e-12);
}

std::vector<double> two_sided_raw(int n, double d0, double d1) {
  const int N = n - 1;
  const double s0 = N * d0, s1 = N * d1;  // ds/dxi at the ends
  const double b = 1.0 / std::sqrt(s0 * s1), a = std::sqrt(s1 / s0);
  std::vector<double> s(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double xi = static_cast<double>(k) / N;
    double u;
    if (b > 1.0 + 1e-6) {
      const double dy = solve_sinh_over_x(b);
      u = 0.5 * (1 + std::tanh(dy * (xi - 0.5)) / std::tanh(0.5 * dy));
    } else if (b < 1.0 - 1e-6) {
      const double dy = solve_sin_over_x(b);
      u = 0.5 * (1 + std::tan(dy * (xi - 0.5)) / std::tan(0.5 * dy));
    } else {
      u = xi * (1 + 2 * (b - 1) * (xi - 0.5) * (1 - xi));
    }
    s[k] = u / (a + (1 - a) * u);
  }
  s.front() = 0.0;
  s.back() = 1.0;
  return s;
}

}  // namespace

std::vector<double> vinokur_two_sided(int n, double d0, double d1) {
  if (n < 2 || !(d0 > 0) || !(d1 > 0) || d0 + d1 >= 1.0)
    throw GridError(fmt::format("stretching: {} points with end spacings {} and {} are impossible", n, d0, d1));
  if (n == 2) return {0.0, 1.0};
  // The function matches ds/dxi at the ends; iterate so the actual first and last
  // intervals equal the requested spacings.
  double e0 = d0, e1 = d1;
  std::vector<double> s;
  for (int it = 0; it < 30; ++it) {
    s = two_sided_raw(n, e0, e1);
    const double a0 = s[1] - s[0], a1 = s[n - 1] - s[n - 2];
    if (std::abs(a0 / d0 - 1) < 1e-10 && std::abs(a1 / d1 - 1) < 1e-10) break;
    e0 *= d0 / a0;
    e1 *= d1 / a1;
  }
  return s;
}

std::vector<double> vinokur_one_sided(int n, double d0) {
  if (n < 2 || !(d0 > 0) || d0 >= 1.0)
    throw GridError(fmt::format("stretching: {} points with first spacing {} is impossible", n, d0));
  const int N = n - 1;
  std::vector<double> s(static_cast<std::size_t>(n));
  double e0 = d0;
  for (int it = 0; it < 30; ++it) {
    const double b = 1.0 / (N * e0);  // 1 / (ds/dxi at 0)
    for (int k = 0; k < n; ++k) {
      const double xi = static_cast<double>(k) / N;
      if (b > 1.0 + 1e-6) {
        const double dy = 0.5 * solve_sinh_over_x(b);  // sinh(2 dy)/(2 dy) = b
        s[k] = 1 + std::tanh(dy * (xi - 1)) / std::tanh(dy);
      } else if (b < 1.0 - 1e-6) {
        const double dy = 0.5 * solve_sin_over_x(b);
        s[k] = 1 + std::tan(dy * (xi - 1)) / std::tan(dy);
      } else {
        s[k] = xi;
      }
    }
    s.front() = 0.0;
    s.back() = 1.0;
    const double a0 = s[1];
    if (std::abs(a0 / d0 - 1) < 1e-10) break;
    e0 *= d0 / a0;
  }
  return s;
}

}  // namespace rotorflow::grid
