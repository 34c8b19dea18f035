#include "rotorflow/structure_case/blade_response.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "rotorflow/core/output.hpp"
#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/sdk/structure/blade_loads.hpp"

namespace rotorflow {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

BlockSpec airloads_block() {
  BlockSpec b;
  b.name = "airloads";
  b.doc = "periodic sectional airloads: prescribed harmonics or a quasi-steady strip theory (Eq. 2.42)";
  b.required = true;
  b.discriminator = "type";
  ParamSchema& s = b.schema;
  s.add_choice("type", {"harmonic", "quasi_steady"}).make_required().with_doc("prescribed harmonics or quasi-steady");
  s.add_choice("frame", {"undeformed", "deformed", "deformed_section"}, std::string("undeformed"))
      .with_doc("frame of the airloads (Eq. 2.43): undeformed blade, carried by the elastic slopes and twist, "
                "or the deformed section's chord axes (pitch included)");
  s.add_choice("force_summation", {"full", "linear"}, std::string("full"))
      .with_doc("full: every product of the deflections in the force summation; linear: moments linearised like "
                "the beam models (a hinge then carries no moment to round-off)");
  s.add_int("azimuths", 72).range(4, 3600).with_unit("-")
      .with_doc("azimuths of the outputs over one revolution (a multiple of rotor.blades)");
  ParamSchema h;
  h.add_choice("span", {"uniform", "linear"}, std::string("uniform"))
      .with_doc("spanwise shape: uniform, or growing linearly with r / R");
  for (const char* q : {"normal", "chord", "moment"}) {
    const std::string unit = std::string(q) == "moment" ? "N m/m" : "N/m";
    h.add_real_list(std::string(q) + "_cos", std::vector<double>{})
        .with_unit(unit)
        .with_doc(std::string(q) + " (chord: positive aft) cosine harmonics 0, 1, 2, ... per rev (the first is the mean)");
    h.add_real_list(std::string(q) + "_sin", std::vector<double>{})
        .with_unit(unit)
        .with_doc(std::string(q) + " sine harmonics 0, 1, 2, ... per rev (the first is ignored)");
  }
  b.variants["harmonic"] = h;
  ParamSchema q;
  q.add_real("density", 1.225).at_least(0.0, false).with_unit("kg/m^3").with_doc("air density");
  q.add_real("chord", 0.527).at_least(0.0, false).with_unit("m").with_doc("blade chord (constant)");
  q.add_real("lift_slope", 5.73).at_least(0.0, false).with_unit("1/rad").with_doc("lift-curve slope a");
  q.add_real("cd0", 0.0).at_least(0.0).with_unit("-").with_doc("profile drag coefficient d0");
  q.add_real("inflow_ratio", 0.0).with_unit("-").with_doc("uniform inflow lambda (through the disc, positive down)");
  q.add_real("advance_ratio", 0.0).range(0.0, 0.5).with_unit("-").with_doc("mu (in the disc plane)");
  q.add_real("theta0_deg", 0.0).range(-20, 30).with_unit("deg").with_doc("collective pitch of the airloads");
  q.add_real("theta1c_deg", 0.0).range(-20, 20).with_unit("deg").with_doc("lateral cyclic (cos psi)");
  q.add_real("theta1s_deg", 0.0).range(-20, 20).with_unit("deg").with_doc("longitudinal cyclic (sin psi)");
  b.variants["quasi_steady"] = q;
  return b;
}

double harmonic_sum(const std::vector<double>& c, const std::vector<double>& s, double psi) {
  double v = c.empty() ? 0.0 : c[0];
  for (std::size_t h = 1; h < c.size(); ++h) v += c[h] * std::cos(double(h) * psi);
  for (std::size_t h = 1; h < s.size(); ++h) v += s[h] * std::sin(double(h) * psi);
  return v;
}

double twist_at(const BladeProperties& b, double r) {
  if (b.twist_deg.empty()) return 0.0;
  auto it = std::upper_bound(b.r.begin(), b.r.end(), r);
  std::size_t k = it == b.r.begin() ? 0 : std::size_t(it - b.r.begin()) - 1;
  return b.twist_deg[std::min(k, b.twist_deg.size() - 1)] * kDeg;
}

// Flap inertia about the root (hinge or clamp): I_b = int m (r - e)^2 dr.
double flap_inertia(const BladeProperties& b, double e) {
  double ib = 0.0;
  for (std::size_t k = 0; k + 1 < b.r.size(); ++k) {
    const double lo = std::max(b.r[k], e) - e, hi = b.r[k + 1] - e;
    if (hi > lo) ib += b.mass[k] * (hi * hi * hi - lo * lo * lo) / 3.0;
  }
  return ib;
}

const char* kLoadNames[6] = {"radial_N", "lag_shear_N", "flap_shear_N", "torsion_Nm", "flap_moment_Nm", "lag_moment_Nm"};
const char* kHubNames[6] = {"Fx_N", "Fy_N", "Fz_N", "Mx_Nm", "My_Nm", "Mz_Nm"};

RunStatus run_blade_response(RunContext& ctx) {
  const Case& c = ctx.c;
  const BladeProperties blade = blade_from_case(c);
  const RotorSetup rotor = rotor_from_case(c, blade);
  if (!(rotor.omega > 0)) throw ConfigError(c.file + ": rotor: blade_response needs a rotor speed > 0");
  const Params& a = c.params("airloads");
  const std::size_t n_psi = std::size_t(a.integer("azimuths"));
  if (n_psi % std::size_t(rotor.blades) != 0)
    throw ConfigError(c.file + ": airloads.azimuths = " + std::to_string(n_psi) + " must be a multiple of rotor.blades (" +
                      std::to_string(rotor.blades) + ") for the hub loads");

  auto model = c.create<StructuralModel>(ctx.registry, "structure");
  model->setup(blade, rotor);
  const Modes modes = model->modes(8);
  ResponseInput in;
  in.n_psi = n_psi;
  in.linear_loads = a.text("force_summation") == "linear";
  const std::string frame = a.text("frame");
  in.frame = frame == "deformed" ? AirloadFrame::deformed
             : frame == "deformed_section" ? AirloadFrame::deformed_section : AirloadFrame::undeformed;
  const double radius = blade.radius, om = rotor.omega;
  nlohmann::json& s = ctx.summary;
  if (a.text("type") == "harmonic") {
    const bool linear = a.text("span") == "linear";
    const std::vector<double> nc = a.reals("normal_cos"), ns = a.reals("normal_sin"), cc = a.reals("chord_cos"),
                              cs = a.reals("chord_sin"), mc = a.reals("moment_cos"), ms = a.reals("moment_sin");
    in.loads = [=](double r, double psi) {
      const double shape = linear ? r / radius : 1.0;
      return SectionalLoads{shape * harmonic_sum(nc, ns, psi), shape * harmonic_sum(cc, cs, psi),
                            shape * harmonic_sum(mc, ms, psi)};
    };
  } else {
    // Eq. 2.42 with c0 = a theta, c1 = a, d0 = cd0 (dimensional: 1/2 rho c).
    const double rho = a.real("density"), chord = a.real("chord"), slope = a.real("lift_slope"), cd0 = a.real("cd0");
    const double lambda = a.real("inflow_ratio"), mu = a.real("advance_ratio");
    const double th0 = a.real("theta0_deg") * kDeg, th1c = a.real("theta1c_deg") * kDeg,
                 th1s = a.real("theta1s_deg") * kDeg;
    const BladeProperties bl = blade;
    in.state_loads = [=](double r, double psi, const SectionState& st) {
      const double ut = om * r + mu * om * radius * std::sin(psi);
      const double up = lambda * om * radius + st.w_dot + mu * om * radius * st.dw * std::cos(psi);
      const double theta = th0 + th1c * std::cos(psi) + th1s * std::sin(psi) + twist_at(bl, r) + st.phi;
      const double q = 0.5 * rho * chord;
      return SectionalLoads{q * (slope * theta * ut * ut - (slope + cd0) * ut * up),
                            q * (cd0 * ut * ut + slope * theta * up * ut - slope * up * up), 0.0};
    };
    const double e = rotor.articulated ? rotor.hinge_offset : std::max(rotor.hinge_offset, blade.r.front());
    s["lock_number"] = rho * slope * chord * std::pow(radius, 4) / flap_inertia(blade, e);
  }

  const BladeResponse resp = model->solve_response(in);
  const BladeLoads loads = model->response_loads();
  ctx.progress.message(fmt::format("periodic response: {} Newton iterations, residual {:.2e}", resp.newton_iterations,
                                   resp.residual));
  const std::size_t nst = resp.stations.size(), np = resp.psi.size();

  {
    CsvWriter w(ctx.out_dir / "response.csv", {"r_m", "psi_deg", "u_m", "v_m", "w_m", "phi_rad", "dv_dr", "dw_dr"});
    for (std::size_t ip = 0; ip < np; ++ip)
      for (std::size_t is = 0; is < nst; ++is) {
        std::vector<double> row = {resp.stations[is], resp.psi[ip] / kDeg};
        for (std::size_t q = 0; q < 6; ++q) row.push_back(resp.values[(q * np + ip) * nst + is]);
        w.row(row);
      }
  }
  {
    std::vector<std::string> cols = {"r_m", "psi_deg"};
    for (const char* n : kLoadNames) cols.push_back(n);
    for (const char* n : {"flap_moment_curvature_Nm", "lag_moment_curvature_Nm", "torsion_curvature_Nm"}) cols.push_back(n);
    CsvWriter w(ctx.out_dir / "sectional_loads.csv", cols);
    for (std::size_t ip = 0; ip < np; ++ip)
      for (std::size_t is = 0; is < nst; ++is) {
        std::vector<double> row = {loads.stations[is], loads.psi[ip] / kDeg};
        for (std::size_t q = 0; q < 6; ++q) row.push_back(loads.sectional[(q * np + ip) * nst + is]);
        for (std::size_t q = 0; q < 3; ++q) row.push_back(loads.curvature[(q * np + ip) * nst + is]);
        w.row(row);
      }
  }
  nlohmann::json root_mean = nlohmann::json::object();
  {
    std::vector<std::string> cols = {"psi_deg"};
    for (const char* n : kLoadNames) cols.push_back(n);
    CsvWriter w(ctx.out_dir / "root_loads.csv", cols);
    std::vector<double> mean(6, 0.0);
    for (std::size_t ip = 0; ip < np; ++ip) {
      std::vector<double> row = {loads.psi[ip] / kDeg};
      for (std::size_t q = 0; q < 6; ++q) {
        const double v = loads.sectional[(q * np + ip) * nst];
        row.push_back(v);
        mean[q] += v / double(np);
      }
      w.row(row);
    }
    for (std::size_t q = 0; q < 6; ++q) root_mean[kLoadNames[q]] = mean[q];
  }

  // Hub loads of N_b blades and their harmonics: only 0 and p N_b per rev
  // survive the summation; the leak of the others measures round-off.
  std::vector<structure::Harmonics> hh;
  for (std::size_t q = 0; q < 6; ++q) hh.push_back(structure::harmonics(&loads.hub[q * np], np));
  {
    std::vector<std::string> cols = {"psi_deg"};
    for (const char* n : kHubNames) cols.push_back(n);
    CsvWriter w(ctx.out_dir / "hub_loads.csv", cols);
    for (std::size_t ip = 0; ip < np; ++ip) {
      std::vector<double> row = {loads.psi[ip] / kDeg};
      for (std::size_t q = 0; q < 6; ++q) row.push_back(loads.hub[q * np + ip]);
      w.row(row);
    }
    std::vector<std::string> hc = {"harmonic"};
    for (const char* n : kHubNames) {
      hc.push_back(std::string(n) + "_cos");
      hc.push_back(std::string(n) + "_sin");
      hc.push_back(std::string(n) + "_amplitude");
    }
    CsvWriter hw(ctx.out_dir / "hub_harmonics.csv", hc);
    for (std::size_t h = 0; h < hh[0].cos.size(); ++h) {
      std::vector<double> row = {double(h)};
      for (std::size_t q = 0; q < 6; ++q) {
        row.push_back(hh[q].cos[h]);
        row.push_back(hh[q].sin[h]);
        row.push_back(hh[q].amplitude(h));
      }
      hw.row(row);
    }
  }
  double leak = 0.0, scale = 0.0;
  for (double v : loads.hub) scale = std::max(scale, std::abs(v));
  nlohmann::json mean = nlohmann::json::object(), vib = nlohmann::json::object();
  const std::size_t nb = std::size_t(rotor.blades);
  for (std::size_t q = 0; q < 6; ++q) {
    mean[kHubNames[q]] = hh[q].cos[0];
    if (nb < hh[q].cos.size()) vib[kHubNames[q]] = hh[q].amplitude(nb);
    for (std::size_t h = 1; h < hh[q].cos.size(); ++h)
      if (h % nb != 0) leak = std::max(leak, hh[q].amplitude(h));
  }
  s["hub_mean"] = mean;
  s["hub_vibratory_per_rev"] = rotor.blades;
  s["hub_vibratory"] = vib;
  s["hub_filter_leak"] = scale > 0 ? leak / scale : 0.0;
  s["root_loads_mean"] = root_mean;
  s["root_station_m"] = loads.stations[0];

  std::vector<double> tip(np);
  for (std::size_t ip = 0; ip < np; ++ip) tip[ip] = resp.values[(2 * np + ip) * nst + nst - 1];
  const structure::Harmonics th = structure::harmonics(tip.data(), np);
  const std::size_t keep = std::min<std::size_t>(5, th.cos.size());
  s["tip_flap_harmonics_m"] = {{"cos", std::vector<double>(th.cos.begin(), th.cos.begin() + long(keep))},
                               {"sin", std::vector<double>(th.sin.begin(), th.sin.begin() + long(keep))}};
  s["newton_iterations"] = resp.newton_iterations;
  s["frequencies_per_rev"] = modes.frequencies_per_rev;
  s["mode_labels"] = modes.labels;
  s["airload_frame"] = frame;
  s["force_summation"] = a.text("force_summation");
  for (const char* f : {"response.csv", "sectional_loads.csv", "root_loads.csv", "hub_loads.csv", "hub_harmonics.csv"})
    s["outputs"].push_back(f);

  // Plots (hub loads, root moments): python/rotorflow/plot.py, from the CSVs.
  return RunStatus::Converged;
}

}  // namespace

CaseKind blade_response_case_kind() {
  CaseKind k;
  k.name = "blade_response";
  k.doc = "periodic blade response (finite element in time), sectional loads by force summation and hub loads "
          "(thesis Sections 2.3.3-2.3.4)";
  k.blocks = {structure_block_spec(), blade_block_spec(), rotor_block_spec(), airloads_block()};
  k.run = run_blade_response;
  return k;
}

}  // namespace rotorflow
