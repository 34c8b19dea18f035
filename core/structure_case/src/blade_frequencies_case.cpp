#include "rotorflow/structure_case/blade_frequencies.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "rotorflow/core/output.hpp"
#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/structure_case/blade_tables.hpp"

namespace rotorflow {

BlockSpec structure_block_spec() {
  BlockSpec b;
  b.name = "structure";
  b.doc = "the StructuralModel plugin (flap_torsion, full_beam) and its parameters";
  b.plugin_kind = "structure";
  b.default_plugin = "flap_torsion";
  return b;
}

BlockSpec blade_block_spec() {
  BlockSpec b;
  b.name = "blade";
  b.doc = "blade properties: uniform, or step-wise tables from a folder";
  b.required = true;
  b.discriminator = "type";
  b.schema.add_choice("type", {"uniform", "tables"}).make_required().with_doc("uniform blade or property tables");
  ParamSchema u;
  u.add_real("radius").make_required().at_least(0.0, false).with_unit("m").with_doc("blade radius R (tip)");
  u.add_real("mass_per_length").make_required().at_least(0.0, false).with_unit("kg/m").with_doc("m");
  u.add_real("ei_flap").make_required().at_least(0.0, false).with_unit("N m^2").with_doc("flap bending stiffness");
  u.add_real("ei_lag").at_least(0.0, false).with_unit("N m^2").with_doc("lag bending stiffness (default: ei_flap)");
  u.add_real("gj", 0.0).at_least(0.0).with_unit("N m^2").with_doc("torsional stiffness (0: not given)");
  u.add_real("polar_inertia_per_length", 0.0).at_least(0.0).with_unit("kg m")
      .with_doc("mass polar moment of inertia per length about the cg (0: not given)");
  u.add_real("ea_axial", 0.0).at_least(0.0).with_unit("N").with_doc("axial stiffness (0: inextensible)");
  u.add_real("cg_offset", 0.0).with_unit("m").with_doc("centre of gravity ahead of the elastic axis");
  u.add_real("tc_offset", 0.0).with_unit("m").with_doc("tension centre ahead of the elastic axis");
  u.add_real("twist_deg", 0.0).with_unit("deg").with_doc("built-in pitch of the section (constant)");
  b.variants["uniform"] = u;
  ParamSchema t;
  t.add_string("folder").make_required().with_unit("folder").with_doc("folder of the step-wise tables (mass.dat, ...), e.g. ../shared/data/uh60a");
  t.add_choice("lag_stiffness", {"edgewise_stiffness.dat", "edgewise_stiffness2.dat"},
               std::string("edgewise_stiffness.dat"))
      .with_doc("lag stiffness table: the digitised curve edgewise_stiffness.dat reproduces the published 2nd lag "
                "frequency, the Davis step table edgewise_stiffness2.dat is ~18 % too stiff "
                "(validation/structure/RESULTS.md)");
  t.add_bool("offsets", true).with_doc("use the chordwise cg offset of cg.dat - ea.dat");
  t.add_real("radius", 8.178).at_least(0.0, false).with_unit("m").with_doc("rotor radius; tables are cut there");
  b.variants["tables"] = t;
  return b;
}

BlockSpec rotor_block_spec() {
  BlockSpec b;
  b.name = "rotor";
  b.doc = "rotor speed and blade root";
  b.required = true;
  ParamSchema& s = b.schema;
  s.add_real("omega_rad_s").at_least(0.0).with_unit("rad/s").with_doc("rotor speed (or give omega_nondim)");
  s.add_real("omega_nondim").at_least(0.0).with_unit("-")
      .with_doc("uniform blade only: Omega sqrt(m R^4 / EI_flap) instead of omega_rad_s");
  s.add_choice("root", {"hingeless", "articulated"}, std::string("hingeless")).with_doc("blade root");
  s.add_real("hinge_offset", 0.0).at_least(0.0).with_unit("m").with_doc("hinge (or clamp) radius");
  s.add_int("blades", 4).range(1, 12).with_unit("-").with_doc("number of blades");
  s.add_real("flap_hinge_spring", 0.0).at_least(0.0).with_unit("N m/rad").with_doc("articulated root");
  s.add_real("lag_hinge_spring", 0.0).at_least(0.0).with_unit("N m/rad").with_doc("articulated root");
  s.add_real("lag_damper", 0.0).at_least(0.0).with_unit("N m s/rad").with_doc("linear lag damper");
  s.add_real("precone_deg", 0.0).range(-10, 10).with_unit("deg").with_doc("precone");
  s.add_real("pitch_link_stiffness", 0.0).at_least(0.0).with_unit("N m/rad")
      .with_doc("torsional spring of the pitch link about the pitch bearing (0: rigid)");
  s.add_real("collective_deg", 0.0).range(-30, 45).with_unit("deg").with_doc("pitch of the frequency analysis");
  return b;
}

namespace {

BlockSpec analysis_block() {
  BlockSpec b;
  b.name = "analysis";
  b.doc = "how many modes and the fan plot";
  ParamSchema& s = b.schema;
  s.add_int("modes", 8).range(1, 60).with_unit("-").with_doc("modes reported");
  s.add_int("fan_points", 13).range(0, 200).with_unit("-").with_doc("rotor speeds of the fan plot (0: none)");
  s.add_real("fan_max_ratio", 1.2).at_least(0.0, false).with_unit("-")
      .with_doc("fan plot from 0 to this multiple of the rotor speed");
  return b;
}

}  // namespace

bool is_uniform(const Case& c) { return c.params("blade").text("type") == "uniform"; }

namespace {

nlohmann::json per_rev_json(const std::vector<double>& rad_s, double omega) {
  nlohmann::json a = nlohmann::json::array();
  for (double w : rad_s) a.push_back(omega > 0 ? nlohmann::json(w / omega) : nlohmann::json(nullptr));
  return a;
}

RunStatus run_blade_frequencies(RunContext& ctx) {
  const Case& c = ctx.c;
  const BladeProperties blade = blade_from_case(c);
  const RotorSetup rotor = rotor_from_case(c, blade);
  const Params& an = c.params("analysis");
  const std::size_t count = std::size_t(an.integer("modes"));

  auto model = c.create<StructuralModel>(ctx.registry, "structure");
  model->setup(blade, rotor);
  const Modes modes = model->modes(count);
  ctx.progress.message(fmt::format("{} modes at Omega = {:.4g} rad/s", modes.labels.size(), rotor.omega));

  nlohmann::json& s = ctx.summary;
  s["omega_rad_s"] = rotor.omega;
  s["frequencies_per_rev"] = per_rev_json(modes.frequencies_rad_s, rotor.omega);
  s["mode_labels"] = modes.labels;
  s["frequencies_rad_s"] = modes.frequencies_rad_s;
  nlohmann::json hz = nlohmann::json::array();
  for (double w : modes.frequencies_rad_s) hz.push_back(w / (2 * std::numbers::pi));
  s["frequencies_hz"] = hz;
  if (is_uniform(c)) {
    const Params& b = c.params("blade");
    const double scale = std::sqrt(b.real("mass_per_length") * std::pow(b.real("radius"), 4) / b.real("ei_flap"));
    nlohmann::json nd = nlohmann::json::array();
    for (double w : modes.frequencies_rad_s) nd.push_back(w * scale);
    s["frequencies_nondim"] = nd;
  }
  for (std::size_t i = 0; i < modes.labels.size(); ++i)
    ctx.progress.message(fmt::format("  {:<10} {:10.4f} Hz  {:8.4f} /rev", modes.labels[i],
                                     modes.frequencies_rad_s[i] / (2 * std::numbers::pi),
                                     rotor.omega > 0 ? modes.frequencies_rad_s[i] / rotor.omega : 0.0));

  // Mode shapes at the model's stations: u, v, w (m), phi (rad), v', w' of
  // each mode as the plugin normalises it (mass-normalised: phi^T M phi = 1).
  if (!modes.shapes.empty()) {
    std::ostringstream csv;
    csv << "mode,label,r_m,u,v,w,phi,dv_dr,dw_dr\n";
    for (std::size_t i = 0; i < modes.shapes.size(); ++i)
      for (std::size_t k = 0; k < modes.stations.size(); ++k) {
        const double* q = &modes.shapes[i][6 * k];
        csv << fmt::format("{},{},{:.6g},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g}\n", i + 1, modes.labels[i],
                           modes.stations[k], q[0], q[1], q[2], q[3], q[4], q[5]);
      }
    write_file_atomic(ctx.out_dir / "mode_shapes.csv", csv.str());
    s["mode_shapes"] = "mode_shapes.csv";
  }

  // Fan plot: frequencies against rotor speed, long format (one row per mode
  // and speed) so labels can change order between speeds.
  const int points = int(an.integer("fan_points"));
  if (points > 0 && rotor.omega > 0) {
    std::ostringstream csv;
    csv << "omega_ratio,omega_rad_s,mode,label,frequency_hz,frequency_per_rev_nominal\n";
    auto fan_model = c.create<StructuralModel>(ctx.registry, "structure");
    for (int p = 0; p < points; ++p) {
      const double ratio = points == 1 ? 1.0 : an.real("fan_max_ratio") * p / (points - 1);
      RotorSetup r = rotor;
      r.omega = rotor.omega * ratio;
      fan_model->setup(blade, r);
      const Modes m = fan_model->modes(count);
      for (std::size_t i = 0; i < m.labels.size(); ++i)
        csv << fmt::format("{:.6g},{:.6g},{},{},{:.8g},{:.8g}\n", ratio, r.omega, i + 1, m.labels[i],
                           m.frequencies_rad_s[i] / (2 * std::numbers::pi), m.frequencies_rad_s[i] / rotor.omega);
      ctx.progress.status(fmt::format("fan plot {}/{}", p + 1, points));
    }
    write_file_atomic(ctx.out_dir / "fan_plot.csv", csv.str());
    s["fan_plot"] = "fan_plot.csv";
  }
  return RunStatus::Converged;
}

}  // namespace

BladeProperties blade_from_case(const Case& c) {
  const Params& b = c.params("blade");
  if (b.text("type") == "tables") {
    BladeTableOptions opt;
    opt.lag_stiffness_file = b.text("lag_stiffness");
    opt.offsets = b.flag("offsets");
    opt.radius = b.real("radius");
    return read_blade_tables(c.resolve_path(b.text("folder")), opt);
  }
  BladeProperties p;
  p.radius = b.real("radius");
  p.r = {0.0, p.radius};
  p.mass = {b.real("mass_per_length")};
  p.ei_flap = {b.real("ei_flap")};
  p.ei_lag = {b.has("ei_lag") ? b.real("ei_lag") : b.real("ei_flap")};
  p.gj = {b.real("gj")};
  p.polar_inertia = {b.real("polar_inertia_per_length")};
  p.ea_axial = {b.real("ea_axial")};
  p.cg_offset = {b.real("cg_offset")};
  p.tc_offset = {b.real("tc_offset")};
  p.twist_deg = {b.real("twist_deg")};
  return p;
}

RotorSetup rotor_from_case(const Case& c, const BladeProperties& blade) {
  const Params& r = c.params("rotor");
  const bool dim = r.has("omega_rad_s"), nondim = r.has("omega_nondim");
  if (dim == nondim)
    throw ConfigError(c.file + ": rotor: give exactly one of omega_rad_s (rad/s) and omega_nondim (-)");
  RotorSetup s;
  if (dim) {
    s.omega = r.real("omega_rad_s");
  } else {
    if (!is_uniform(c))
      throw ConfigError(c.file + ": rotor.omega_nondim: only for blade { type uniform }; give omega_rad_s");
    const Params& b = c.params("blade");
    s.omega = r.real("omega_nondim") *
              std::sqrt(b.real("ei_flap") / (b.real("mass_per_length") * std::pow(b.real("radius"), 4)));
  }
  s.articulated = r.text("root") == "articulated";
  s.hinge_offset = r.real("hinge_offset");
  if (s.hinge_offset >= blade.radius)
    throw ConfigError(c.file + ": rotor.hinge_offset = " + std::to_string(s.hinge_offset) +
                      " m must be inside the blade (radius " + std::to_string(blade.radius) + " m)");
  s.blades = int(r.integer("blades"));
  s.flap_hinge_spring = r.real("flap_hinge_spring");
  s.lag_hinge_spring = r.real("lag_hinge_spring");
  s.lag_damper = r.real("lag_damper");
  s.precone_deg = r.real("precone_deg");
  s.pitch_link_stiffness = r.real("pitch_link_stiffness");
  s.collective_deg = r.real("collective_deg");
  return s;
}

CaseKind blade_frequencies_case_kind() {
  CaseKind k;
  k.name = "blade_frequencies";
  k.doc = "rotor blade natural frequencies, mode labels and fan plot (thesis Section 2.3.2)";
  k.blocks = {structure_block_spec(), blade_block_spec(), rotor_block_spec(), analysis_block()};
  k.run = run_blade_frequencies;
  return k;
}

void register_structure_case_kinds(CaseKindTable& table) {
  table.add(blade_frequencies_case_kind());
  table.add(blade_response_case_kind());
}

}  // namespace rotorflow
