#pragma once
// The `airfoil` case kind: steady or time-accurate Euler or thin-layer
// Navier-Stokes flow around a 2-D airfoil or a PLOT3D grid, a thin adapter
// over FlowSession (DESIGN.md §4, §5):
//
//   case       { name naca0012_transonic; kind airfoil }
//   geometry   { type airfoil; airfoil naca0012 }
//   mesh       { type c_mesh; wrap 257; normal 65; farfield_chords 30 }
//   flow       { mach 0.8; alpha_deg 1.25 }
//   flux       { plugin roe; limiter koren }
//   turbulence { plugin none }
//   solver     { mode steady; cfl 20; max_iterations 4000; residual_drop 10 }
//   output     { every 200 }
//
// Outputs: summary keys cl, cd, cm, cd_pressure, cd_friction, iterations,
// residual_drop; history.csv, surface.csv, grid.xyz, solution.q, flow.vts,
// checkpoint.bin (every `output.every` iterations and at the end).
#include "rotorflow/core/case_kind.hpp"
#include "rotorflow/core/progress.hpp"
#include "rotorflow/flow/flow_session.hpp"
#include "rotorflow/grid/structured_grid.hpp"

namespace rotorflow {

// Adds the `airfoil` kind (REGISTER function of the flow module).
void register_flow_case_kinds(CaseKindTable& table);

namespace flow {
// Peak memory of a flow run per grid node (state, residuals, metrics, LU-SGS,
// turbulence, outputs): the max RSS of a thin-layer SA run grows by about
// 540 bytes per node from 129x33 to 513x129 (two node layers); doubled for
// the time levels of unsteady runs and the outputs. `check` and `run` refuse
// grids beyond --max-memory with it before allocating.
inline constexpr double kFlowBytesPerNode = 1024.0;

CaseKind airfoil_case_kind();
RunStatus run_airfoil(RunContext& ctx);

// Shared with the airfoil_table kind (its blocks are the airfoil kind's):
// the grid of the geometry and mesh blocks (Euler runs: no-slip walls of the
// grid become slip walls, said on `progress`; viscous runs need a no-slip
// wall), and the flux and turbulence plugins (ConfigError for a turbulence
// model in an Euler run).
grid::Grid airfoil_case_grid(const Case& c, bool viscous_run, Progress& progress);
FlowModels airfoil_case_models(const Case& c, const Registry& registry, bool viscous_run);
}  // namespace flow

}  // namespace rotorflow
