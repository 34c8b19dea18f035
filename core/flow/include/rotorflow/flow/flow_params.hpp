#pragma once
// The flow module's case-file blocks and their translation into solver
// settings: one place where `flow`, `solver` and `output` parameters become
// FlowConditions, SteadySettings, UnsteadySettings and SessionOptions, used by
// every case kind that runs the flow solver (airfoil, airfoil_table, and the
// rotor kinds to come) and tested on its own.
#include "rotorflow/core/case_kind.hpp"
#include "rotorflow/flow/flow_session.hpp"
#include "rotorflow/sdk/params.hpp"

namespace rotorflow::flow {

// Schemas of the `flow`, `solver` and `output` blocks (DESIGN.md §4).
ParamSchema flow_schema();
ParamSchema solver_schema();
ParamSchema output_schema();

// The model blocks every flow case kind has: `flux` (a FluxScheme plugin) and
// `turbulence` (a TurbulenceModel plugin; none for Euler).
BlockSpec flux_block_spec(const std::string& default_plugin);
BlockSpec turbulence_block_spec(const std::string& default_plugin);

// The gas, slip-wall and viscous keys of a `flow` block (gamma, wall_pressure,
// slip_wall, reynolds and the viscous settings), shared by the case kinds whose
// free stream is described differently (the rotor's tip Mach number).
void add_gas_and_viscous_keys(ParamSchema& schema);
void gas_and_viscous_from(const Params& flow, FlowConditions& conditions);

// `flow` block -> free-stream, wall and viscous conditions. flow.reynolds
// present: a viscous run (thin-layer Navier-Stokes); absent: Euler.
FlowConditions flow_conditions_from(const Params& flow);
// `solver` block -> inner implicit scheme, line refresh; `threads` as given.
SessionOptions session_options_from(const Params& solver, int threads);
// `solver` (and `output.every`) -> the steady iteration settings; `checkpoint`
// may be empty (no checkpoints).
SteadySettings steady_settings_from(const Params& solver, const Params& output,
                                    const std::filesystem::path& checkpoint);
// The steady start of a time-accurate run: solver.steady_start iterations.
SteadySettings steady_start_settings_from(const Params& solver);
// `solver` (and `output.every`) -> dual-time settings. ConfigError for
// solver.order other than 1 or 2.
UnsteadySettings unsteady_settings_from(const Params& solver, const Params& output,
                                        const std::filesystem::path& checkpoint);

}  // namespace rotorflow::flow
