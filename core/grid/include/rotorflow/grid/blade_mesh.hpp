#pragma once
// Rotor blade C-H mesh (thesis Section 2.2.4): 2-D hyperbolic C-meshes of the
// planform's sections (make_c_mesh, identical topology) scaled, twisted and
// offset, stacked along the span from the root cut-out to the tip and on to the
// spanwise far field, with a closed ("collapsed") tip as TURNS-class codes make
// it: over a few sections beyond the tip the section thickness goes to zero
// (an elliptic cap), and outboard of it the collapsed j = 0 plane is an interior
// cut (Connection patches, like the wake cut) so the flow passes through.
//
// Frame (the rotor CFD code relies on it): x chordwise, +x aft (LE -> TE at zero
// twist); y normal to the chord plane, +y up (suction side of positive lift,
// thrust direction); z radial, hub centre at the origin, the blade from
// z = root_cutout to z = radius, lengths in the planform's unit. The quarter
// chord of the untwisted, unswept section is at x = y = 0; twist rotates a
// section nose-up (LE towards +y) about its quarter chord; sweep moves it +x,
// droop +y.
//
// Indices: i wraps (lower wake cut, lower surface TE -> LE, upper surface, upper
// wake cut), j from the wall to the far field, k along +z.
// Patches (family: type):
//   wall      JMin, airfoil part, k from the root (or the inboard closed
//             section) to the closed tip section: wall_bc
//   wake_cut  JMin wake parts, all k: Connection i <-> ni-1-i (both sides)
//   tip_cut   JMin airfoil part outboard of the closed tip: Connection i <-> ni-1-i
//   root_cut  the same inboard of the closed root cap (hub extension only)
//   farfield  JMax, IMin, IMax, and KMax (the spanwise outer end): FarField
//   root      KMin: Symmetry or InviscidWall (root_bc)
#include <filesystem>
#include <string>
#include <vector>

#include "rotorflow/grid/blade_planform.hpp"
#include "rotorflow/grid/grid_quality.hpp"
#include "rotorflow/grid/structured_grid.hpp"

