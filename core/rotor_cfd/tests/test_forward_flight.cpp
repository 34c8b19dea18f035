// The moving blade mesh of forward flight keeps a uniform flow uniform (the
// GCL of core/motion on the rotor's motion): the Caradonna-Tung C-H mesh with
// every wall and the root plane made far field, pitched by a collective plus
// cyclic, rigidly flapped and rotated about the shaft by the kind's own
// forward_flight_motion, in a free stream of mu Omega R at a shaft
// tilt; BDF2 steps of 5 deg of azimuth: the residual R*/V of every step's
// first subiteration stays at round-off. A grid flux without the GCL (the
// swept volumes replaced by the face velocity times the new area) leaves
// O(dt) residuals, which is what the other motion tests show.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flow_test_grids.hpp"
#include "rotorflow/flow/flow_session.hpp"
#include "rotorflow/grid/blade_mesh.hpp"
#include "rotorflow/grid/blade_planform.hpp"
#include "rotorflow/motion/grid_motion.hpp"
#include "rotorflow/rotor_cfd/blade_motion.hpp"

using namespace rotorflow;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace

TEST(ForwardFlight, UniformFlowStaysUniformOnThePitchingFlappingRotatingBladeMesh) {
  const grid::BladePlanform planform = grid::caradonna_tung_planform(0.2286);
  grid::BladeMeshOptions o;
  o.wrap = 49;
  o.normal = 11;
  o.span = 7;
  o.tip_span = 4;
  o.farfield_chords = 5;
  grid::Grid g = grid::make_blade_ch_mesh(planform, o);
  const double c = planform.reference_chord();
  for (auto& b : g.blocks)
    for (std::size_t n = 0; n < b.node_count(); ++n) {
      b.x[n] /= c;
      b.y[n] /= c;
      b.z[n] /= c;
    }
  for (auto& p : g.patches)
    if (p.type == grid::BcType::InviscidWall || p.type == grid::BcType::Symmetry) p.type = grid::BcType::FarField;
  const double tip_mach = 0.6, radius = planform.radius / c, omega = tip_mach / radius;
  rotor_cfd::BladeControls bc;
  bc.theta0 = 10 * kDeg;
  bc.theta1c = 3 * kDeg;
  bc.theta1s = -7 * kDeg;
  bc.beta0 = 2 * kDeg;
  bc.beta1c = -1 * kDeg;
  bc.beta1s = 1.5 * kDeg;
  const motion::GridMotion gm = rotor_cfd::forward_flight_motion(g, bc, omega);
  flow::FlowConditions fc;
  fc.mach = 0.35 * tip_mach;
  fc.direction = std::array<double, 3>{0.0, -std::sin(-5 * kDeg), std::cos(-5 * kDeg)};
  fc.reference_mach = tip_mach;
  flow::FlowSession s(gm.grid_at(0.0), fc, {flow::fixtures::roe("koren"), nullptr});
  s.set_motion(gm);
  flow::UnsteadySettings us;
  us.dt = 5 * kDeg / omega;
  us.steps = 6;
  us.subiterations = 2;
  s.start_unsteady(us);
  double worst = 0;
  for (int n = 0; n < us.steps; ++n) {
    const flow::StepRecord r = s.advance();
    worst = std::max(worst, r.residual_first);
  }
  // R*/V of a uniform state: round-off of (rho a) / (grid length), here ~1e-13.
  EXPECT_LT(worst, 1e-11) << "largest first-subiteration residual " << worst;
}
