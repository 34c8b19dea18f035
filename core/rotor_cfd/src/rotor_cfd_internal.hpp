#pragma once
// What the hover and forward-flight runs of the rotor_cfd kind share.
#include "rotorflow/core/case_kind.hpp"
#include "rotorflow/flow/flow_session.hpp"
#include "rotorflow/grid/structured_grid.hpp"

namespace rotorflow::rotor_cfd {

// The blade grid in solver units (lengths by the reference chord, the chord
// at 0.75 R), at the collective pitch when `pitched` (hover), else at zero
// pitch (the motion pitches it).
struct BladeGrid {
  grid::Grid grid;
  double radius = 0.0;  // R, reference chords
  double chord = 1.0;   // reference chord, reference chords
  double chord_m = 0.0;
  double root_cutout = 0.0;  // r_root / R
};
BladeGrid blade_grid(const Case& c, Progress& progress, bool viscous, bool pitched);

// The `flow` block's conditions with the air at rest (hover; forward flight
// then sets the free stream): coefficients on the tip Mach number, lengths in
// reference chords, moments about the pitch axis.
flow::FlowConditions rotor_flow_conditions(const Params& flow);

// Forward flight (solver.mode unsteady): time-accurate BDF2 with the blade
// pitched, flapped and rotated by its prescribed motion (forward_flight.cpp).
RunStatus run_forward_flight(RunContext& ctx, BladeGrid bg);

}  // namespace rotorflow::rotor_cfd
