// Grid fluxes of a steadily rotating frame (rotating_frame.hpp): the discrete
// GCL of the fixed grid in the rotating frame (every cell's outward sum zero to
// round-off, div(omega x r) = 0), and consistency with the swept volumes of the
// same grid actually rotated by a small angle (first-order agreement in the
// angle, so a wrong sign or a wrong face order fails).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "rotorflow/motion/rigid_motion.hpp"
#include "rotorflow/motion/rotating_frame.hpp"
#include "test_grids.hpp"

using namespace rotorflow;
using namespace rotorflow::motion;

namespace {

RotatingFrame tilted_frame() {
  RotatingFrame f;
  f.omega = {0.3, -0.7, 0.45};
  f.origin = {0.2, -0.4, 0.1};
  return f;
}

grid::Block rotated(const grid::Block& b, const RotatingFrame& f, double dt) {
  const double w = norm(f.omega);
  const Mat3 r = rotation_matrix((1.0 / w) * f.omega, w * dt);
  grid::Block out = b;
  for (std::size_t n = 0; n < b.x.size(); ++n) {
    const Vec3 x = mul(r, Vec3{b.x[n], b.y[n], b.z[n]} - f.origin) + f.origin;
    out.x[n] = x[0];
    out.y[n] = x[1];
    out.z[n] = x[2];
  }
  return out;
}

}  // namespace

TEST(RotatingFrame, OutwardSumOfEveryCellVanishes) {
  const grid::Grid g = test_grids::curvilinear_grid(13, 9, 7);
  const RotatingFrame f = tilted_frame();
  const FaceArrays gf = rotating_grid_flux(g.blocks[0], f);
  const FaceLayout L(g.blocks[0]);
  const auto sum = outward_sum(L, gf);
  // Scale: |omega| x extent x face area of the largest face.
  double scale = 0.0;
  for (int d = 0; d < 3; ++d)
    for (double v : gf[d]) scale = std::max(scale, std::abs(v));
  ASSERT_GT(scale, 1e-3);
  double worst = 0.0;
  for (double s : sum) worst = std::max(worst, std::abs(s));
  EXPECT_LT(worst, 1e-14 * scale * 100) << "max |outward sum| " << worst << " against face fluxes of " << scale;
}

TEST(RotatingFrame, AgreesWithTheSweptVolumesOfASmallRotation) {
  const grid::Grid g = test_grids::curvilinear_grid(9, 7, 5);
  const RotatingFrame f = tilted_frame();
  const FaceArrays gf = rotating_grid_flux(g.blocks[0], f);
  // Central difference of swept volumes: rotate by -dt/2 and +dt/2, so the
  // swept volume over dt is dt x the rate at the unrotated grid + O(dt^3).
  double err[2] = {0, 0}, scale = 0;
  const double dts[2] = {1e-2, 5e-3};
  for (int s = 0; s < 2; ++s) {
    const FaceArrays sv = swept_volumes(rotated(g.blocks[0], f, -0.5 * dts[s]), rotated(g.blocks[0], f, 0.5 * dts[s]));
    for (int d = 0; d < 3; ++d)
      for (std::size_t i = 0; i < gf[d].size(); ++i) {
        err[s] = std::max(err[s], std::abs(sv[d][i] / dts[s] - gf[d][i]));
        scale = std::max(scale, std::abs(gf[d][i]));
      }
  }
  EXPECT_LT(err[0], 1e-3 * scale);
  // Second order in dt: halving dt quarters the difference (ratio 4 +- 20 %).
  EXPECT_GT(err[0] / err[1], 3.2);
  EXPECT_LT(err[0] / err[1], 4.8);
}

TEST(RotatingFrame, PlaneFaceFluxIsTheCentroidVelocityTimesArea) {
  // A unit cube at y in [2, 3] rotating about the x axis through the origin:
  // omega x r = (0, -w z, w y), integrated by hand over each plane face.
  grid::Grid g = test_grids::curvilinear_grid(2, 2, 2);
  grid::Block& b = g.blocks[0];
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) {
        const std::size_t n = b.node(i, j, k);
        b.x[n] = i;
        b.y[n] = 2.0 + j;  // y in [2, 3]
        b.z[n] = k;
      }
  RotatingFrame f;
  f.omega = {0.5, 0.0, 0.0};
  const FaceArrays gf = rotating_grid_flux(b, f);
  // k faces (normal +z): velocity z-component w y, integral over y in [2,3], x in [0,1] = 0.5 * 2.5.
  EXPECT_NEAR(gf[2][0], 0.5 * 2.5, 1e-15);
  EXPECT_NEAR(gf[2][1], 0.5 * 2.5, 1e-15);
  // j faces (normal +y): velocity y-component -w z, integral over z in [0, 1] = -0.5 * 0.5.
  EXPECT_NEAR(gf[1][0], -0.25, 1e-15);
  // i faces (normal +x): no x velocity.
  EXPECT_NEAR(gf[0][0], 0.0, 1e-15);
}
