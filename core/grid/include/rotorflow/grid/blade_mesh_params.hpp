#pragma once
// Case-file blocks of a blade mesh, for a `rotor_cfd` case kind:
//
//   blade { planform uh60a; tables ../shared/data/uh60a; airfoils ../shared/data/airfoils }
//   blade { planform caradonna_tung; root_cutout 0.2 }
//   blade { planform rectangular; radius 1.143; chord 0.1905; root_cutout 0.2; airfoil naca0012 }
//   mesh  { type blade_ch; wrap 133; normal 43; span 31; tip_span 12; farfield_chords 10;
//           wall_spacing 2e-3 }
//
// Keys, defaults and units are declared in the schemas below (`rotorflow
// describe` prints them); core/grid/README.md lists them.
#include "rotorflow/core/case_kind.hpp"
#include "rotorflow/grid/airfoil_grid.hpp"
#include "rotorflow/grid/blade_mesh.hpp"
#include "rotorflow/sdk/params.hpp"

namespace rotorflow::grid {

// `blade` block: `planform` (uh60a = tables | caradonna_tung | rectangular) and
// the keys of each.
BlockSpec blade_block_spec();

// `mesh` block of a blade: discriminator `type`, variant blade_ch.
BlockSpec blade_mesh_block_spec();

// The planform a validated `blade` block describes; paths through `resolve`
// (e.g. Case::resolve_path). Throws ConfigError (and the table readers' errors).
BladePlanform planform_from_params(const Params& blade, const PathResolver& resolve);

// The options a validated `mesh { type blade_ch ... }` block describes.
BladeMeshOptions blade_mesh_options_from_params(const Params& mesh);

}  // namespace rotorflow::grid
