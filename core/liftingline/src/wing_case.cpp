// Case kind `wing`: Weissinger-L on a fixed wing (issue 7, item 7).
//   case { kind wing }
//   geometry { type wing; planform elliptic|rectangular; aspect_ratio; sweep_deg; taper }
//   aerodynamics { model weissinger_l; panels; spacing cosine|uniform }
//   flow { alpha_deg; mach }
// -> summary.json: cl, cdi, cl_alpha_per_rad (and cd = cdi, cm, span_efficiency);
//    sections.csv: the spanwise loading.
#include <fmt/format.h>

#include "rotorflow/core/output.hpp"
#include "rotorflow/liftingline/case_kinds.hpp"
#include "rotorflow/liftingline/wing_solver.hpp"
#include "rotorflow/sdk/errors.hpp"

namespace rotorflow {
namespace {

using namespace liftingline;

BlockSpec wing_geometry_block() {
  BlockSpec b;
  b.name = "geometry";
  b.doc = "wing planform (mean geometric chord = 1, span = aspect ratio)";
  b.required = true;
  b.discriminator = "type";
  b.schema.add_choice("type", {"wing"}).make_required().with_doc("geometry type");
  ParamSchema wing;
  wing.add_choice("planform", {"elliptic", "rectangular"}).make_required()
      .with_doc("elliptic chord distribution, or straight-tapered (rectangular when taper = 1)");
  wing.add_real("aspect_ratio").make_required().at_least(0.0, false).with_unit("-").with_doc("span^2 / area");
  wing.add_real("sweep_deg", 0.0).range(-80.0, 80.0, false, false).with_unit("deg")
      .with_doc("sweep of the quarter-chord line, aft positive");
  wing.add_real("taper", 1.0).range(0.0, 1.0, false, true).with_unit("-")
      .with_doc("tip chord / root chord (rectangular planform only; elliptic needs 1)");
  b.variants["wing"] = wing;
  return b;
}

BlockSpec wing_aero_block() {
  BlockSpec b;
  b.name = "aerodynamics";
  b.doc = "aerodynamic model";
  b.schema.add_choice("model", {"weissinger_l"}, std::string("weissinger_l"))
      .with_doc("Weissinger-L extended lifting line (thesis 2.4.3-2.4.4)");
  b.schema.add_int("panels", 40).range(2, 2000).with_unit("-").with_doc("spanwise strips over the whole span");
  b.schema.add_choice("spacing", {"cosine", "uniform"}, std::string("cosine"))
      .with_doc("strip edges: cosine (clustered at the tips) or equal widths");
  return b;
}

BlockSpec wing_flow_block() {
  BlockSpec b;
  b.name = "flow";
  b.doc = "free stream";
  b.required = true;
  b.schema.add_real("alpha_deg", 0.0).range(-30.0, 30.0).with_unit("deg").with_doc("angle of attack (linear theory)");
  b.schema.add_real("mach", 0.0).range(0.0, 0.95).with_unit("-")
      .with_doc("free-stream Mach number (Prandtl-Glauert span contraction, thesis 2.4.5)");
  return b;
}

RunStatus run_wing(RunContext& ctx) {
  const Case& c = ctx.c;
  const Params& g = c.params("geometry");
  const Params& a = c.params("aerodynamics");
  const Params& f = c.params("flow");
  WingDefinition w;
  w.planform = g.text("planform") == "elliptic" ? Planform::Elliptic : Planform::Rectangular;
  w.aspect_ratio = g.real("aspect_ratio");
  w.sweep_deg = g.real("sweep_deg");
  w.taper = g.real("taper");
  if (w.planform == Planform::Elliptic && w.taper != 1.0)
    throw ConfigError(fmt::format("{}: geometry.taper = {}: an elliptic planform has no taper; expected 1 "
                                  "(or planform rectangular)", c.file, w.taper));
  const int panels = static_cast<int>(a.integer("panels"));
  const SpanSpacing spacing = a.text("spacing") == "uniform" ? SpanSpacing::Uniform : SpanSpacing::Cosine;
  const WingSolution s = solve_wing(w, panels, spacing, f.real("alpha_deg"), f.real("mach"));

  CsvWriter csv(ctx.out_dir / "sections.csv", {"eta", "y", "chord", "gamma", "cl", "cl_over_CL"});
  for (const WingSection& sec : s.sections) csv.row({sec.eta, sec.y, sec.chord, sec.gamma, sec.cl, sec.cl_over_CL});
  csv.flush();

  ctx.summary["cl"] = s.cl;
  ctx.summary["cdi"] = s.cdi;
  ctx.summary["cd"] = s.cdi;  // inviscid: induced drag only
  ctx.summary["cm"] = s.cm;
  ctx.summary["cl_alpha_per_rad"] = s.cl_alpha_per_rad;
  ctx.summary["span_efficiency"] = s.span_efficiency;
  ctx.summary["mean_aerodynamic_chord"] = s.mean_aerodynamic_chord;
  ctx.summary["panels"] = panels;
  ctx.summary["iterations"] = 1;
  ctx.progress.message(fmt::format("wing: CL = {:.5f}, CDi = {:.6f}, CL_alpha = {:.4f} /rad", s.cl, s.cdi,
                                   s.cl_alpha_per_rad));
  return RunStatus::Converged;
}

}  // namespace

CaseKind make_wing_case_kind() {
  CaseKind k;
  k.name = "wing";
  k.doc = "fixed wing with Weissinger-L and Prandtl-Glauert (thesis 2.4.3-2.4.5): cl, cdi, cl_alpha_per_rad, sections.csv";
  k.blocks = {wing_geometry_block(), wing_aero_block(), wing_flow_block()};
  k.run = run_wing;
  return k;
}

}  // namespace rotorflow