namespace rotorflow::grid {

enum class BladeTopology { CH, CO };

struct BladeMeshOptions {
  BladeTopology topology = BladeTopology::CH;  // make_blade_mesh dispatches on it
  int wrap = 133;     // nodes in i (odd: one node on the LE, the tip cut folds there)
  int normal = 43;    // nodes in j
  int span = 31;      // nodes on the blade, root cut-out to tip, both included
  int tip_span = 12;  // nodes beyond the tip (cap sections included) to the far field
  int wake_points = 0;           // make_c_mesh: nodes per wake cut side; 0 automatic
  double farfield_chords = 10;   // in-plane far field, reference chords (chord at 0.75 R)
  double farfield_span_chords = 0;  // beyond the tip, reference chords; 0: farfield_chords
  double wall_spacing = 0;   // first cell height, reference chords; 0: make_c_mesh's automatic
  double le_spacing = 0;     // surface spacing at the LE, local chords; 0 automatic
  double te_spacing = 0;     // at the TE, local chords; 0 automatic
  double root_spacing = 0;   // spanwise spacing at the root, reference chords; 0: half the mean
  double tip_spacing = 0;    // spanwise spacing at the tip, reference chords; 0: min(0.1, half the mean)
  int tip_cap_sections = 2;  // sections over which the thickness goes to zero (spaced tip_spacing)
  // Blunt trailing edges are closed over this aft length first (close_trailing_edge):
  // the collapsed tip needs the upper and lower wall nodes to pair up.
  double te_closure_chords = 0.2;
  BcType wall_bc = BcType::InviscidWall;
  // Blend every plane's outer layers (beyond 10 % of the j-line length) into
  // those of the 0.75 R section, so all planes share one far field before twist
  // and offsets (the hyperbolic march places the outer nodes differently for
  // different airfoils and chords). false: each plane keeps its own C-mesh.
  bool farfield_blend = true;
  BcType root_bc = BcType::Symmetry;  // Symmetry or InviscidWall
  // Inboard extension to the hub: hub_span nodes inboard of the root cut-out
  // (cap sections included) down to z = hub_radius (planform unit). 0: none.
  int hub_span = 0;
  double hub_radius = 0;
  // C-O only: ratio lambda of successive fold angles (App. C: dtheta (1 + lambda +
  // ... ) = pi/2); 1: equal angles.
  double co_stretching = 1.0;
  bool check = true;  // check_boundary_coverage and check_cell_volumes (false only to inspect)
};

// Spanwise layout: one entry per k plane.
struct BladeSpanLayout {
  std::vector<double> z;          // span positions
  std::vector<double> radius;     // radius whose planform values the section takes (clamped to the blade)
  std::vector<double> thickness;  // thickness factor: 1 on the blade, -> 0 on the caps, 0 beyond
  int k_root = 0, k_tip = 0;      // planes of the root cut-out and the tip
  int k_wall_begin = 0, k_wall_end = 0;  // the wall patch's k range (closed sections)
  int nk() const { return static_cast<int>(z.size()); }
};

// Throws ConfigError on bad options (named by their case-file keys).
BladeSpanLayout blade_span_layout(const BladePlanform& planform, const BladeMeshOptions& options);

// The C-H mesh, one block named "blade_ch" (wrap x normal x (span + tip_span
// + hub_span)). Throws ConfigError on bad options, GridError if a cell volume
// is non-positive ("block B (i, j, k)") or a face is not covered exactly once.
Grid make_blade_ch_mesh(const BladePlanform& planform, const BladeMeshOptions& options);

// C-O mesh (thesis Appendix C): the C-H planes from the root to the tip, then
// `tip_span` planes that fold the tip plane about its chord line (quaternion
// rotation, Eqs. C.1-C.2) through the mid point of each node and its mirror
// ni-1-i, the upper half by +theta and the lower by -theta, theta -> pi/2, so
// the wall closes as a body of revolution and the last plane (KMax) is folded
// onto itself; Step 2 of App. C spreads the trailing edge (span shift aft of the
// maximum thickness) and the leading edge line. One block "blade_co",
// wrap x normal x (span + tip_span). Patches: wall (JMin airfoil part, all k,
// the tip cap included), wake_cut, farfield (JMax, IMin, IMax), root (KMin),
// tip_fold (KMax: Connection i <-> ni-1-i). farfield_span_chords and hub_span are
// not used (the folded far field is farfield_chords from the tip). Some faces of
// the fold are degenerate (zero area) where nodes coincide: at the folded plane's
// LE and on the collapsed LE/wake lines there (Appendix C's singular lines).
Grid make_blade_co_mesh(const BladePlanform& planform, const BladeMeshOptions& options);

// make_blade_ch_mesh or make_blade_co_mesh by options.topology.
Grid make_blade_mesh(const BladePlanform& planform, const BladeMeshOptions& options);

// The collapse applied to a 2-D section grid (chord units, a make_c_mesh
// C-mesh): on the airfoil part of j = 0 each node i and its mirror ni-1-i move
// towards their mid point so their distance becomes `thickness` times the
// original (0: coincident); the move decays smoothly along each j line over
// `decay_chords` of arc length (zero slope at the wall, so the first cells
// keep their shape).
void collapse_section(Grid& section, double thickness, double decay_chords = 0.5);

// Quality report of a blade mesh: the grid figures plus the first cell height
// (j = 0 -> 1 distance) over the wall patch nodes.
struct BladeMeshQuality {
  GridQuality grid;
  double wall_spacing_min = 0, wall_spacing_max = 0;
  CellLocation wall_spacing_min_at, wall_spacing_max_at;  // node (i, 0, k)
  std::string summary() const;  // a few lines for logs
};
BladeMeshQuality blade_mesh_quality(const Grid& grid);

// Writes `dir`/grid.xyz (PLOT3D, write_plot3d_grid) and `dir`/grid.vts
// (write_vts_grid); returns the VTK file.
std::filesystem::path write_blade_mesh(const std::filesystem::path& dir, const Grid& grid);

}  // namespace rotorflow::grid
