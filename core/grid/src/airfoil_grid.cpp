#include "rotorflow/grid/airfoil_grid.hpp"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

#include "rotorflow/grid/c_mesh.hpp"
#include "rotorflow/grid/extrude.hpp"
#include "rotorflow/grid/grid_quality.hpp"
#include "rotorflow/grid/plot3d.hpp"
#include "rotorflow/sdk/errors.hpp"

namespace rotorflow::grid {

BlockSpec geometry_block_spec() {
  BlockSpec b;
  b.name = "geometry";
  b.doc = "body geometry: a 2-D airfoil section";
  b.required = true;
  b.discriminator = "type";
  b.schema.add_choice("type", {"airfoil"}, std::string("airfoil")).with_doc("geometry kind");
  ParamSchema airfoil;
  airfoil.add_string("airfoil")
      .with_doc("naca0012 (default) | naca0012_sharp (TMR sharp TE) | naca<4 digits> (open TE) | "
                "naca<4 digits>_sharp (closed TE) | file (then the `file` key) | a coordinate file path "
                "(Selig or Lednicer); or give only `file PATH`");
  airfoil.add_string("file").with_unit("file").with_doc("coordinate file (Selig or Lednicer), relative to the case file");
  airfoil.add_int("points", 401LL).range(21, 20001).with_unit("-").with_doc(
      "samples per surface of an analytic section before the spline fit");
  b.variants["airfoil"] = airfoil;
  return b;
}

BlockSpec mesh_block_spec() {
  BlockSpec b;
  b.name = "mesh";
  b.doc = "the grid: a generated C-mesh or a PLOT3D file";
  b.required = true;
  b.discriminator = "type";
  b.schema.add_choice("type", {"c_mesh", "plot3d"}, std::string("c_mesh")).with_doc("grid source");
  b.schema.add_choice("wall", {"inviscid", "viscous"}, std::string("inviscid"))
      .with_doc("wall boundary condition of generated or detected walls");
  b.schema.add_int("coarsen", 1LL).range(1, 16).with_unit("-").with_doc(
      "use every n-th node in i and j: nested grid levels for Richardson extrapolation (wrap 513, normal 129, "
      "coarsen 2 gives the 257x65 level)");
  ParamSchema c;
  c.add_int("wrap", 257LL).at_least(21).with_unit("-").with_doc("nodes around airfoil and wake cut (i)");
  c.add_int("normal", 65LL).at_least(5).with_unit("-").with_doc("nodes from the wall to the far field (j)");
  c.add_real("farfield_chords", 30.0).at_least(1.0, false).with_unit("chord").with_doc(
      "far-field distance from the airfoil; also the wake-cut length");
  c.add_real("wall_spacing").at_least(0.0, false).with_unit("chord").with_doc(
      "first cell height at the wall (default: half the LE spacing)");
  c.add_real("le_spacing").at_least(0.0, false).with_unit("chord").with_doc(
      "surface spacing at the leading edge (default: 1/4 of the mean spacing)");
  c.add_real("te_spacing").at_least(0.0, false).with_unit("chord").with_doc(
      "surface spacing at the trailing edge (default: 0.3 of the mean spacing)");
  c.add_int("wake_points").at_least(3).with_unit("-").with_doc(
      "nodes on each side of the wake cut incl. the TE (default: 0.19 (wrap - 1))");
  c.add_choice("te_treatment", {"base", "close"}, std::string("base"))
      .with_doc("blunt (open) trailing edge: base = mesh the real geometry, the wall runs over the base and the "
                "wake cut starts at its mid point; close = close the gap over te_closure_chords first. Sharp "
                "sections are meshed the same way with either");
  c.add_int("te_base_points", 3LL).range(2, 65).with_unit("-").with_doc(
      "te_treatment base: nodes on each half of the base incl. the corner and the mid point, clustered to the "
      "corner (counted in wrap)");
  c.add_real("te_closure_chords", 0.2).range(0.0, 1.0).with_unit("chord").with_doc(
      "te_treatment close: a blunt trailing edge is closed over this aft length (XFOIL TGAP-like); 0: blunt "
      "sections are an error");
  b.variants["c_mesh"] = c;
  ParamSchema p;
  p.add_string("file").make_required().with_unit("file").with_doc("PLOT3D grid (formatted or unformatted, 2-D or 3-D)");
  p.add_string("nmf").with_doc("NASA neutral map file with the boundary conditions (default: detect a C- or O-grid)");
  p.add_string("boundaries").with_doc(
      "boundary conditions instead of an nmf: \"[bN] FACE [A-B [C-D]] TYPE, ...\" (1-based node ranges; TYPE "
      "inviscid_wall, viscous_wall, wall, farfield, symmetry, extrapolate, outflow = static pressure p_inf)");
  p.add_bool("wake_cut", false).with_doc("with `boundaries`: also detect the C-mesh wake cut");
  b.variants["plot3d"] = p;
  return b;
}

AirfoilCoordinates airfoil_from_params(const Params& geometry, const PathResolver& resolve) {
  const int points = geometry.has("points") ? static_cast<int>(geometry.integer("points")) : 401;
  if (geometry.has("file") && geometry.has("airfoil") && geometry.text("airfoil") != "file")
    throw ConfigError(fmt::format("geometry: both airfoil '{}' and file '{}' given; keep one",
                                  geometry.text("airfoil"), geometry.text("file")));
  std::string name = geometry.has("airfoil") ? geometry.text("airfoil") : geometry.has("file") ? "file" : "naca0012";
  std::string lname = name;
  for (char& ch : lname) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (lname == "naca0012_sharp") return naca0012_sharp(points);
  if (lname.rfind("naca", 0) == 0 && lname.size() >= 8 &&
      std::all_of(lname.begin() + 4, lname.begin() + 8, [](char ch) { return std::isdigit(static_cast<unsigned char>(ch)); })) {
    const std::string digits = lname.substr(4, 4), rest = lname.substr(8);
    if (rest.empty()) return naca4(digits, false, points);
    if (rest == "_sharp") return naca4(digits, true, points);
  }
  std::string path;
  if (lname == "file") {
    if (!geometry.has("file")) throw ConfigError("geometry.file: missing; 'airfoil file' needs the key 'file PATH'");
    path = geometry.text("file");
  } else if (lname.rfind("file ", 0) == 0) {
    path = name.substr(5);
  } else if (name.find('/') != std::string::npos || name.find('.') != std::string::npos) {
    path = name;
  } else {
    throw ConfigError(fmt::format("geometry.airfoil: '{}' is not naca0012, naca0012_sharp, naca<4 digits>[_sharp], "
                                  "file or a coordinate file path", name));
  }
  return read_airfoil_file(resolve ? resolve(path) : std::filesystem::path(path));
}

MemoryItem mesh_memory_estimate(const Case& c, double bytes_per_node) {
  MemoryItem m;
  if (!c.has("mesh")) return m;
  const Params& mesh = c.params("mesh");
  const std::string type = mesh.has("type") ? mesh.text("type") : "c_mesh";
  if (type == "plot3d") {
    if (!mesh.has("file")) return m;
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(c.resolve_path(mesh.text("file")), ec);
    if (ec) return m;
    // At least 3 single-precision coordinates per node (binary); text takes more.
    m.bytes = static_cast<double>(bytes) / 12.0 * bytes_per_node;
    m.keys = "mesh.file (" + std::to_string(bytes) + " bytes)";
    return m;
  }
  const double wrap = mesh.has("wrap") ? static_cast<double>(mesh.integer("wrap")) : 257.0;
  const double normal = mesh.has("normal") ? static_cast<double>(mesh.integer("normal")) : 65.0;
  // Two node layers (the 2-D grid is one cell thick).
  m.bytes = 2.0 * wrap * normal * bytes_per_node;
  m.keys = fmt::format("mesh.wrap x mesh.normal = {:.0f} x {:.0f}", wrap, normal);
  return m;
}

Grid build_airfoil_grid(const Params& geometry, const Params& mesh, const PathResolver& resolve) {
  const std::string type = mesh.has("type") ? mesh.text("type") : "c_mesh";
  const BcType wall = mesh.has("wall") && mesh.text("wall") == "viscous" ? BcType::ViscousWall : BcType::InviscidWall;
  const int level = mesh.has("coarsen") ? static_cast<int>(mesh.integer("coarsen")) : 1;
  auto path = [&](const std::string& p) { return resolve ? resolve(p) : std::filesystem::path(p); };
  if (type == "plot3d") {
    if (!mesh.has("file")) throw ConfigError("mesh.file: missing; a plot3d mesh needs 'file PATH'");
    Grid g = read_plot3d_grid(path(mesh.text("file")));
    if (mesh.has("nmf") && mesh.has("boundaries"))
      throw ConfigError("mesh: give either nmf or boundaries, not both");
    if (mesh.has("boundaries")) {
      g.patches = parse_boundary_list(mesh.text("boundaries"), g, wall,
                                      mesh.has("wake_cut") && mesh.flag("wake_cut"));
    } else if (mesh.has("nmf")) {
      g.patches = read_nmf(path(mesh.text("nmf")), g);
      if (wall == BcType::ViscousWall)
        for (auto& p : g.patches)
          if (p.type == BcType::InviscidWall) p.type = BcType::ViscousWall;
    } else {
      g.patches = detect_c_mesh_patches(g, wall);
    }
    g = coarsen(g, level);
    check_boundary_coverage(g);
    check_cell_volumes(g);
    return g;
  }
  if (type != "c_mesh") throw ConfigError(fmt::format("mesh.type: '{}' is not c_mesh or plot3d", type));
  CMeshOptions o;
  auto get_int = [&](const char* k, int& v) {
    if (mesh.has(k)) v = static_cast<int>(mesh.integer(k));
  };
  auto get_real = [&](const char* k, double& v) {
    if (mesh.has(k)) v = mesh.real(k);
  };
  get_int("wrap", o.wrap);
  get_int("normal", o.normal);
  get_int("wake_points", o.wake_points);
  get_real("te_closure_chords", o.te_closure_chords);
  get_int("te_base_points", o.te_base_points);
  if (mesh.has("te_treatment"))
    o.te_treatment = mesh.text("te_treatment") == "close" ? TeTreatment::Close : TeTreatment::Base;
  get_real("farfield_chords", o.farfield_chords);
  get_real("wall_spacing", o.wall_spacing);
  get_real("le_spacing", o.le_spacing);
  get_real("te_spacing", o.te_spacing);
  o.wall_bc = wall;
  const AirfoilSurface surface(airfoil_from_params(geometry, resolve));
  const int base_points = o.te_base_points > 0 ? o.te_base_points : 3;
  if (level > 1 && !surface.sharp_trailing_edge() && o.te_treatment == TeTreatment::Base &&
      (base_points - 1) % level != 0)
    throw ConfigError(fmt::format("mesh.te_base_points: {} - 1 must be a multiple of coarsen = {} so the coarse "
                                  "levels keep the base corners",
                                  base_points, level));
  Grid g = coarsen(make_c_mesh(surface, o), level);
  if (level > 1) check_cell_volumes(g);
  return g;
}

}  // namespace rotorflow::grid
