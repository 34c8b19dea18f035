#pragma once
// The `airfoil_table` case kind: C81 airfoil tables from 2-D CFD (thesis
// Section 3.1, Table 3.3; Section 3.1.2 for points without a steady state).
//
//   case       { name naca0012_table; kind airfoil_table }
//   geometry   { type airfoil; airfoil naca0012 }
//   mesh       { type c_mesh; wrap 129; normal 33; farfield_chords 20 }
//   flow       { farfield_vortex true }          ; everything but mach, alpha_deg
//   flux       { plugin roe; limiter van_leer }
//   turbulence { plugin none }
//   solver     { cfl 20; max_iterations 1500; residual_drop 8; dt 0.05 }
//   table      { machs 0.3,0.5; alphas_deg -4,0,4,8; airfoil_name NACA0012 }
//
// Every block except `table` is the `airfoil` kind's block of the same name
// (core/flow), taken from airfoil_case_kind() when the kinds are registered, so
// whatever the airfoil solver accepts (Euler today, viscous flow when it gains
// flow.reynolds) works in tables unchanged; only flow.mach and flow.alpha_deg
// (set per point) and solver.mode, solver.steps, solver.steady_start (set by
// the time-accurate fallback) are not accepted. The motion, indicial and gust
// blocks are not part of a table.
//
// Outputs (in --out DIR): table.csv, the C81 file, plots/*_alpha.png (by `rotorflow plot`),
// points/<M.._a..>/ (each point's airfoil outputs and summary.json, and
// unsteady/ for time-averaged points), and summary.json keys points, converged,
// max_iterations, averaged, failed, rerun_refused, rerun_failed, c81_file (null
// when not written), table_csv.
#include "rotorflow/core/case_kind.hpp"

namespace rotorflow {

// Adds the `airfoil_table` kind (REGISTER function of the airfoil_table module).
void register_airfoil_table_case_kinds(CaseKindTable& table);

namespace airfoil_table {
CaseKind airfoil_table_case_kind();
RunStatus run_airfoil_table(RunContext& ctx);
}  // namespace airfoil_table

}  // namespace rotorflow
