// Case kind `rotor` (rotor_case.hpp): translate the validated blocks into a
// RotorDescription, the lifting-line aerodynamics, the trim problem, and run
// the CouplingStrategy plugin.
#include "rotorflow/rotor/rotor_case.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "rotorflow/core/output.hpp"
#include "rotorflow/liftingline/c81_table.hpp"
#include "rotorflow/liftingline/inflow.hpp"
#include "rotorflow/rotor/lifting_line_aerodynamics.hpp"
#include "rotorflow/rotor/trim.hpp"
#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/structure_case/blade_frequencies.hpp"
#include "rotorflow/structure_case/blade_tables.hpp"
#include "rotorflow/sdk/input_file.hpp"

namespace rotorflow {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
using rotor::TrimSpec;
using rotor::TrimType;

BlockSpec aerodynamics_block() {
  BlockSpec b;
  b.name = "aerodynamics";
  b.doc = "aerodynamic blade description (chord, twist, airfoil per station) and the section model";
  b.required = true;
  ParamSchema& s = b.schema;
  s.add_real("root_cutout", 0.0).range(0.0, 0.9).with_unit("r/R").with_doc("r/R where the lifting blade starts");
  s.add_real("chord_m").at_least(0.0, false).with_unit("m").with_doc("constant chord (or chord_r_R + chord_table_m)");
  s.add_real_list("chord_r_R", std::vector<double>{}).with_unit("r/R").with_doc("stations of the chord table");
  s.add_real_list("chord_table_m", std::vector<double>{}).with_unit("m").with_doc("chord at chord_r_R");
  s.add_real("chord_ref_m", 0.0).at_least(0.0).with_unit("m").with_doc("reference chord for sigma (0: mean of the table)");
  s.add_real_list("twist_r_R", std::vector<double>{}).with_unit("r/R").with_doc("stations of the built-in twist table");
  s.add_real_list("twist_deg", std::vector<double>{}).with_unit("deg").with_doc("built-in twist at twist_r_R (nose up)");
  s.add_choice("model", {"blade_element", "small_angle"}, std::string("blade_element"))
      .with_doc("blade_element: Eqs. 2.70-2.81 on the elastic blade with airfoil tables; small_angle: the classical "
                "linear theory (cl = a alpha, U_P/U_T small) of the closed-form validation");
  s.add_choice("alpha_point", {"three_quarter_chord", "quarter_chord"}, std::string("three_quarter_chord"))
      .with_doc("blade_element: where the angle of attack is evaluated (Eq. 2.78 at an offset from the feathering "
                "axis at the quarter chord; the 3/4 chord takes in pitch rate and the coning term)");
  s.add_real("lift_slope", 5.73).at_least(0.0, false).with_unit("1/rad").with_doc("small_angle / linear airfoil: a");
  s.add_real("cd0", 0.0).at_least(0.0).with_unit("-").with_doc("small_angle / linear airfoil: profile drag");
  s.add_string("airfoils", std::string("linear"))
      .with_doc("blade_element: space-separated C81 files (relative to the case file), one per section, or 'linear'");
  s.add_real_list("airfoil_r_R", std::vector<double>{0.0}).with_unit("r/R")
      .with_doc("r/R where each airfoil section starts (step-wise, no blending)");
  return b;
}

BlockSpec coupling_block() {
  BlockSpec b;
  b.name = "coupling";
  b.doc = "the CouplingStrategy plugin (lifting_line; later cfd_loose, cfd_delta)";
  b.plugin_kind = "coupling";
  b.default_plugin = "lifting_line";
  return b;
}

BlockSpec inflow_block() {
  BlockSpec b;
  b.name = "inflow";
  b.doc = "induced inflow model";
  ParamSchema& s = b.schema;
  // Extension point: pitt_peters (dynamic inflow states) and wake (the
  // WakeModel of the rotor-wake issue) add choices here and a branch in
  // LiftingLineAerodynamics::section().
  s.add_choice("model", {"uniform", "drees"}, std::string("uniform"))
      .with_doc("uniform momentum (Glauert) or Drees linear inflow; pitt_peters and wake are not available yet");
  s.add_real("lambda_i").range(-0.5, 0.5).with_unit("-")
      .with_doc("starting mean induced inflow ratio (default: momentum theory of the starting thrust)");
  return b;
}

BlockSpec trim_block() {
  BlockSpec b;
  b.name = "trim";
  b.doc = "trim (thesis Eqs. 2.62-2.69): wind-tunnel or propulsive";
  b.required = true;
  ParamSchema& s = b.schema;
  s.add_choice("type", {"wind_tunnel", "propulsive"}).make_required().with_doc("trim type");
  s.add_real("ct_sigma").range(0.0, 1.0).with_unit("-").with_doc("wind tunnel: thrust coefficient / solidity target");
  s.add_real("thrust_N").at_least(0.0, false).with_unit("N").with_doc("wind tunnel: thrust target (instead of ct_sigma)");
  s.add_choice("targets", {"flapping", "hub_moments"}, std::string("flapping"))
      .with_doc("wind tunnel: first-harmonic tip flapping or mean hub moments");
  s.add_real("beta1c_deg", 0.0).range(-20, 20).with_unit("deg").with_doc("wind tunnel: beta1c target");
  s.add_real("beta1s_deg", 0.0).range(-20, 20).with_unit("deg").with_doc("wind tunnel: beta1s target");
  s.add_real("mx_Nm", 0.0).with_unit("N m").with_doc("wind tunnel: mean hub roll moment target (x aft)");
  s.add_real("my_Nm", 0.0).with_unit("N m").with_doc("wind tunnel: mean hub pitch moment target (y starboard)");
  s.add_real("weight_N").at_least(0.0, false).with_unit("N").with_doc("propulsive: gross weight (or ct_sigma)");
  s.add_real("flat_plate_m2", 0.0).at_least(0.0).with_unit("m^2").with_doc("propulsive: fuselage equivalent flat-plate area");
  s.add_real("x_cg_m", 0.0).with_unit("m").with_doc("propulsive: c.g. aft of the hub along the shaft x axis");
  s.add_real("y_cg_m", 0.0).with_unit("m").with_doc("propulsive: c.g. to starboard of the hub");
  s.add_real("h_m", 0.0).with_unit("m").with_doc("propulsive: hub above the c.g. along the shaft");
  return b;
}

BlockSpec flight_block() {
  BlockSpec b;
  b.name = "flight";
  b.doc = "flight condition";
  b.required = true;
  ParamSchema& s = b.schema;
  s.add_real("mu").make_required().range(0.0, 0.6).with_unit("-").with_doc("advance ratio V / (Omega R)");
  s.add_real("alpha_s_deg", 0.0).range(-30, 30).with_unit("deg")
      .with_doc("shaft tilt, forward positive (given for wind-tunnel trim, start for propulsive)");
  s.add_real("phi_s_deg", 0.0).range(-30, 30).with_unit("deg").with_doc("lateral shaft tilt, advancing side down");
  s.add_real("density", 1.225).at_least(0.0, false).with_unit("kg/m^3").with_doc("air density");
  s.add_real("sound_speed", 340.3).at_least(0.0, false).with_unit("m/s").with_doc("speed of sound");
  return b;
}

BlockSpec output_block() {
  BlockSpec b;
  b.name = "output";
  b.doc = "azimuth resolution and airload stations";
  ParamSchema& s = b.schema;
  s.add_int("azimuths", 72).range(8, 3600).with_unit("-").with_doc("azimuths per revolution (a multiple of rotor.blades)");
  s.add_real_list("stations", std::vector<double>{0.675, 0.775, 0.865, 0.92, 0.965}).with_unit("r/R")
      .with_doc("r/R of airloads.csv");
  return b;
}

std::vector<std::string> split_words(const std::string& s) {
  std::vector<std::string> out;
  std::string w;
  for (char ch : s) {
    if (ch == ' ' || ch == '\t' || ch == ',') {
      if (!w.empty()) out.push_back(w), w.clear();
    } else {
      w += ch;
    }
  }
  if (!w.empty()) out.push_back(w);
  return out;
}

void check_increasing(const Case& c, const std::string& key, const std::vector<double>& v) {
  for (std::size_t i = 1; i < v.size(); ++i)
    if (!(v[i] > v[i - 1]))
      throw ConfigError(fmt::format("{}: {}: values must increase (entry {} = {} after {})", c.file, key, i + 1, v[i], v[i - 1]));
}

void validate_rotor(const Case& c) {
  const Params& a = c.params("aerodynamics");
  const bool table = !a.reals("chord_r_R").empty() || !a.reals("chord_table_m").empty();
  if (table == a.has("chord_m"))
    throw ConfigError(c.file + ": aerodynamics: give either chord_m or chord_r_R with chord_table_m (expected one of them)");
  if (table) {
    if (a.reals("chord_r_R").size() != a.reals("chord_table_m").size() || a.reals("chord_r_R").size() < 1)
      throw ConfigError(fmt::format("{}: aerodynamics.chord_table_m: {} values for {} stations in chord_r_R (expected equal counts)",
                                    c.file, a.reals("chord_table_m").size(), a.reals("chord_r_R").size()));
    check_increasing(c, "aerodynamics.chord_r_R", a.reals("chord_r_R"));
    for (double ch : a.reals("chord_table_m"))
      if (!(ch > 0)) throw ConfigError(fmt::format("{}: aerodynamics.chord_table_m: chord {} (expected > 0 m)", c.file, ch));
  }
  if (a.reals("twist_r_R").size() != a.reals("twist_deg").size())
    throw ConfigError(fmt::format("{}: aerodynamics.twist_deg: {} values for {} stations in twist_r_R (expected equal counts)",
                                  c.file, a.reals("twist_deg").size(), a.reals("twist_r_R").size()));
  check_increasing(c, "aerodynamics.twist_r_R", a.reals("twist_r_R"));
  check_increasing(c, "aerodynamics.airfoil_r_R", a.reals("airfoil_r_R"));
  for (const std::string key : {"twist_r_R", "chord_r_R", "airfoil_r_R"})
    for (double x : a.reals(key))
      if (x < 0 || x > 1.0 + 1e-12)
        throw ConfigError(fmt::format("{}: aerodynamics.{}: r/R = {} beyond the blade (expected 0 <= r/R <= 1)", c.file, key, x));
  if (a.text("model") == "blade_element" && a.text("airfoils") != "linear") {
    const std::size_t n = split_words(a.text("airfoils")).size();
    if (n != a.reals("airfoil_r_R").size())
      throw ConfigError(fmt::format("{}: aerodynamics.airfoils: {} files for {} sections in airfoil_r_R (expected equal counts)",
                                    c.file, n, a.reals("airfoil_r_R").size()));
    // `check` opens the tables too (issue 18): a missing one fails here, not after set-up.
    for (const std::string& id : split_words(a.text("airfoils"))) {
      if (id == "linear") continue;
      try {
        require_regular_file(c.resolve_path(id), "C81 airfoil table");
      } catch (const IoError& e) {
        throw ConfigError(fmt::format("{}: aerodynamics.airfoils: {}", c.file, e.what()));
      }
    }
  }
  const Params& t = c.params("trim");
  if (t.text("type") == "wind_tunnel" && t.has("ct_sigma") == t.has("thrust_N"))
    throw ConfigError(c.file + ": trim: wind_tunnel trim needs exactly one of ct_sigma and thrust_N");
  if (t.text("type") == "propulsive" && t.has("ct_sigma") == t.has("weight_N"))
    throw ConfigError(c.file + ": trim: propulsive trim needs exactly one of weight_N and ct_sigma (weight = C_T/sigma * sigma rho pi R^2 (Omega R)^2)");
}

RunStatus run_rotor(RunContext& ctx) {
  const Case& c = ctx.c;
  const RotorDescription rd = rotor_description_from_case(c);
  const Params& a = c.params("aerodynamics");
  const Params& fl = c.params("flight");
  const Params& tp = c.params("trim");
  const Params& inf = c.params("inflow");
  const Params& op = c.params("output");
  const std::size_t n_psi = std::size_t(op.integer("azimuths"));
  if (n_psi % std::size_t(rd.hub.blades) != 0)
    throw ConfigError(fmt::format("{}: output.azimuths = {} (expected a multiple of rotor.blades = {})", c.file, n_psi, rd.hub.blades));
  if (!(rd.hub.omega > 0)) throw ConfigError(c.file + ": rotor.omega_rad_s: 0 (expected > 0 for a rotor case)");
  const double R = rd.radius(), vt = rd.hub.omega * R, rho = fl.real("density");
  const double f_scale = rho * kPi * R * R * vt * vt, sigma = rd.solidity();

  rotor::AerodynamicSettings as;
  as.density = rho, as.sound_speed = fl.real("sound_speed"), as.mu = fl.real("mu");
  as.model = a.text("model") == "small_angle" ? rotor::SectionModel::small_angle : rotor::SectionModel::blade_element;
  as.lift_slope = a.real("lift_slope"), as.cd0 = a.real("cd0");
  as.alpha_point_aft = a.text("alpha_point") == "quarter_chord" ? 0.0 : 0.5;
  as.inflow = inf.text("model") == "drees" ? rotor::InflowModel::drees : rotor::InflowModel::uniform;
  
  as.output_r_R = op.reals("stations");
  const double tip_mach = vt / as.sound_speed;
  double slope = as.lift_slope;
  if (as.model == rotor::SectionModel::blade_element) {
    for (std::size_t k = 0; k < rd.aero.airfoil_id.size(); ++k) {
      const std::string& id = rd.aero.airfoil_id[k];
      if (id == "linear") {
        as.airfoils.push_back(liftingline::AirfoilModel::linear(0.0, as.lift_slope, as.cd0));
        continue;
      }
      auto t = std::make_shared<const liftingline::C81Table>(liftingline::read_c81(c.resolve_path(id)));
      // The advancing tip reaches M_tip (1 + mu): the table must cover it (section and Mach named).
      const double m_max = tip_mach * (1 + as.mu);
      if (t->cl.mach.empty() || t->cl.mach.back() < m_max - 1e-9)
        throw ConfigError(fmt::format("{}: aerodynamics.airfoils: {} (section {} from r/R = {}) covers Mach up to {}; "
                                      "the advancing tip reaches M = {:.3f} (expected a table to at least that Mach)",
                                      c.file, id, k + 1, rd.aero.airfoil_r_R[k],
                                      t->cl.mach.empty() ? 0.0 : t->cl.mach.back(), m_max));
      as.airfoils.push_back(liftingline::AirfoilModel::table(t));
    }
    slope = as.airfoils.front().lift_slope(0.5 * tip_mach);
  }

  TrimSpec ts;
  ts.type = tp.text("type") == "propulsive" ? TrimType::propulsive : TrimType::wind_tunnel;
  if (ts.type == TrimType::wind_tunnel)
    ts.ct_sigma = tp.has("ct_sigma") ? tp.real("ct_sigma") : tp.real("thrust_N") / f_scale / sigma;
  ts.moment_targets = tp.text("targets") == "hub_moments";
  ts.beta1c_deg = tp.real("beta1c_deg"), ts.beta1s_deg = tp.real("beta1s_deg");
  ts.mx_Nm = tp.real("mx_Nm"), ts.my_Nm = tp.real("my_Nm");
  ts.weight_N = tp.has("weight_N") ? tp.real("weight_N") : (tp.has("ct_sigma") ? tp.real("ct_sigma") * sigma * f_scale : 0.0);
  ts.flat_plate_m2 = tp.real("flat_plate_m2");
  ts.x_cg_m = tp.real("x_cg_m"), ts.y_cg_m = tp.real("y_cg_m"), ts.h_m = tp.real("h_m");
  rotor::FlightState fs{rho, fl.real("mu") * vt};

  // Rigid-blade, uniform-inflow start (Section 2.3.6): the classical
  // first-harmonic closed form with the blade's Lock number and a linear fit
  // of the twist; propulsive: the shaft tilt that balances the fuselage drag.
  Controls init;
  init.alpha_s_deg = fl.real("alpha_s_deg"), init.phi_s_deg = fl.real("phi_s_deg");
  double ct_target = ts.ct_sigma * sigma;
  if (ts.type == TrimType::propulsive) {
    const double drag = 0.5 * rho * fs.speed * fs.speed * ts.flat_plate_m2;
    init.alpha_s_deg = std::atan2(drag, ts.weight_N) / kDeg;
    ct_target = std::hypot(drag, ts.weight_N) / f_scale;
  }
  {
    const double e = rd.hub.articulated ? rd.hub.hinge_offset : 0.0;
    double ib = 0.0;
    for (std::size_t k = 0; k + 1 < rd.blade.r.size(); ++k) {
      const double lo = std::max(rd.blade.r[k], e) - e, hi = rd.blade.r[k + 1] - e;
      if (hi > lo) ib += rd.blade.mass[k] * (hi * hi * hi - lo * lo * lo) / 3.0;
    }
    rotor::RigidRotorInput ri;
    ri.lift_slope = slope, ri.solidity = sigma, ri.lock = rho * slope * rd.reference_chord() * std::pow(R, 4) / ib;
    const double mu_x = as.mu * std::cos(init.alpha_s_deg * kDeg);
    ri.mu = mu_x;
    ri.lambda = as.mu * std::sin(init.alpha_s_deg * kDeg) +
                liftingline::uniform_momentum_inflow(ct_target, mu_x, init.alpha_s_deg * kDeg);
    const double t1 = rd.aero.twist_rad(1.0), t0 = rd.aero.twist_rad(0.0);
    ri.theta_tw = t1 - t0;  // linear fit through the table's end values
    const rotor::RigidRotorControls g = rotor::rigid_rotor_trim(ri, ct_target / sigma, ts.beta1c_deg * kDeg, ts.beta1s_deg * kDeg);
    as.lambda_i = inf.has("lambda_i") ? inf.real("lambda_i") : ri.lambda - as.mu * std::sin(init.alpha_s_deg * kDeg);
    init.theta0_deg = (g.theta0 - t0) / kDeg, init.theta1c_deg = g.theta1c / kDeg, init.theta1s_deg = g.theta1s / kDeg;
    ctx.summary["initial_guess"] = {{"theta0_deg", init.theta0_deg}, {"theta1c_deg", init.theta1c_deg},
                                    {"theta1s_deg", init.theta1s_deg}, {"alpha_s_deg", init.alpha_s_deg},
                                    {"lock_number", ri.lock}};
  }

  auto aero = std::make_shared<rotor::LiftingLineAerodynamics>(rd, as);
  auto structure = c.create<StructuralModel>(ctx.registry, "structure");
  RotorSetup hub = rd.hub;
  hub.collective_deg = init.theta0_deg;
  structure->setup(rd.blade, hub);
  auto coupling = c.create<CouplingStrategy>(ctx.registry, "coupling");

  CouplingContext cc;
  cc.structure = structure.get();
  cc.aerodynamics = aero.get();
  cc.unknowns = rotor::trim_unknowns(ts);
  cc.residuals = rotor::trim_residuals(ts, rd, fs);
  cc.n_psi = n_psi;
  cc.progress = [&](const std::string& s) { ctx.progress.message(s); };
  const std::size_t nres = cc.unknowns.size();
  {
    std::vector<std::string> cols = {"iteration", "theta0_deg", "theta1c_deg", "theta1s_deg", "alpha_s_deg", "phi_s_deg"};
    for (std::size_t i = 0; i < nres; ++i) cols.push_back(fmt::format("F{}", i + 1));
    for (const char* k : {"trim_residual", "response_residual", "inflow_residual", "jacobian"}) cols.push_back(k);
    auto trim_csv = std::make_shared<CsvWriter>(ctx.out_dir / "trim.csv", cols);
    cc.on_iteration = [trim_csv](const TrimIteration& t) {
      std::vector<double> row = {double(t.iteration), t.controls.theta0_deg, t.controls.theta1c_deg,
                                 t.controls.theta1s_deg, t.controls.alpha_s_deg, t.controls.phi_s_deg};
      for (double f : t.residuals) row.push_back(f);
      row.push_back(t.trim_residual), row.push_back(t.response_residual), row.push_back(t.inflow_residual);
      row.push_back(t.jacobian ? 1.0 : 0.0);
      trim_csv->row(row);
      trim_csv->flush();
    };
    const CouplingResult res = coupling->run(cc, init);
    cc.on_iteration = nullptr;

    // Outputs at the best (converged) state: one more response there, so the
    // loads and airloads belong to the reported controls.
    ResponseInput in = aero->response_input(res.controls);
    in.n_psi = n_psi, in.linear_loads = true, in.warm_start = true;  // from the converged response
    const BladeResponse resp = structure->solve_response(in);
    const BladeLoads bl = structure->response_loads();
    const Airloads al = aero->airloads(res.controls, resp);
    const std::size_t ns = resp.stations.size(), np = resp.psi.size();
    {
      CsvWriter w(ctx.out_dir / "response.csv", {"psi_deg", "tip_flap_m", "tip_lag_m", "tip_torsion_deg"});
      for (std::size_t ip = 0; ip < np; ++ip)
        w.row({resp.psi[ip] / kDeg, resp.values[(2 * np + ip) * ns + ns - 1], resp.values[(1 * np + ip) * ns + ns - 1],
               resp.values[(3 * np + ip) * ns + ns - 1] / kDeg});
    }
    {
      CsvWriter w(ctx.out_dir / "hub_loads.csv", {"psi_deg", "Fx_N", "Fy_N", "Fz_N", "Mx_Nm", "My_Nm", "Mz_Nm"});
      for (std::size_t ip = 0; ip < bl.psi.size(); ++ip) {
        std::vector<double> row = {bl.psi[ip] / kDeg};
        for (std::size_t q = 0; q < 6; ++q) row.push_back(bl.hub[q * bl.psi.size() + ip]);
        w.row(row);
      }
    }
    {
      CsvWriter w(ctx.out_dir / "airloads.csv", {"r_R", "psi_deg", "M2cn", "M2cm", "M2cc"});
      for (std::size_t ir = 0; ir < al.r_R.size(); ++ir)
        for (std::size_t ip = 0; ip < al.psi_deg.size(); ++ip) {
          const std::size_t j = ip * al.r_R.size() + ir;
          w.row({al.r_R[ir], al.psi_deg[ip], al.m2cn[j], al.m2cm[j], al.m2cc[j]});
        }
    }
    // Trim convergence and tip response plots: python/rotorflow/plot.py, from trim.csv and response.csv.
    nlohmann::json& s = ctx.summary;
    const std::vector<double> beta = rotor::tip_flapping(resp, R, rd.hub.articulated ? rd.hub.hinge_offset : 0.0);
    s["ct"] = res.hub.fz / f_scale;
    s["ct_sigma"] = res.hub.fz / f_scale / sigma;
    s["cq"] = -res.hub.mz / (f_scale * R);
    s["power_kw"] = -res.hub.mz * rd.hub.omega / 1000.0;
    s["theta0_deg"] = res.controls.theta0_deg, s["theta1c_deg"] = res.controls.theta1c_deg;
    s["theta1s_deg"] = res.controls.theta1s_deg, s["alpha_s_deg"] = res.controls.alpha_s_deg;
    s["phi_s_deg"] = res.controls.phi_s_deg;
    s["beta0_deg"] = beta[0] / kDeg, s["beta1c_deg"] = beta[1] / kDeg, s["beta1s_deg"] = beta[2] / kDeg;
    s["trim_residual"] = res.trim_residual, s["response_residual"] = res.response_residual;
    s["coupling_iterations"] = res.iterations;
    s["iterations"] = res.iterations;
    s["trim_status"] = res.status;
    s["lambda_i"] = aero->lambda_i();
    s["lambda"] = aero->lambda_total(res.controls);
    s["solidity"] = sigma;
    s["hub_mean"] = {{"Fx_N", res.hub.fx}, {"Fy_N", res.hub.fy}, {"Fz_N", res.hub.fz},
                     {"Mx_Nm", res.hub.mx}, {"My_Nm", res.hub.my}, {"Mz_Nm", res.hub.mz}};
    // The same by integration of the airloads alone (no inertial loads), for comparison.
    const RotorHubLoads ah = aero->aerodynamic_hub_loads(res.controls, resp);
    s["aero_hub_mean"] = {{"Fx_N", ah.fx}, {"Fy_N", ah.fy}, {"Fz_N", ah.fz},
                          {"Mx_Nm", ah.mx}, {"My_Nm", ah.my}, {"Mz_Nm", ah.mz}};
    // Column meanings and units: summary.json → columns (core/framework csv_columns.cpp).
    for (const char* f : {"trim.csv", "response.csv", "hub_loads.csv", "airloads.csv"}) s["outputs"].push_back(f);
    ctx.progress.message(fmt::format("trim {}: theta0 {:.4f}, theta1c {:.4f}, theta1s {:.4f}, alpha_s {:.4f}, phi_s {:.4f} deg; "
                                     "C_T/sigma {:.5f}; trim residual {:.2e}, response residual {:.2e}, {} iterations",
                                     res.status, res.controls.theta0_deg, res.controls.theta1c_deg, res.controls.theta1s_deg,
                                     res.controls.alpha_s_deg, res.controls.phi_s_deg, res.hub.fz / f_scale / sigma,
                                     res.trim_residual, res.response_residual, res.iterations));
    if (res.status == "converged") return RunStatus::Converged;
    // A trim that was not reached is a failed run (exit 1): trim.csv holds the
    // residual history, the outputs hold the best state.
    return res.status == "diverged" ? RunStatus::Diverged : RunStatus::Failed;
  }
}

}  // namespace

