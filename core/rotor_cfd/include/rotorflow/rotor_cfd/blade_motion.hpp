#pragma once
// The prescribed motion of a rotor blade in forward flight (thesis Section
// 2.2.7): pitch theta_0 + theta_1c cos psi + theta_1s sin psi about the
// blade's pitch axis (the mesh's z axis through the quarter chord, nose-up
// about -z), rigid flap beta_0 + beta_1c cos psi + beta_1s sin psi about the
// hub centre (tip up: about -x), then the shaft rotation psi = Omega t about -y
// (the blade moves towards its leading edge). Blade mesh frame of core/grid's
// blade meshes (x aft, y up, z radial); at t = 0 the blade points along +z.
#include "rotorflow/grid/structured_grid.hpp"
#include "rotorflow/motion/grid_motion.hpp"

namespace rotorflow::rotor_cfd {

struct BladeControls {  // rad
  double theta0 = 0, theta1c = 0, theta1s = 0;
  double beta0 = 0, beta1c = 0, beta1s = 0;
};

// `blade`: the mesh at zero pitch and flap; omega in rad per solver time unit.
motion::GridMotion forward_flight_motion(const grid::Grid& blade, const BladeControls& controls, double omega);

}  // namespace rotorflow::rotor_cfd
