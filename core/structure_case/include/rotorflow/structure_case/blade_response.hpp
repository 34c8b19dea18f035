#pragma once
// Case kind `blade_response` (issue 8): the periodic response of a rotor blade
// to prescribed or response-dependent airloads (finite element in time), with
// the sectional loads by force summation and the hub loads of N_b blades.
//
//   case      { kind blade_response }
//   structure { plugin full_beam | flap_torsion; elements 20; response_modes 8 }
//   blade     { ... as blade_frequencies }
//   rotor     { omega_rad_s 27; root articulated; hinge_offset 0.381; blades 4 }
//   airloads  { type harmonic; frame undeformed | deformed | deformed_section;
//               force_summation full | linear; azimuths 72; span uniform | linear;
//               normal_cos "400 0 50"; normal_sin "0 80"; chord_cos ...;
//               moment_cos ... }                       (N/m, N m/m; harmonics 0, 1, 2, ...)
//         or  { type quasi_steady; density 1.225; chord 0.53; lift_slope 5.73;
//               cd0 0.008; inflow_ratio 0.05; advance_ratio 0.1;
//               theta0_deg 8; theta1c_deg 0; theta1s_deg -2 }
//
// `quasi_steady` is the simplified strip theory of thesis Eq. 2.42 with a
// linear lift curve and a constant drag (c0 = a theta, c1 = a, d0 = cd0,
// d1 = d2 = 0), U_T = Omega r + mu Omega R sin psi, U_P = lambda Omega R + w_dot
// + mu Omega R w' cos psi, theta = controls + built-in twist + elastic twist:
// it depends on the blade response and is solved inside the Newton iteration
// of the finite element in time (aerodynamic flap damping). No inflow model,
// no unsteady or stall aerodynamics: a test load, not a rotor aerodynamics model.
//
// Outputs: response.csv (u, v, w, phi, v', w' over r and psi),
// sectional_loads.csv (force summation and curvature method over r and psi),
// root_loads.csv, hub_loads.csv (fixed frame) and hub_harmonics.csv,
// (plots by `rotorflow plot`: hub_loads.png, root_moments.png); summary.json: hub_mean, hub_vibratory (amplitudes at
// N_b/rev), hub_filter_leak, root_loads_mean, tip_flap_harmonics_m,
// newton_iterations, frequencies_per_rev, mode_labels and,
// for quasi_steady, lock_number.
#include "rotorflow/structure_case/blade_frequencies.hpp"
