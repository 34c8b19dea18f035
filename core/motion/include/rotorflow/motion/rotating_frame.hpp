#pragma once
// A steadily rotating reference frame (a hovering rotor seen from its blade):
// the grid stays fixed in the frame, the flow variables are the absolute
// (inertial) velocity components expressed in the frame's axes. The Euler /
// Navier-Stokes equations then keep their moving-grid form with the grid
// velocity x_t = omega x (x - origin) in the face fluxes plus the momentum
// source rho omega x u (the rotation of the axes the absolute momentum is
// written in); continuity and energy have no source (the kinetic energy of the
// absolute velocity does not depend on the axes). This is the formulation of
// TURNS-class hover codes (e.g. Srinivasan & Baeder, AIAA J. 31(5), 1993); the
// thesis's hover runs use the same blade-fixed frame (Section 3.3).
#include "rotorflow/grid/structured_grid.hpp"
#include "rotorflow/motion/face_geometry.hpp"
#include "rotorflow/motion/vec3.hpp"

namespace rotorflow::motion {

struct RotatingFrame {
  Vec3 omega{0.0, 0.0, 0.0};   // angular velocity, rad per solver time unit
  Vec3 origin{0.0, 0.0, 0.0};  // a point on the rotation axis

  Vec3 velocity_at(const Vec3& x) const { return cross(omega, x - origin); }
};

// Grid flux x_t . S of every face of `b` for the frame velocity x_t = omega x
// (x - origin), in the face order of face_geometry.hpp (core/flow's order).
// Each face is integrated exactly as the two triangles of its o -> o+a+b
// diagonal (the linear field's flux through a plane triangle is its value at
// the centroid times the triangle's area vector). Those triangles tile every
// cell's closed surface, and div(omega x r) = 0, so the outward sum over every
// cell vanishes to round-off: the discrete GCL of a steady rotating grid,
// whatever the cells' shape.
FaceArrays rotating_grid_flux(const grid::Block& b, const RotatingFrame& frame);

}  // namespace rotorflow::motion
