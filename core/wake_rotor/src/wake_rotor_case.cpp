#include "rotorflow/wake_rotor/wake_rotor_case.hpp"

#include <cmath>

#include <boost/property_tree/ptree.hpp>
#include <fmt/format.h>

#include "rotorflow/core/output.hpp"
#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/sdk/strings.hpp"
#include "rotorflow/wake_rotor/wake_coupling.hpp"
#include "rotorflow/wake_rotor/wake_plugins.hpp"

namespace rotorflow {

namespace {

using namespace liftingline;
constexpr double kPi = wake::kPi;
constexpr double kDeg = kPi / 180.0;

BlockSpec rotor_block() {
  BlockSpec b;
  b.name = "rotor";
  b.doc = "rigid rotor in hover";
  b.required = true;
  auto& s = b.schema;
  s.add_int("blades", 2).range(1, 12).with_unit("-").with_doc("number of blades");
  s.add_real("radius_m", 1.0).at_least(0.0, false).with_unit("m").with_doc("rotor radius R (dimensional outputs)");
  s.add_real("chord", 0.1).range(0.0, 0.5, false).with_unit("R").with_doc("blade chord c/R");
  s.add_real("root_cutout", 0.2).range(0.0, 0.9, true, false).with_unit("R").with_doc("start of the lifting blade r/R");
  s.add_real("twist_deg", 0.0).range(-40.0, 40.0).with_unit("deg").with_doc("linear twist per unit r/R");
  s.add_real("twist_ref", 0.75).range(0.0, 1.0).with_unit("R").with_doc("r/R where the built-in twist is zero");
  s.add_real("tip_mach", 0.5).range(0.0, 1.0, false, false).with_unit("-").with_doc("Omega R / a");
  s.add_real("rpm", 1000.0).at_least(0.0, false).with_unit("1/min").with_doc("rotor speed (Omega R^2 for the viscous core growth and outputs)");
  s.add_real("kinematic_viscosity", 1.5e-5).at_least(0.0).with_unit("m^2/s").with_doc("air kinematic viscosity");
  return b;
}

BlockSpec airfoil_block() {
  BlockSpec b;
  b.name = "airfoil";
  b.doc = "linear section model (Eq. 2.82)";
  auto& s = b.schema;
  s.add_real("lift_slope", 2 * kPi).at_least(0.0, false).with_unit("1/rad").with_doc("c1");
  s.add_real("cl0", 0.0).with_unit("-").with_doc("c0");
  s.add_real("cd0", 0.0).at_least(0.0).with_unit("-").with_doc("d0");
  s.add_real("cd2", 0.0).with_unit("1/rad^2").with_doc("d2 (times alpha^2)");
  return b;
}

BlockSpec controls_block() {
  BlockSpec b;
  b.name = "controls";
  b.doc = "collective pitch (hover)";
  b.required = true;
  b.schema.add_real("collective_deg", 8.0).range(-20.0, 30.0).with_unit("deg").with_doc("theta0");
  return b;
}

BlockSpec aero_block() {
  BlockSpec b;
  b.name = "aerodynamics";
  b.doc = "lifting-line options";
  auto& s = b.schema;
  s.add_int("stations", 40).range(2, 400).with_unit("-").with_doc("radial strips");
  s.add_real("azimuth_step_deg", 10.0).range(0.1, 90.0).with_unit("deg").with_doc("lifting-line azimuth step (a divisor of 360)");
  s.add_choice("spacing", {"uniform", "tip_cosine"}, std::string("tip_cosine")).with_doc("strip widths");
  s.add_choice("near_wake", {"none", "weissinger_l"}, std::string("weissinger_l"))
      .with_doc("trailed near wake of the lifting line; with weissinger_l the wake's first near_wake_deg of the blade's own filaments are left out (Section 2.4.6)");
  s.add_real("near_wake_deg", 30.0).range(1.0, 360.0).with_unit("deg").with_doc("extent of the near wake");
  s.add_int("near_wake_segments", 6).range(1, 360).with_unit("-").with_doc("segments per near-wake trailer");
  return b;
}

BlockSpec coupling_block() {
  BlockSpec b;
  b.name = "coupling";
  b.doc = "lifting line <-> wake iterations (Section 2.4.6)";
  auto& s = b.schema;
  s.add_int("max_iterations", 8).range(1, 100).with_unit("-").with_doc("circulation updates at most");
  s.add_real("tolerance", 1e-3).at_least(0.0, false).with_unit("-").with_doc("on |dCT| / CT between updates");
  s.add_real("relaxation", 1.0).range(0.0, 1.0, false, true).with_unit("-").with_doc("of the circulation handed to the wake");
  return b;
}

BlockSpec reference_block() {
  BlockSpec b;
  b.name = "reference";
  b.doc = "measured data to compare with (optional)";
  auto& s = b.schema;
  s.add_string("tip_vortex_csv", std::string("")).with_unit("file").with_doc("theta_deg,CT,quantity,wake_age_deg,value (relative to the case file)");
  s.add_real("ct_measured", 0.0).at_least(0.0).with_unit("-").with_doc("measured CT (0: none)");
  return b;
}

BlockSpec output_block() {
  BlockSpec b;
  b.name = "output";
  b.doc = "outputs";
  b.schema.add_bool("vtk", true).with_doc("also write wake.vtk (legacy VTK polylines for ParaView)");
  return b;
}

RunStatus run_wake_rotor(RunContext& ctx) {
  const Case& c = ctx.c;
  const Params& rp = c.params("rotor");
  RotorDefinition rd;
  rd.blades = static_cast<int>(rp.integer("blades"));
  rd.chord = rp.real("chord");
  rd.root_cutout = rp.real("root_cutout");
  rd.twist = rp.real("twist_deg") * kDeg;
  rd.twist_ref = rp.real("twist_ref");
  rd.tip_mach = rp.real("tip_mach");
  const double radius = rp.real("radius_m"), omega = rp.real("rpm") * 2 * kPi / 60.0;
  const double gamma_scale = omega * radius * radius;  // Omega R^2
  const double nu = rp.real("kinematic_viscosity") / gamma_scale;

  const Params& ap = c.params("airfoil");
  const AirfoilModel airfoil = AirfoilModel::linear(ap.real("cl0"), ap.real("lift_slope"), ap.real("cd0"), 0.0, ap.real("cd2"));
  const Params& xp = c.params("aerodynamics");
  RotorOptions o;
  o.stations = static_cast<int>(xp.integer("stations"));
  o.azimuth_step_deg = xp.real("azimuth_step_deg");
  o.spacing = xp.text("spacing") == "tip_cosine" ? StationSpacing::TipCosine : StationSpacing::Uniform;
  o.weissinger = xp.text("near_wake") == "weissinger_l";
  o.near_wake_deg = xp.real("near_wake_deg");
  o.near_wake_segments = static_cast<int>(xp.integer("near_wake_segments"));
  RotorOperatingState op;
  op.theta0 = c.params("controls").real("collective_deg") * kDeg;

  // The plugins (already checked by validate_wake_plugins at load time).
  const std::string model_name = c.block("wake").plugin;
  const std::shared_ptr<WakeModel> model = wake_rotor::make_wake_model(c, ctx.registry);
  const std::string inducer_name = model->inducer_name();
  auto inducer = wake_rotor::make_inducer(c, ctx.registry, inducer_name);

  const Params& cp = c.params("coupling");
  wake_rotor::CouplingOptions co;
  co.max_iterations = static_cast<int>(cp.integer("max_iterations"));
  co.tolerance = cp.real("tolerance");
  co.relaxation = cp.real("relaxation");
  const auto res = wake_rotor::couple_lifting_line_wake(rd, airfoil, o, op, nu, *model, *inducer, co,
                                                        [&](const std::string& m) { ctx.progress.message(m); });

  // Outputs, also when the wake did not converge (the last geometry).
  const WakeGeometry& g = res.wake.geometry;
  wake_rotor::write_wake_csv(ctx.out_dir / "wake.csv", g, 0, radius, gamma_scale);
  if (c.params("output").flag("vtk")) wake_rotor::write_wake_vtk(ctx.out_dir / "wake.vtk", g, 0, radius, gamma_scale);
  {
    CsvWriter h(ctx.out_dir / "wake_history.csv", {"coupling_iteration", "iteration", "rms_change_R"});
    for (std::size_t c = 0; c < res.wake_rms_histories.size(); ++c)
      for (std::size_t i = 0; i < res.wake_rms_histories[c].size(); ++i)
        h.row({double(c + 1), double(i + 1), res.wake_rms_histories[c][i]});
  }
  {
    CsvWriter h(ctx.out_dir / "coupling.csv", {"iteration", "ct", "wake_iterations", "wake_rms_change_R", "wake_converged"});
    for (std::size_t i = 0; i < res.history.size(); ++i)
      h.row({double(i + 1), res.history[i].ct, double(res.history[i].wake_iterations), res.history[i].wake_rms,
             res.history[i].wake_converged ? 1.0 : 0.0});
  }
  const wake_rotor::TipVortexTrajectory tv = wake_rotor::tip_vortex_trajectory(g);
  {
    CsvWriter t(ctx.out_dir / "tip_vortex.csv", {"age_deg", "r_R", "z_R_below"});
    for (std::size_t j = 0; j < tv.age_deg.size(); ++j) t.row({tv.age_deg[j], tv.r[j], tv.z_below[j]});
  }
  const RotorAirloads& a = res.airloads;
  {
    CsvWriter csv(ctx.out_dir / "airloads.csv", {"r_R", "psi_deg", "M2cn", "M2cm", "M2cc", "gamma", "inflow"});
    for (int k = 0; k < a.n_psi; ++k)
      for (int i = 0; i < a.n_r; ++i) {
        const std::size_t j = static_cast<std::size_t>(k) * a.n_r + i;
        csv.row({a.r[i], a.psi[k] / kDeg, a.m2cn[j], a.m2cm[j], a.m2cc[j], a.gamma[j], a.inflow[j]});
      }
  }

  auto& s = ctx.summary;
  s["ct"] = a.ct;
  s["cq"] = a.cq;
  s["ct_sigma"] = a.ct / rd.solidity();
  s["figure_of_merit"] = a.cq > 0 ? std::pow(a.ct, 1.5) / std::sqrt(2.0) / a.cq : 0.0;
  s["theta0_deg"] = c.params("controls").real("collective_deg");
  s["coupling_iterations"] = static_cast<int>(res.history.size());
  s["iterations"] = res.wake.iterations;
  s["wake_iterations"] = res.wake.iterations;
  s["wake_converged"] = res.wake.converged;
  s["wake_rms_history"] = res.wake.rms_history;  // of the last wake solve
  s["wake_rms_histories"] = res.wake_rms_histories;  // of every wake solve
  {
    long long total = 0;
    for (const auto& h : res.wake_rms_histories) total += static_cast<long long>(h.size());
    s["wake_iterations_total"] = total;
  }
  s["wake_tolerance"] = res.wake.tolerance;
  s["wake_message"] = res.wake.message;
  s["wake_model"] = model_name;
  s["wake_inducer"] = inducer_name;
  s["wake_segments_per_azimuth"] = static_cast<long long>(g.blades) * g.filaments * g.n_age;
  // Column meanings and units: summary.json → columns (core/framework csv_columns.cpp).

  const Params& ref = c.params("reference");
  if (!ref.text("tip_vortex_csv").empty()) {
    const auto cmp = wake_rotor::compare_tip_vortex(tv, c.resolve_path(ref.text("tip_vortex_csv")),
                                                    c.params("controls").real("collective_deg"));
    CsvWriter t(ctx.out_dir / "tip_vortex_vs_data.csv", {"quantity", "age_deg", "measured", "computed", "error"});
    for (const auto& r : cmp.rows)
      t.row({r.quantity == "r_over_R" ? 0.0 : 1.0, r.age_deg, r.measured, r.computed, r.computed - r.measured});
    s["tip_r_max_abs_error"] = cmp.r_max_abs;
    s["tip_r_rms_error"] = cmp.r_rms;
    s["tip_z_max_abs_error"] = cmp.z_max_abs;
    s["tip_z_rms_error"] = cmp.z_rms;
    s["tip_points_compared"] = cmp.r_points + cmp.z_points;
  }
  if (ref.real("ct_measured") > 0) {
    s["ct_measured"] = ref.real("ct_measured");
    s["ct_error_percent"] = 100.0 * (a.ct - ref.real("ct_measured")) / ref.real("ct_measured");
  }
  ctx.progress.message(fmt::format("wake_rotor: CT = {:.6f}, {}", a.ct, res.wake.message));
  if (res.wake_failed) {
    s["failure"] = "the wake relaxation did not converge: " + res.wake.message;
    return RunStatus::Failed;
  }
  return res.converged ? RunStatus::Converged : RunStatus::MaxIterations;
}

}  // namespace

CaseKind make_wake_rotor_case_kind() {
  CaseKind k;
  k.name = "wake_rotor";
  k.doc = "hovering rigid rotor: lifting line (Weissinger-L near wake) coupled with a WakeModel plugin (free or prescribed wake) on a WakeInducer (thesis 2.2.5, 2.4.6)";
  k.blocks = {rotor_block(), airfoil_block(), controls_block(), aero_block(), wake_rotor::wake_block("free_wake"),
              coupling_block(), reference_block(), output_block()};
  k.run = run_wake_rotor;
  k.validate_plugins = wake_rotor::validate_wake_plugins;
  return k;
}

void register_wake_rotor_case_kinds(CaseKindTable& table) { table.add(make_wake_rotor_case_kind()); }

}  // namespace rotorflow