RotorDescription rotor_description_from_case(const Case& c) {
  const Params& bp = c.params("blade");
  if (bp.text("type") == "tables") {
    // The tables are held constant beyond their ends by the reader: a rotor
    // radius beyond the tabulated blade is bad input here, not an extrapolation.
    const std::filesystem::path mass = c.resolve_path(bp.text("folder")) / "mass.dat";
    const SpanTable t = read_span_table(mass, 1e-3, 1.0, "kg/m");
    if (!t.x.empty() && bp.real("radius") > t.x.back() + 1e-3)
      throw ConfigError(fmt::format("{}: blade.radius = {:.6g} m is beyond the blade tables ({} ends at {:.6g} m; expected "
                                    "radius <= {:.6g} m)", c.file, bp.real("radius"), mass.string(), t.x.back(), t.x.back()));
  }
  RotorDescription rd;
  rd.blade = blade_from_case(c);
  rd.hub = rotor_from_case(c, rd.blade);
  const Params& a = c.params("aerodynamics");
  rd.aero.root_cutout_R = a.real("root_cutout");
  if (a.has("chord_m")) {
    rd.aero.chord_r_R = {0.0};
    rd.aero.chord_m = {a.real("chord_m")};
  } else {
    rd.aero.chord_r_R = a.reals("chord_r_R");
    rd.aero.chord_m = a.reals("chord_table_m");
  }
  rd.aero.chord_ref_m = a.real("chord_ref_m");
  rd.aero.twist_r_R = a.reals("twist_r_R");
  rd.aero.twist_deg = a.reals("twist_deg");
  rd.aero.airfoil_r_R = a.reals("airfoil_r_R");
  if (a.text("airfoils") == "linear")
    rd.aero.airfoil_id.assign(rd.aero.airfoil_r_R.size(), "linear");
  else
    rd.aero.airfoil_id = split_words(a.text("airfoils"));
  return rd;
}

CaseKind rotor_case_kind() {
  CaseKind k;
  k.name = "rotor";
  k.doc = "trimmed rotor: elastic blade (StructuralModel), CouplingStrategy, lifting-line aerodynamics, wind-tunnel "
          "or propulsive trim (thesis Sections 2.3-2.4, 3.4)";
  k.blocks = {structure_block_spec(), blade_block_spec(), rotor_block_spec(), aerodynamics_block(), coupling_block(),
              inflow_block(), trim_block(), flight_block(), output_block()};
  k.run = run_rotor;
  k.validate = validate_rotor;
  return k;
}

void register_rotor_case_kinds(CaseKindTable& table) { table.add(rotor_case_kind()); }

}  // namespace rotorflow
