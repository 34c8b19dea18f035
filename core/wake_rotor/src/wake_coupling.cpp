#include "rotorflow/wake_rotor/wake_coupling.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "rotorflow/core/output.hpp"
#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/sdk/input_file.hpp"

namespace rotorflow::wake_rotor {

using liftingline::ExternalInflow;
using liftingline::RotorAirloads;

namespace {
constexpr double kPi = wake::kPi;
constexpr double kDeg = kPi / 180.0;
}  // namespace

RotorWakeInput wake_input(const RotorAirloads& a, const liftingline::RotorDefinition& rotor,
                          const liftingline::RotorOperatingState& op, double nu) {
  RotorWakeInput in;
  in.blades = rotor.blades;
  in.root_cutout = rotor.root_cutout;
  in.tip_radius = 1.0;
  in.mu = op.mu;
  in.alpha_s = op.alpha_s;
  in.precone = rotor.precone;
  in.beta0 = op.beta0, in.beta1c = op.beta1c, in.beta1s = op.beta1s;
  in.nu = nu;
  in.solidity = rotor.solidity();
  in.circulation.r = a.r;
  in.circulation.dr = a.dr;
  in.circulation.n_psi = a.n_psi;
  in.circulation.gamma = a.gamma;
  return in;
}

ExternalInflow wake_inflow(const WakeGeometry& g, const std::vector<double>& r, WakeInducer& inducer,
                           double exclude_own_deg) {
  std::vector<double> psi_deg(g.n_psi), values(r.size() * g.n_psi);
  for (int k = 0; k < g.n_psi; ++k) {
    const double psi = k * g.dpsi;
    psi_deg[k] = psi / kDeg;
    wake::PointArrays p;
    for (double ri : r) p.add(ri * std::cos(psi), ri * std::sin(psi), 0.0);
    wake::VelocityArrays v(p.size());
    InducedVelocity out = v.view();
    induce_wake(g, k, p.view(), out, inducer, exclude_own_deg > 0 ? 0 : -1, exclude_own_deg * kDeg);
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (!std::isfinite(v.w[i])) throw NumericalError("wake inflow: non-finite velocity at the blade");
      values[i * g.n_psi + k] = -v.w[i];  // lambda_i positive down
    }
  }
  return ExternalInflow(r, psi_deg, values);
}

LiftingLineWakeResult couple_lifting_line_wake(const liftingline::RotorDefinition& rotor,
                                               const liftingline::AirfoilModel& airfoil,
                                               liftingline::RotorOptions options,
                                               const liftingline::RotorOperatingState& op, double nu,
                                               WakeModel& model, WakeInducer& inducer, const CouplingOptions& co,
                                               const std::function<void(const std::string&)>& log) {
  LiftingLineWakeResult res;
  // Start: uniform momentum inflow (thesis Section 2.4.6, first step).
  liftingline::RotorOptions start = options;
  start.inflow = liftingline::InflowKind::Uniform;
  res.airloads = liftingline::RotorLiftingLine(rotor, airfoil, start).solve(op);
  if (log) log(fmt::format("wake coupling: uniform-inflow start, CT = {:.6f}", res.airloads.ct));
  const double exclude = options.weissinger ? options.near_wake_deg : 0.0;
  std::vector<double> gamma = res.airloads.gamma;
  double ct_prev = res.airloads.ct;
  const WakeGeometry* warm = nullptr;
  for (int it = 1; it <= co.max_iterations; ++it) {
    liftingline::RotorAirloads used = res.airloads;
    used.gamma = gamma;
    res.wake = model.solve(wake_input(used, rotor, op, nu), inducer, warm);
    warm = &res.wake.geometry;
    res.wake_rms_histories.push_back(res.wake.rms_history);
    CouplingIteration h;
    h.wake_iterations = res.wake.iterations;
    h.wake_rms = res.wake.rms_history.empty() ? 0.0 : res.wake.rms_history.back();
    h.wake_converged = res.wake.converged;
    if (!res.wake.converged) {
      h.ct = res.airloads.ct;
      res.history.push_back(h);
      res.wake_failed = true;
      if (log) log("wake coupling: " + res.wake.message);
      return res;
    }
    liftingline::RotorOptions ext = options;
    ext.inflow = liftingline::InflowKind::External;
    ext.external = std::make_shared<ExternalInflow>(wake_inflow(res.wake.geometry, res.airloads.r, inducer, exclude));
    res.airloads = liftingline::RotorLiftingLine(rotor, airfoil, ext).solve(op);
    h.ct = res.airloads.ct;
    res.history.push_back(h);
    if (log)
      log(fmt::format("wake coupling {}: CT = {:.6f}, wake {} ({} iterations, RMS {:.3g})", it, h.ct,
                      res.wake.converged ? "converged" : "not converged", h.wake_iterations, h.wake_rms));
    for (std::size_t i = 0; i < gamma.size(); ++i)
      gamma[i] += co.relaxation * (res.airloads.gamma[i] - gamma[i]);
    if (std::abs(h.ct - ct_prev) <= co.tolerance * std::abs(h.ct)) {
      res.converged = true;
      return res;
    }
    ct_prev = h.ct;
  }
  return res;
}

namespace {
double interp(const std::vector<double>& x, const std::vector<double>& y, double xi) {
  if (x.empty()) return NAN;
  if (xi <= x.front()) return y.front();
  for (std::size_t i = 1; i < x.size(); ++i)
    if (xi <= x[i]) {
      const double f = (xi - x[i - 1]) / (x[i] - x[i - 1]);
      return (1 - f) * y[i - 1] + f * y[i];
    }
  return y.back();
}
}  // namespace

