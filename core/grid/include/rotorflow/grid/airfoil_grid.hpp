#pragma once
// The case-file blocks `geometry` and `mesh` of 2-D airfoil cases (DESIGN.md §4)
// and the grid they describe.
//   geometry { type airfoil; airfoil naca0012 }          (naca0012_sharp, naca2412, file)
//   geometry { type airfoil; file sc1095.dat }   (or airfoil file; file ..., or airfoil "file sc1095.dat")
//   mesh { type c_mesh; wrap 257; normal 65; farfield_chords 30; wall_spacing 1e-5 }
//   mesh { type plot3d; file n0012_225-65.p2dfmt; nmf n0012_225-65.nmf }
#include <filesystem>
#include <functional>
#include <string>

#include "rotorflow/core/case_kind.hpp"
#include "rotorflow/grid/airfoil.hpp"
#include "rotorflow/grid/structured_grid.hpp"
#include "rotorflow/sdk/params.hpp"

namespace rotorflow::grid {

// `geometry` block: discriminator `type` with variant `airfoil`: keys
// `airfoil` (string: naca0012 | naca0012_sharp | naca<4 digits> | naca<4 digits>_sharp
// (closed TE) | file) and `file` (path, when airfoil = file; a path may also be given
// directly as `airfoil PATH`), `points` (samples per surface of the analytic section).
BlockSpec geometry_block_spec();

// `mesh` block: discriminator `type`, variants
//   c_mesh: wrap, normal, farfield_chords, wall_spacing, le_spacing, te_spacing,
//           wake_points, te_treatment (base | close), te_base_points, te_closure_chords,
//           wall (inviscid | viscous)
//   plot3d: file (required), nmf (optional; else automatic C-/O-mesh detection),
//           wall (inviscid | viscous, for the automatic detection)
BlockSpec mesh_block_spec();

// Memory of the flow solve on the grid the mesh block describes, estimated
// from its sizes before anything is built (wrap x normal nodes of a C-mesh;
// a PLOT3D file's size bounds its nodes): `bytes_per_node` is the solver's.
MemoryItem mesh_memory_estimate(const Case& c, double bytes_per_node);

using PathResolver = std::function<std::filesystem::path(const std::string&)>;

// The section the geometry block describes (throws ConfigError / IoError).
AirfoilCoordinates airfoil_from_params(const Params& geometry, const PathResolver& resolve);

// The 2-D grid of an airfoil case: a generated C-mesh, or a PLOT3D grid with its
// NMF patches or detected C-mesh patches. `resolve` maps case-file paths (e.g.
// Case::resolve_path). The geometry block is not needed for plot3d meshes (may be
// empty Params). Throws ConfigError / IoError / GridError.
Grid build_airfoil_grid(const Params& geometry, const Params& mesh, const PathResolver& resolve);

}  // namespace rotorflow::grid
