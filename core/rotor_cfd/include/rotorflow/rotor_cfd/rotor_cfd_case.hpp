#pragma once
// The `rotor_cfd` case kind (issue "3-D rotor blade CFD"): Euler or thin-layer
// Navier-Stokes flow around one blade of a rotor on a C-H or C-O blade mesh
// made from the planform (core/grid blade meshes).
//
//   case       { name caradonna_tung_8deg; kind rotor_cfd }
//   blade      { planform caradonna_tung; root_cutout 0.2 }
//   mesh       { type blade_ch; wrap 97; normal 33; span 25; tip_span 10 }
//   rotor      { blades 2; collective_deg 8 }
//   flow       { tip_mach 0.439 }
//   flux       { plugin roe; limiter koren }
//   solver     { cfl 20; max_iterations 3000; residual_drop 4 }
//   output     { stations "0.50 0.68 0.80 0.89 0.96" }
//
// Hover is a steady problem in the blade's rotating frame (FlowSolver::
// set_rotating_frame: absolute velocity, grid fluxes of omega x r, the source
// rho omega x u), marched in pseudo-time with local time steps; the blade is
// one of `blades` identical ones, the others enter only through CT, CQ and,
// with `inflow { model wake }`, through the wake model's induced velocity
// (field velocity approach). Forward flight (solver.mode unsteady,
// revolutions, dpsi_deg; cyclic pitch and rigid flap in the rotor block, mu
// and alpha_s_deg in the flow block) is time-accurate on the moving mesh
// (forward_flight.cpp); airloads.csv then has every step.
//
// Outputs: summary keys ct, cq, ct_sigma, figure_of_merit, iterations,
// residual_drop, cells, stations; history.csv (iteration, time, residual,
// residual_drop, cfl, ct, cq), sections.csv (r_R, x_c, surface, cp on the local
// speed Omega r), airloads.csv (r_R, psi_deg, M2cn, M2cm, M2cc), strips.csv
// (every spanwise strip), surface.csv, grid.xyz, solution.q, flow.vts,
// checkpoint.bin.
#include "rotorflow/core/case_kind.hpp"

namespace rotorflow {

// Adds the `rotor_cfd` kind (REGISTER function of the rotor_cfd module).
void register_rotor_cfd_case_kinds(CaseKindTable& table);

namespace rotor_cfd {
CaseKind rotor_cfd_case_kind();
RunStatus run_rotor_cfd(RunContext& ctx);
}  // namespace rotor_cfd

}  // namespace rotorflow
