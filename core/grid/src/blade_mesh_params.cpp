#include "rotorflow/grid/blade_mesh_params.hpp"

#include <fmt/format.h>

#include "rotorflow/sdk/errors.hpp"

namespace rotorflow::grid {

BlockSpec blade_block_spec() {
  BlockSpec b;
  b.name = "blade";
  b.doc = "rotor blade planform (chord, twist, quarter-chord line, airfoils by radius)";
  b.required = true;
  b.discriminator = "planform";
  b.schema.add_choice("planform", {"uh60a", "tables", "caradonna_tung", "rectangular"}, std::string("uh60a"))
      .with_doc("uh60a / tables: the four tables chord.dat, twist.dat, quarter_line.dat, airfoil.dat of `tables` "
                "(mm); caradonna_tung: R 1.143 m, c 0.1905 m, NACA 0012, untwisted; rectangular: radius, chord, "
                "airfoil");
  ParamSchema t;
  t.add_string("tables").make_required().with_doc("folder of chord.dat, twist.dat, quarter_line.dat, airfoil.dat");
  t.add_string("airfoils").with_doc("folder of the airfoil coordinate files NAME.dat (default: `tables`/../airfoils)");
  t.add_real("length_scale", 1e-3).at_least(0.0, false).with_unit("m/table unit").with_doc(
      "table length unit -> metres (tables in mm: 1e-3)");
  t.add_real("radius").at_least(0.0, false).with_unit("m").with_doc("R (default: the last chord station, 8.178 m)");
  t.add_real("root_cutout").at_least(0.0, false).with_unit("m").with_doc(
      "start of the meshed blade (default: the first chord station, 1.22 m)");
  b.variants["uh60a"] = t;
  b.variants["tables"] = t;
  ParamSchema ct;
  ct.add_real("root_cutout").make_required().at_least(0.0).with_unit("m").with_doc(
      "root cut-out (not in the Caradonna-Tung data: state it)");
  b.variants["caradonna_tung"] = ct;
  ParamSchema r;
  r.add_real("radius").make_required().at_least(0.0, false).with_unit("m").with_doc("R");
  r.add_real("chord").make_required().at_least(0.0, false).with_unit("m").with_doc("chord");
  r.add_real("root_cutout").make_required().at_least(0.0).with_unit("m").with_doc("root cut-out");
  r.add_string("airfoil", std::string("naca0012")).with_doc("naca<4 digits>[_sharp] or a coordinate file");
  r.add_string("airfoils").with_doc("folder for a coordinate-file airfoil name");
  b.variants["rectangular"] = r;
  return b;
}

BlockSpec blade_mesh_block_spec() {
  BlockSpec b;
  b.name = "mesh";
  b.doc = "blade C-H mesh with a closed tip (stacked hyperbolic C-meshes)";
  b.required = true;
  b.discriminator = "type";
  b.schema.add_choice("type", {"blade_ch", "blade_co"}, std::string("blade_ch"))
      .with_doc("blade mesh topology: blade_ch (C-H, collapsed closed tip) or blade_co (C-O, thesis App. C)");
  b.schema.add_choice("wall", {"inviscid", "viscous"}, std::string("inviscid")).with_doc("wall boundary condition");
  const BladeMeshOptions d;
  ParamSchema c;
  c.add_int("wrap", d.wrap).at_least(21).with_unit("-").with_doc("nodes around airfoil and wake cut (i), odd");
  c.add_int("normal", d.normal).at_least(5).with_unit("-").with_doc("nodes from the wall to the far field (j)");
  c.add_int("span", d.span).at_least(3).with_unit("-").with_doc("nodes on the blade, root cut-out to tip (k)");
  c.add_int("tip_span", d.tip_span).at_least(2).with_unit("-").with_doc(
      "nodes beyond the tip to the spanwise far field, the tip cap included");
  c.add_int("hub_span", 0LL).at_least(0).with_unit("-").with_doc(
      "nodes inboard of the root cut-out (closed root cap, then to hub_radius); 0: the mesh starts at the root");
  c.add_real("hub_radius", 0.0).at_least(0.0).with_unit("planform unit (m)").with_doc(
      "with hub_span: where the inboard extension ends");
  c.add_choice("root", {"symmetry", "inviscid_wall"}, std::string("symmetry")).with_doc("root end plane (k = 0)");
  c.add_real("farfield_chords", d.farfield_chords).at_least(1.0, false).with_unit("reference chord").with_doc(
      "in-plane far field and wake-cut length (reference chord = chord at 0.75 R)");
  c.add_real("farfield_span_chords").at_least(0.0, false).with_unit("reference chord").with_doc(
      "spanwise far field beyond the tip (default: farfield_chords)");
  c.add_real("wall_spacing").at_least(0.0, false).with_unit("reference chord").with_doc(
      "first cell height (default: make_c_mesh's automatic, half the LE spacing)");
  c.add_real("le_spacing").at_least(0.0, false).with_unit("local chord").with_doc("surface spacing at the LE");
  c.add_real("te_spacing").at_least(0.0, false).with_unit("local chord").with_doc("surface spacing at the TE");
  c.add_int("wake_points").at_least(3).with_unit("-").with_doc("nodes on each wake cut side incl. the TE");
  c.add_real("root_spacing").at_least(0.0, false).with_unit("reference chord").with_doc(
      "spanwise spacing at the root (default: half the mean spacing)");
  c.add_real("tip_spacing").at_least(0.0, false).with_unit("reference chord").with_doc(
      "spanwise spacing at the tip and of the cap sections (default: min(0.1, half the mean))");
  c.add_int("tip_cap_sections", d.tip_cap_sections).range(1, 16).with_unit("-").with_doc(
      "sections beyond the tip over which the thickness goes to zero (elliptic cap)");
  c.add_real("te_closure_chords", d.te_closure_chords).range(0.0, 1.0, false, true).with_unit("local chord").with_doc(
      "blunt trailing edges are closed over this aft length first");
  c.add_bool("farfield_blend", true).with_doc(
      "blend each plane's outer layers (beyond 10 % of the j-line length) into the 0.75 R section's, so all planes "
      "share one far field before twist and offsets");
  b.variants["blade_ch"] = c;
  // C-O: the same keys; tip_span counts the fold planes, plus the fold-angle ratio.
  ParamSchema co = c;
  co.add_real("co_stretching", 1.0).at_least(0.0, false).with_unit("-").with_doc(
      "ratio of successive fold angles beyond the tip (thesis App. C lambda; 1: equal angles)");
  b.variants["blade_co"] = co;
  return b;
}

BladePlanform planform_from_params(const Params& blade, const PathResolver& resolve) {
  auto path = [&](const std::string& p) { return resolve ? resolve(p) : std::filesystem::path(p); };
  const std::string kind = blade.has("planform") ? blade.text("planform") : "uh60a";
  if (kind == "caradonna_tung") {
    if (!blade.has("root_cutout")) throw ConfigError("blade.root_cutout: missing; caradonna_tung needs it (metres)");
    return caradonna_tung_planform(blade.real("root_cutout"));
  }
  if (kind == "rectangular") {
    for (const char* k : {"radius", "chord", "root_cutout"})
      if (!blade.has(k)) throw ConfigError(fmt::format("blade.{}: missing; a rectangular planform needs it", k));
    const std::string a = blade.has("airfoil") ? blade.text("airfoil") : "naca0012";
    return rectangular_planform(blade.real("radius"), blade.real("chord"), blade.real("root_cutout"), a,
                                blade.has("airfoils") ? path(blade.text("airfoils")) : std::filesystem::path{});
  }
  if (kind != "uh60a" && kind != "tables")
    throw ConfigError(fmt::format("blade.planform: '{}' is not uh60a, tables, caradonna_tung or rectangular", kind));
  if (!blade.has("tables")) throw ConfigError("blade.tables: missing; the folder of the planform tables");
  const auto dir = path(blade.text("tables"));
  const auto airfoils = blade.has("airfoils") ? path(blade.text("airfoils")) : dir.parent_path() / "airfoils";
  PlanformTableOptions o;
  if (blade.has("length_scale")) o.length_scale = blade.real("length_scale");
  if (blade.has("radius")) o.radius = blade.real("radius") / o.length_scale;
  if (blade.has("root_cutout")) o.root_cutout = blade.real("root_cutout") / o.length_scale;
  BladePlanform p = read_planform_tables(dir, airfoils, o);
  if (kind == "uh60a") p.name = "uh60a";
  return p;
}

BladeMeshOptions blade_mesh_options_from_params(const Params& m) {
  const std::string type = m.has("type") ? m.text("type") : "blade_ch";
  if (type != "blade_ch" && type != "blade_co")
    throw ConfigError(fmt::format("mesh.type: '{}' is not blade_ch or blade_co", type));
  BladeMeshOptions o;
  o.topology = type == "blade_co" ? BladeTopology::CO : BladeTopology::CH;
  auto get_int = [&](const char* k, int& v) {
    if (m.has(k)) v = static_cast<int>(m.integer(k));
  };
  auto get_real = [&](const char* k, double& v) {
    if (m.has(k)) v = m.real(k);
  };
  get_int("wrap", o.wrap);
  get_int("normal", o.normal);
  get_int("span", o.span);
  get_int("tip_span", o.tip_span);
  get_int("hub_span", o.hub_span);
  get_int("wake_points", o.wake_points);
  get_int("tip_cap_sections", o.tip_cap_sections);
  get_real("hub_radius", o.hub_radius);
  get_real("farfield_chords", o.farfield_chords);
  get_real("farfield_span_chords", o.farfield_span_chords);
  get_real("wall_spacing", o.wall_spacing);
  get_real("le_spacing", o.le_spacing);
  get_real("te_spacing", o.te_spacing);
  get_real("root_spacing", o.root_spacing);
  get_real("tip_spacing", o.tip_spacing);
  get_real("te_closure_chords", o.te_closure_chords);
  get_real("co_stretching", o.co_stretching);
  if (m.has("farfield_blend")) o.farfield_blend = m.flag("farfield_blend");
  if (m.has("wall")) o.wall_bc = m.text("wall") == "viscous" ? BcType::ViscousWall : BcType::InviscidWall;
  if (m.has("root")) o.root_bc = m.text("root") == "inviscid_wall" ? BcType::InviscidWall : BcType::Symmetry;
  return o;
}

}  // namespace rotorflow::grid
