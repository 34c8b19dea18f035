// The moving blade mesh of forward flight keeps a uniform flow uniform (the
// GCL of core/motion on the rotor's motion): the Caradonna-Tung C-H mesh with
// every wall and the root plane made far field, pitched by a collective plus
// cyclic, rigidly flapped and rotated about the shaft exactly as
// forward_flight.cpp moves it, in a free stream of mu Omega R at a shaft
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

using namespace rotorflow;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

motion::PitchMotion harmonic(double mean, double c, double s, double omega, const motion::Vec3& axis) {
  motion::PitchMotion m;
  m.mean = mean;
  m.amplitude = std::hypot(c, s);
  m.phase = std::atan2(c, s);
  m.omega = omega;
  m.pivot = {0, 0, 0};
  m.nose_up_axis = axis;
  return m;
}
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
  motion::GridMotion gm(g);
  gm.add_rigid(harmonic(10 * kDeg, 3 * kDeg, -7 * kDeg, omega, {0, 0, -1}));
  gm.add_rigid(harmonic(2 * kDeg, -1 * kDeg, 1.5 * kDeg, omega, {-1, 0, 0}));
  motion::AxisRotation shaft;
  shaft.axis = {0, -1, 0};
  shaft.rate = omega;
  gm.add_rigid(shaft);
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
