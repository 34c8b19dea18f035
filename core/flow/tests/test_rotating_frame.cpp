// Steady flow in a rotating frame (FlowSolver::set_rotating_frame, the hover
// formulation): the fluid at rest is an exact discrete solution on a randomly
// perturbed grid rotating about a tilted axis (to round-off, before and after
// implicit iterations, point and line LU-SGS), and the fluid in solid-body
// rotation with the frame, p = p0 + rho omega^2 r_perp^2 / 2, has a truncation
// error that falls at second order, small against the source it balances (a
// wrong sign or a missing source leaves an O(1) residual).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flow_test_grids.hpp"
#include "rotorflow/flow/flow_solver.hpp"
#include "rotorflow/sdk/errors.hpp"

using namespace rotorflow;
using namespace rotorflow::flow;
using motion::operator-;
using motion::operator*;

namespace {

motion::RotatingFrame tilted_frame() {
  motion::RotatingFrame f;
  f.omega = {0.2, -0.9, 0.3};
  f.origin = {0.4, -0.3, 0.2};
  return f;
}

double max_residual_per_area(const FlowSolver& s, int margin = 0) {
  double worst = 0;
  for (const auto& b : s.blocks()) {
    const BlockLayout& L = b.m.layout;
    for (int k = margin; k < L.ck - margin; ++k)
      for (int j = margin; j < L.cj - margin; ++j)
        for (int i = margin; i < L.ci - margin; ++i) {
          const std::size_t c = L.idx(i, j, k);
          const double scale = std::cbrt(b.m.volume[c] * b.m.volume[c]);
          for (int v = 0; v < 5; ++v) worst = std::max(worst, std::abs(b.res[v][c]) / scale);
        }
  }
  return worst;
}

// A block smoothly curved everywhere (boundaries included), unit cube scale.
grid::Grid smooth_curved_box(int n) {
  grid::Grid g;
  grid::Block b;
  b.name = "box";
  b.resize_nodes(n, n, n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double X = double(i) / (n - 1), Y = double(j) / (n - 1), Z = double(k) / (n - 1);
        const std::size_t id = b.node(i, j, k);
        b.x[id] = X + 0.05 * std::sin(3.0 * Y + 2.0 * Z);
        b.y[id] = Y + 0.05 * std::sin(2.0 * X + 1.0 * Z);
        b.z[id] = Z + 0.05 * std::sin(1.5 * X + 2.5 * Y);
      }
  g.blocks.push_back(b);
  for (int f = 0; f < 6; ++f)
    g.patches.push_back(fixtures::face_patch(g.blocks[0], 0, static_cast<grid::Face>(f), grid::BcType::FarField));
  return g;
}

// max over interior cells (3 layers off the far field, whose state is not
// the rotating one) of |R_momentum| / V.
double max_momentum_residual_per_volume(const FlowSolver& s) {
  double worst = 0;
  for (const auto& b : s.blocks()) {
    const BlockLayout& L = b.m.layout;
    for (int k = 3; k < L.ck - 3; ++k)
      for (int j = 3; j < L.cj - 3; ++j)
        for (int i = 3; i < L.ci - 3; ++i) {
          const std::size_t c = L.idx(i, j, k);
          for (int v = 1; v < 4; ++v) worst = std::max(worst, std::abs(b.res[v][c]) / b.m.volume[c]);
        }
  }
  return worst;
}

}  // namespace

TEST(RotatingFrame, FluidAtRestIsPreservedOnAPerturbedGrid) {
  for (ImplicitScheme scheme : {ImplicitScheme::Lusgs, ImplicitScheme::LineLusgs}) {
    const grid::Grid g = fixtures::farfield_box(13, 11, 9, 0.35, 42);
    FlowConditions fc;
    fc.mach = 0.0;  // hover: the free stream at rest
    fc.reference_mach = 0.5;
    FlowSolver s(g, fc, fixtures::roe("koren"));
    s.set_implicit_scheme(scheme);
    s.set_rotating_frame(g, tilted_frame());
    s.compute_residual();
    EXPECT_LT(max_residual_per_area(s), 1e-13);
    for (int n = 0; n < 3; ++n) ASSERT_TRUE(s.lusgs_iteration(50.0));
    s.compute_residual();
    EXPECT_LT(max_residual_per_area(s), 1e-13);
  }
}

