// Case kind `rotor_lifting_line`: rigid blades with prescribed controls (and
// optionally prescribed rigid flapping), extended lifting line (thesis 2.4)
// -> summary ct, cq, ct_sigma, ...; airloads.csv over azimuth and radius.
#include <numbers>

#include <fmt/format.h>

#include "rotorflow/core/output.hpp"
#include "rotorflow/liftingline/case_kinds.hpp"
#include "rotorflow/liftingline/rotor_airloads.hpp"
#include "rotorflow/sdk/errors.hpp"

namespace rotorflow {
namespace {

using namespace liftingline;
constexpr double kDeg = std::numbers::pi / 180.0;

BlockSpec rotor_block() {
  BlockSpec b;
  b.name = "rotor";
  b.doc = "rigid rotor, lengths / R";
  b.required = true;
  auto& s = b.schema;
  s.add_int("blades", 4).range(1, 12).with_unit("-").with_doc("number of blades");
  s.add_real("chord", 0.06).range(0.0, 0.5, false).with_unit("R").with_doc("blade chord c/R");
  s.add_real("root_cutout", 0.2).range(0.0, 0.9, true, false).with_unit("R").with_doc("start of the lifting blade r/R");
  s.add_real("twist_deg", 0.0).range(-40.0, 40.0).with_unit("deg").with_doc("linear twist per unit r/R");
  s.add_real("twist_ref", 0.0).range(0.0, 1.0).with_unit("R").with_doc("r/R where the built-in twist is zero");
  s.add_bool("ideal_twist", false).with_doc("theta = theta0 / r (theta0 is the tip pitch), instead of linear twist");
  s.add_real("tip_mach", 0.6).range(0.0, 1.0, false, false).with_unit("-").with_doc("Omega R / a");
  s.add_real("precone_deg", 0.0).range(-10.0, 10.0).with_unit("deg").with_doc("precone angle");
  return b;
}

BlockSpec airfoil_block() {
  BlockSpec b;
  b.name = "airfoil";
  b.doc = "section coefficients: linear (Eq. 2.82) or a C81 table";
  b.discriminator = "model";
  b.schema.add_choice("model", {"linear", "c81"}, std::string("linear")).with_doc("coefficient model");
  ParamSchema lin;
  lin.add_real("lift_slope", 2 * std::numbers::pi).at_least(0.0, false).with_unit("1/rad").with_doc("c1 of Eq. 2.82");
  lin.add_real("cl0", 0.0).with_unit("-").with_doc("c0");
  lin.add_real("cd0", 0.0).at_least(0.0).with_unit("-").with_doc("d0");
  lin.add_real("cd1", 0.0).with_unit("1/rad").with_doc("d1 (times |alpha|)");
  lin.add_real("cd2", 0.0).with_unit("1/rad^2").with_doc("d2 (times alpha^2)");
  lin.add_real("cm0", 0.0).with_unit("-").with_doc("f0");
  lin.add_real("cm1", 0.0).with_unit("1/rad").with_doc("f1");
  b.variants["linear"] = lin;
  ParamSchema c81;
  c81.add_string("file").make_required().with_unit("file").with_doc("C81 table, relative to the case file");
  b.variants["c81"] = c81;
  return b;
}

BlockSpec controls_block() {
  BlockSpec b;
  b.name = "controls";
  b.doc = "prescribed controls theta = theta0 + theta1c cos psi + theta1s sin psi, rigid flapping likewise";
  b.required = true;
  for (const char* k : {"theta0_deg", "theta1c_deg", "theta1s_deg", "beta0_deg", "beta1c_deg", "beta1s_deg"})
    b.schema.add_real(k, 0.0).range(-40.0, 40.0).with_unit("deg").with_doc(k[0] == 't' ? "pitch control" : "prescribed rigid flapping");
  return b;
}

BlockSpec flight_block() {
  BlockSpec b;
  b.name = "flight";
  b.doc = "operating condition";
  b.schema.add_real("mu", 0.0).range(0.0, 1.0).with_unit("-").with_doc("advance ratio V cos(alpha_s) / (Omega R)");
  b.schema.add_real("alpha_s_deg", 0.0).range(-30.0, 30.0).with_unit("deg").with_doc("shaft tilt, forward positive");
  return b;
}

BlockSpec inflow_block() {
  BlockSpec b;
  b.name = "inflow";
  b.doc = "induced inflow model";
  b.schema.add_choice("model", {"uniform", "drees", "external"}, std::string("uniform"))
      .with_doc("uniform momentum (hover / Glauert), Drees linear, or an external table");
  b.schema.add_string("file", std::string("")).with_unit("file").with_doc("external: CSV r_R,psi_deg,lambda_i (without the first 30 deg of the own tip vortex)");
  b.schema.add_real("relaxation", 0.5).range(0.0, 1.0, false, true).with_unit("-").with_doc("under-relaxation of lambda_i");
  b.schema.add_int("max_iterations", 200).at_least(1).with_unit("-").with_doc("inflow iterations");
  b.schema.add_real("tolerance", 1e-9).at_least(0.0, false).with_unit("-").with_doc("on lambda_i");
  return b;
}

BlockSpec aero_block() {
  BlockSpec b;
  b.name = "aerodynamics";
  b.doc = "lifting-line options";
  auto& s = b.schema;
  s.add_int("stations", 40).range(2, 400).with_unit("-").with_doc("radial strips");
  s.add_real("azimuth_step_deg", 5.0).range(0.1, 90.0).with_unit("deg").with_doc("azimuth step (a divisor of 360)");
  s.add_choice("spacing", {"uniform", "tip_cosine"}, std::string("uniform")).with_doc("strip widths");
  s.add_choice("near_wake", {"none", "weissinger_l"}, std::string("none")).with_doc("trailed near wake (thesis 2.4.3)");
  s.add_choice("coupling", {"induced_angle", "flat_plate_equivalent"}, std::string("induced_angle"))
      .with_doc("airfoil-table coupling of Section 2.4.6 (second / first method)");
  s.add_real("near_wake_deg", 30.0).range(1.0, 360.0).with_unit("deg").with_doc("extent of the trailed near wake");
  s.add_int("near_wake_segments", 6).range(1, 360).with_unit("-").with_doc("straight segments per trailer behind the trailing edge");
  s.add_bool("compressibility", false).with_doc("hover Prandtl-Glauert radial transformation of the near wake (Eq. 2.97)");
  s.add_choice("unsteady", {"none", "leishman_beddoes"}, std::string("none")).with_doc("attached-flow indicial model");
  s.add_choice("indicial_set", {"leishman_two_term", "jones_wagner", "sitaraman_five_term"}, std::string("leishman_two_term"))
      .with_doc("indicial coefficients (thesis Eq. 2.89, Tables 4.1-4.3)");
  return b;
}

RunStatus run_rotor(RunContext& ctx) {
  const Case& c = ctx.c;
  const Params& rp = c.params("rotor");
  RotorDefinition rd;
  rd.blades = static_cast<int>(rp.integer("blades"));
  rd.chord = rp.real("chord");
  rd.root_cutout = rp.real("root_cutout");
  rd.twist = rp.real("twist_deg") * kDeg;
  rd.twist_ref = rp.real("twist_ref");
  rd.ideal_twist = rp.flag("ideal_twist");
  rd.tip_mach = rp.real("tip_mach");
  rd.precone = rp.real("precone_deg") * kDeg;

  const Params& ap = c.params("airfoil");
  AirfoilModel airfoil;
  if (ap.text("model") == "c81") {
    airfoil = AirfoilModel::table(std::make_shared<C81Table>(read_c81(c.resolve_path(ap.text("file")))));
  } else {
    airfoil = AirfoilModel::linear(ap.real("cl0"), ap.real("lift_slope"), ap.real("cd0"), ap.real("cd1"),
                                   ap.real("cd2"), ap.real("cm0"), ap.real("cm1"));
  }

  const Params& ip = c.params("inflow");
  const Params& xp = c.params("aerodynamics");
  RotorOptions o;
  o.stations = static_cast<int>(xp.integer("stations"));
  o.azimuth_step_deg = xp.real("azimuth_step_deg");
  o.spacing = xp.text("spacing") == "tip_cosine" ? StationSpacing::TipCosine : StationSpacing::Uniform;
  o.weissinger = xp.text("near_wake") == "weissinger_l";
  o.coupling = xp.text("coupling") == "flat_plate_equivalent" ? WeissingerCoupling::FlatPlateEquivalent
                                                               : WeissingerCoupling::InducedAngle;
  o.near_wake_deg = xp.real("near_wake_deg");
  o.near_wake_segments = static_cast<int>(xp.integer("near_wake_segments"));
  o.compressibility = xp.flag("compressibility");
  o.unsteady = xp.text("unsteady") == "leishman_beddoes";
  o.indicial_set = xp.text("indicial_set");
  const std::string im = ip.text("model");
  o.inflow = im == "drees" ? InflowKind::Drees : im == "external" ? InflowKind::External : InflowKind::Uniform;
  if (o.inflow == InflowKind::External) {
    if (ip.text("file").empty())
      throw ConfigError(fmt::format("{}: inflow.file: missing; inflow model external needs a CSV r_R,psi_deg,lambda_i", c.file));
    o.external = std::make_shared<ExternalInflow>(ExternalInflow::read_csv(c.resolve_path(ip.text("file"))));
  }
  o.inflow_relaxation = ip.real("relaxation");
  o.max_iterations = static_cast<int>(ip.integer("max_iterations"));
  o.tolerance = ip.real("tolerance");

  const Params& cp = c.params("controls");
  const Params& fp = c.params("flight");
  RotorOperatingState op;
  op.mu = fp.real("mu");
  op.alpha_s = fp.real("alpha_s_deg") * kDeg;
  op.theta0 = cp.real("theta0_deg") * kDeg, op.theta1c = cp.real("theta1c_deg") * kDeg, op.theta1s = cp.real("theta1s_deg") * kDeg;
  op.beta0 = cp.real("beta0_deg") * kDeg, op.beta1c = cp.real("beta1c_deg") * kDeg, op.beta1s = cp.real("beta1s_deg") * kDeg;

  const RotorLiftingLine rll(rd, airfoil, o);
  const RotorAirloads a = rll.solve(op);

  CsvWriter csv(ctx.out_dir / "airloads.csv", {"r_R", "psi_deg", "M2cn", "M2cm", "M2cc", "alpha_eff_deg", "inflow"});
  for (int k = 0; k < a.n_psi; ++k)
    for (int i = 0; i < a.n_r; ++i) {
      const std::size_t j = static_cast<std::size_t>(k) * a.n_r + i;
      csv.row({a.r[i], a.psi[k] / kDeg, a.m2cn[j], a.m2cm[j], a.m2cc[j], a.alpha_eff[j] / kDeg, a.inflow[j]});
    }
  csv.flush();

  auto& s = ctx.summary;
  s["ct"] = a.ct;
  s["cq"] = a.cq;
  s["cp"] = a.cq;
  s["ct_sigma"] = a.ct / rd.solidity();
  s["cmx"] = a.cmx;
  s["cmy"] = a.cmy;
  s["ch"] = a.ch;
  s["cy"] = a.cy;
  s["solidity"] = rd.solidity();
  s["lambda_i"] = a.lambda_i;
  s["theta0_deg"] = cp.real("theta0_deg");
  s["theta1c_deg"] = cp.real("theta1c_deg");
  s["theta1s_deg"] = cp.real("theta1s_deg");
  s["alpha_s_deg"] = fp.real("alpha_s_deg");
  s["iterations"] = a.iterations;
  s["coupling_iterations"] = a.iterations;
  s["reversed_flow_points"] = a.reversed_points;
  s["clamped_table_lookups"] = a.clamped_lookups;
  ctx.progress.message(fmt::format("rotor: CT = {:.6f}, CT/sigma = {:.5f}, CQ = {:.7f}, {} inflow iterations", a.ct,
                                   a.ct / rd.solidity(), a.cq, a.iterations));
  return a.converged ? RunStatus::Converged : RunStatus::MaxIterations;
}

}  // namespace

CaseKind make_rotor_lifting_line_case_kind() {
  CaseKind k;
  k.name = "rotor_lifting_line";
  k.doc = "rigid rotor, prescribed controls, extended lifting line (thesis 2.4): ct, cq, ct_sigma, airloads.csv";
  k.blocks = {rotor_block(), airfoil_block(), controls_block(), flight_block(), inflow_block(), aero_block()};
  k.run = run_rotor;
  return k;
}

}  // namespace rotorflow
