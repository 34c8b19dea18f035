#pragma once
// Wake inflow of a hovering blade by the field velocity approach (thesis
// Section 2.2.6; issue "3-D rotor blade CFD" item 3): the bound circulation of
// the CFD blade's spanwise strips (Kutta-Joukowski on the rotational speed,
// Gamma = thrust per span / (rho Omega r)) drives a WakeModel plugin (e.g.
// prescribed_wake, Landgrebe); the velocity its filaments induce, without the
// part of the blade's own wake younger than `skip_age_deg` (resolved by the
// grid; the thesis: 30 deg), enters every face's grid flux.
//
// Frames. The wake model works in the lifting line's hub frame (lengths by R,
// velocities by Omega R; shaft +z, counter-clockwise from above, blade 0 along
// +x at psi = 0). The blade mesh frame (x aft, y up, z radial, rotation about
// -y) turns clockwise seen from +y: it is the mirror image of that rotor. A
// mirrored rotor's flow is the mirror image of the flow, so the wake is
// computed for the counter-clockwise rotor and its velocity (a polar vector)
// mirrored back: hub (x, y, z) = (z_b, -x_b, y_b) / R, blade velocity
// (u, v, w)_b = (-v_h, w_h, u_h) Omega R.
#include <memory>
#include <vector>

#include "rotorflow/motion/gcl_time_metrics.hpp"
#include "rotorflow/rotor_cfd/blade_sections.hpp"
#include "rotorflow/sdk/wake_inducer.hpp"
#include "rotorflow/sdk/wake_model.hpp"

namespace rotorflow::rotor_cfd {

struct HoverWakeSettings {
  double skip_age_deg = 30.0;  // own-blade wake left to the grid
  double relaxation = 0.5;     // of the circulation handed to the wake
};

class HoverWakeInflow {
 public:
  // `base`: blades, root cut-out, solidity, viscosity of the rotor (its
  // circulation is replaced by every update). radius: R in grid units;
  // tip_mach: Omega R / a_inf.
  HoverWakeInflow(std::shared_ptr<WakeModel> model, std::shared_ptr<WakeInducer> inducer, RotorWakeInput base,
                  double radius, double tip_mach, HoverWakeSettings settings);

  // Gamma / (Omega R^2) of the strips on the blade (r <= R), from the thrust
  // per span of each strip.
  BladeCirculation circulation(const std::vector<StripLoad>& strips) const;
  // New wake geometry from the strips' circulation, relaxed against the last.
  // Returns the Kutta-Joukowski CT of the circulation handed to the wake.
  double update(const std::vector<StripLoad>& strips);
  bool ready() const { return has_wake_; }
  int updates() const { return updates_; }
  const WakeSolution& solution() const { return wake_; }

  // The induced velocity at blade-frame points (solver units), for
  // FlowSolver::set_rotating_frame. Requires ready().
  motion::FieldVelocity field() const;

 private:
  std::shared_ptr<WakeModel> model_;
  std::shared_ptr<WakeInducer> inducer_;
  RotorWakeInput input_;
  double radius_, tip_mach_;
  HoverWakeSettings settings_;
  WakeSolution wake_;
  bool has_wake_ = false;
  int updates_ = 0;
};

}  // namespace rotorflow::rotor_cfd