double TipVortexTrajectory::r_at(double a) const { return interp(age_deg, r, a); }
double TipVortexTrajectory::z_below_at(double a) const { return interp(age_deg, z_below, a); }

TipVortexTrajectory tip_vortex_trajectory(const WakeGeometry& g) {
  TipVortexTrajectory t;
  const double z0 = g.z[g.index(0, 0, 0, 0)];
  for (int j = 0; j <= g.n_age; ++j) {
    const std::size_t i = g.index(0, 0, 0, j);
    t.age_deg.push_back(g.age_deg(j));
    t.r.push_back(std::hypot(g.x[i], g.y[i]));
    t.z_below.push_back(z0 - g.z[i]);
  }
  return t;
}

TrajectoryComparison compare_tip_vortex(const TipVortexTrajectory& t, const std::filesystem::path& csv,
                                        double theta_deg) {
  // Not a regular file (a FIFO, a directory, /dev/zero): refused before opening.
  require_regular_file(csv, "tip-vortex reference table");
  std::ifstream in(csv);
  if (!in) throw IoError("cannot read " + csv.string());
  std::string line;
  std::getline(in, line);
  if (line.rfind("theta_deg,CT,quantity,wake_age_deg,value", 0) != 0)
    throw IoError(csv.string() + ":1: expected the header theta_deg,CT,quantity,wake_age_deg,value");
  TrajectoryComparison c;
  double r2 = 0, z2 = 0;
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    std::stringstream ss(line);
    std::string f[5];
    for (auto& x : f) std::getline(ss, x, ',');
    double theta, age, value;
    try {
      theta = std::stod(f[0]), age = std::stod(f[3]), value = std::stod(f[4]);
    } catch (const std::exception&) {
      throw IoError(fmt::format("{}:{}: unreadable row '{}'", csv.string(), lineno, line));
    }
    if (std::abs(theta - theta_deg) > 1e-9) continue;
    if (age > t.age_deg.back() + 1e-9) continue;
    TrajectoryComparison::Row row{f[2], age, value, 0.0};
    if (f[2] == "r_over_R") {
      row.computed = t.r_at(age);
      const double e = row.computed - value;
      c.r_max_abs = std::max(c.r_max_abs, std::abs(e)), r2 += e * e, ++c.r_points;
    } else if (f[2] == "z_over_R_below_rotor") {
      row.computed = t.z_below_at(age);
      const double e = row.computed - value;
      c.z_max_abs = std::max(c.z_max_abs, std::abs(e)), z2 += e * e, ++c.z_points;
    } else {
      continue;
    }
    c.rows.push_back(row);
  }
  if (c.r_points) c.r_rms = std::sqrt(r2 / c.r_points);
  if (c.z_points) c.z_rms = std::sqrt(z2 / c.z_points);
  return c;
}

void write_wake_csv(const std::filesystem::path& file, const WakeGeometry& g, int k, double radius_m,
                    double gamma_scale) {
  CsvWriter csv(file, {"blade", "filament", "age_deg", "x", "y", "z", "gamma", "core_radius"});
  for (int b = 0; b < g.blades; ++b)
    for (int f = 0; f < g.filaments; ++f)
      for (int j = 0; j <= g.n_age; ++j) {
        const std::size_t i = g.index(k, b, f, j);
        // DESIGN.md §5 hub frame: x forward along the flight path (the lifting
        // line's x points aft at psi = 0), y to the advancing side, z up.
        csv.row({double(b), double(f), g.age_deg(j), -g.x[i] * radius_m, g.y[i] * radius_m, g.z[i] * radius_m,
                 g.gamma[i] * gamma_scale, g.core_radius[i] * radius_m});
      }
  csv.flush();
}

void write_wake_vtk(const std::filesystem::path& file, const WakeGeometry& g, int k, double radius_m,
                    double gamma_scale) {
  std::ostringstream o;
  o.precision(10);
  const std::size_t per = g.nodes_per_filament(), lines = static_cast<std::size_t>(g.blades) * g.filaments;
  o << "# vtk DataFile Version 3.0\nrotorflow wake (metres, hub frame: x aft at psi = 0, y advancing side, z up)\n"
    << "ASCII\nDATASET POLYDATA\nPOINTS " << lines * per << " double\n";
  for (int b = 0; b < g.blades; ++b)
    for (int f = 0; f < g.filaments; ++f)
      for (int j = 0; j <= g.n_age; ++j) {
        const std::size_t i = g.index(k, b, f, j);
        o << g.x[i] * radius_m << ' ' << g.y[i] * radius_m << ' ' << g.z[i] * radius_m << '\n';
      }
  o << "LINES " << lines << ' ' << lines * (per + 1) << '\n';
  for (std::size_t l = 0; l < lines; ++l) {
    o << per;
    for (std::size_t j = 0; j < per; ++j) o << ' ' << l * per + j;
    o << '\n';
  }
  o << "POINT_DATA " << lines * per << "\nSCALARS gamma double 1\nLOOKUP_TABLE default\n";
  for (int b = 0; b < g.blades; ++b)
    for (int f = 0; f < g.filaments; ++f)
      for (int j = 0; j <= g.n_age; ++j) o << g.gamma[g.index(k, b, f, j)] * gamma_scale << '\n';
  o << "SCALARS core_radius double 1\nLOOKUP_TABLE default\n";
  for (int b = 0; b < g.blades; ++b)
    for (int f = 0; f < g.filaments; ++f)
      for (int j = 0; j <= g.n_age; ++j) o << g.core_radius[g.index(k, b, f, j)] * radius_m << '\n';
  write_file_atomic(file, o.str());
}

}  // namespace rotorflow::wake_rotor
