// Free-stream preservation (GCL, thesis Section 2.2.3): a uniform flow is an
// exact discrete solution on a randomly perturbed curvilinear 3-D grid.
#include <gtest/gtest.h>

#include <cmath>

#include "flow_test_grids.hpp"
#include "rotorflow/flow/flow_solver.hpp"

using namespace rotorflow;
using namespace rotorflow::flow;

namespace {
// max |R| over cells relative to the flux of one face, |F| ~ (rho a^2) |S|.
double relative_residual(const FlowSolver& s) {
  double worst = 0;
  for (const auto& b : s.blocks()) {
    const BlockLayout& L = b.m.layout;
    for (int k = 0; k < L.ck; ++k)
      for (int j = 0; j < L.cj; ++j)
        for (int i = 0; i < L.ci; ++i) {
          const std::size_t c = L.idx(i, j, k);
          const double scale = std::cbrt(b.m.volume[c] * b.m.volume[c]);  // ~ face area
          for (int v = 0; v < 5; ++v) worst = std::max(worst, std::abs(b.res[v][c]) / scale);
        }
  }
  return worst;
}
}  // namespace

TEST(FreeStream, PreservedOnRandomlyPerturbed3dGrid) {
  for (const char* lim : {"koren", "first_order"}) {
    const grid::Grid g = fixtures::farfield_box(13, 11, 9, 0.35, 42);
    FlowConditions fc;
    fc.mach = 0.8;
    fc.alpha_deg = 3.0;
    FlowSolver s(g, fc, fixtures::roe(lim));
    s.compute_residual();
    EXPECT_LT(relative_residual(s), 1e-12) << lim;
    // And it stays uniform over implicit iterations.
    for (int n = 0; n < 3; ++n) ASSERT_TRUE(s.lusgs_iteration(50.0));
    s.compute_residual();
    EXPECT_LT(relative_residual(s), 1e-12) << lim;
  }
}

TEST(FreeStream, SensitiveToAnOpenCell) {
  // The check above must be able to fail: a non-uniform state gives O(1) residuals.
  const grid::Grid g = fixtures::farfield_box(9, 9, 9, 0.3, 3);
  FlowConditions fc;
  fc.mach = 0.5;
  FlowSolver s(g, fc, fixtures::roe("koren"));
  s.set_state([&](double x, double y, double) {
    return State{1.0 + 0.1 * std::sin(6 * x), 0.5, 0.0, 0.0, 1.0 / 1.4};
  });
  s.compute_residual();
  EXPECT_GT(relative_residual(s), 1e-3);
}

#include "airfoil_fixture.hpp"
#include "rotorflow/grid/extrude.hpp"

TEST(FreeStream, PreservedOnPerturbedExtrudedCMeshWithWakeCutAndPeriodicSpan) {
  // The C-mesh's wake cut (self-connection, reversed donor) and the periodic
  // span faces must not disturb a uniform flow either. The wall is made a far
  // field so that the uniform flow is the exact solution.
  grid::Grid g = grid::extrude(fixtures::naca0012_c_mesh(65, 17), 5, 0.5, true);
  grid::perturb_nodes(g, 0.3, grid::Perturbation::Rough, 9);
  for (auto& p : g.patches)
    if (p.type == grid::BcType::InviscidWall) p.type = grid::BcType::FarField;
  FlowConditions fc;
  fc.mach = 0.7;
  fc.alpha_deg = 4;
  FlowSolver s(g, fc, fixtures::roe("koren"));
  s.compute_residual();
  EXPECT_LT(relative_residual(s), 1e-12);
}

TEST(FreeStream, OpenWallCarriesNoForce) {
  // A flat plate (the JMin face an inviscid wall, the rest far field) in a
  // uniform stream along it: the wall pressure is p_inf everywhere, so force
  // and moment vanish. An open surface's area vectors do not sum to zero, so
  // integrating p instead of p - p_inf gives CL = -p_inf / q_inf = -35.7 at M 0.2.
  grid::Grid g;
  g.blocks.push_back(fixtures::box_block(9, 7, 5, 1.0, 0.8, 0.6, 0.0, 1));
  for (int f = 0; f < 6; ++f)
    g.patches.push_back(fixtures::face_patch(g.blocks[0], 0, static_cast<grid::Face>(f),
                                             f == static_cast<int>(grid::Face::JMin) ? grid::BcType::InviscidWall
                                                                                     : grid::BcType::FarField));
  for (auto wall : {FlowConditions::WallPressure::Flux, FlowConditions::WallPressure::Extrapolated}) {
    FlowConditions fc;
    fc.mach = 0.2;
    fc.wall_pressure = wall;
    FlowSolver s(g, fc, fixtures::roe("koren"));
    s.compute_residual();
    const Forces f = s.forces();
    EXPECT_NEAR(f.cl, 0.0, 1e-12);
    EXPECT_NEAR(f.cd, 0.0, 1e-12);
    EXPECT_NEAR(f.cm, 0.0, 1e-12);
  }
}