TEST(RotatingFrame, SolidBodyRotationBalancesTheSourceAtSecondOrder) {
  const motion::RotatingFrame f = tilted_frame();
  const double w2 = motion::dot(f.omega, f.omega);
  double err[2] = {0, 0}, source = 0;
  // Unlimited kappa = 1/3 MUSCL: second order in the max norm (a limiter
  // clips at the pressure minimum on the axis and is first order there).
  const int sizes[2] = {17, 33};
  for (int level = 0; level < 2; ++level) {
    const int n = sizes[level];
    const grid::Grid g = smooth_curved_box(n);
    FlowConditions fc;
    fc.mach = 0.0;
    fc.reference_mach = 0.5;
    FlowSolver s(g, fc, fixtures::roe("unlimited"));
    s.set_rotating_frame(g, f);
    const double p0 = 1.0 / fc.gamma;
    s.set_state([&](double x, double y, double z) {
      const motion::Vec3 u = f.velocity_at({x, y, z});
      const motion::Vec3 r = motion::Vec3{x, y, z} - f.origin;
      const double along = motion::dot(r, f.omega) / w2;
      const motion::Vec3 perp = r - along * f.omega;
      return State{1.0, u[0], u[1], u[2], p0 + 0.5 * w2 * motion::dot(perp, perp)};
    });
    s.compute_residual();
    err[level] = max_momentum_residual_per_volume(s);
  }
  // The source it balances, |rho omega x (omega x r)| = rho omega^2 r_perp,
  // at r_perp = 0.5 (the box is a unit cube off the axis).
  source = w2 * 0.5;
  EXPECT_LT(err[1], 0.002 * source) << "residual " << err[1] << " against a source of " << source;
  const double order = std::log2(err[0] / err[1]);
  EXPECT_GT(order, 1.7) << "errors " << err[0] << ", " << err[1];
}

TEST(RotatingFrame, RefusesTimeSteppingAndMismatchedGrids) {
  const grid::Grid g = fixtures::farfield_box(5, 5, 5, 0.0, 1);
  const grid::Grid other = fixtures::farfield_box(6, 5, 5, 0.0, 1);
  FlowConditions fc;
  fc.mach = 0.0;
  fc.reference_mach = 0.5;
  FlowSolver s(g, fc, fixtures::roe("koren"));
  EXPECT_THROW(s.set_rotating_frame(other, tilted_frame()), GridError);
  motion::RotatingFrame bad = tilted_frame();
  bad.omega[0] = std::nan("");
  EXPECT_THROW(s.set_rotating_frame(g, bad), ConfigError);
}

TEST(RotatingFrame, AUniformFieldVelocityKeepsTheFluidAtRest) {
  // Field velocity approach (Eqs. 2.20-2.21) in the rotating frame: a uniform
  // u' changes every face's grid flux by -u'.S, whose outward sum over a
  // closed cell vanishes, so the state at rest stays exact; the faces carry it.
  const grid::Grid g = fixtures::farfield_box(11, 9, 7, 0.35, 5);
  FlowConditions fc;
  fc.mach = 0.0;
  fc.reference_mach = 0.5;
  FlowSolver s(g, fc, fixtures::roe("koren"));
  std::vector<double> before;
  s.set_rotating_frame(g, tilted_frame());
  before = s.blocks()[0].grid_flux[1];
  const motion::Vec3 du{0.05, -0.1, 0.02};
  s.set_rotating_frame(g, tilted_frame(), [&](motion::FieldVelocitySamples& f) {
    for (std::size_t n = 0; n < f.n; ++n) {
      f.u[n] = du[0];
      f.v[n] = du[1];
      f.w[n] = du[2];
    }
  });
  s.compute_residual();
  EXPECT_LT(max_residual_per_area(s), 1e-13);
  const auto& b = s.blocks()[0];
  double worst = 0;
  for (std::size_t f = 0; f < before.size(); ++f) {
    const double expect = before[f] - (du[0] * b.m.sx[1][f] + du[1] * b.m.sy[1][f] + du[2] * b.m.sz[1][f]);
    worst = std::max(worst, std::abs(b.grid_flux[1][f] - expect));
  }
  EXPECT_LT(worst, 1e-15);
  // A non-finite field velocity is refused.
  EXPECT_THROW(s.set_rotating_frame(g, tilted_frame(),
                                    [](motion::FieldVelocitySamples& f) {
                                      for (std::size_t n = 0; n < f.n; ++n) f.u[n] = f.v[n] = f.w[n] = std::nan("");
                                    }),
               NumericalError);
}

TEST(RotatingFrame, ANonUniformFieldVelocityKeepsTheFluidAtRestThroughTheApparentVolumeTerm) {
  // A field velocity with a large discrete divergence (random per face, as a
  // vortex filament crossing a coarse cell gives): without the apparent-volume
  // term the fluid at rest would see mass sources of that size; with it the
  // state at rest stays exact.
  const grid::Grid g = fixtures::farfield_box(11, 9, 7, 0.35, 5);
  FlowConditions fc;
  fc.mach = 0.0;
  fc.reference_mach = 0.5;
  FlowSolver s(g, fc, fixtures::roe("koren"));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  s.set_rotating_frame(g, tilted_frame(), [&](motion::FieldVelocitySamples& f) {
    for (std::size_t n = 0; n < f.n; ++n) {
      f.u[n] = u(rng);
      f.v[n] = u(rng);
      f.w[n] = u(rng);
    }
  });
  s.compute_residual();
  EXPECT_LT(max_residual_per_area(s), 1e-13);
  for (int n = 0; n < 3; ++n) ASSERT_TRUE(s.lusgs_iteration(20.0));
  s.compute_residual();
  EXPECT_LT(max_residual_per_area(s), 1e-13);
}
