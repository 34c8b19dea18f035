// Sectional airloads of BladeSections against the solver's own integrals on a
// spanwise-uniform flow (a NACA 0012 wing between two symmetry planes, the
// C-H stack of identical sections): every strip's M^2 Cn, M^2 Cc and M^2 Cm
// equal the 2-D coefficients of FlowSolver::forces() (times M^2, resolved in
// the section frame), to round-off; the section frame follows the pitch
// (nose-up rotation moves the trailing edge down); the chordwise pressures of
// a station are the strip's faces, lower surface first; stations outside the
// strips are refused; rotor totals of a known load.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "airfoil_fixture.hpp"
#include "rotorflow/flow/flow_solver.hpp"
#include "rotorflow/grid/extrude.hpp"
#include "rotorflow/rotor_cfd/blade_sections.hpp"
#include "rotorflow/sdk/errors.hpp"

using namespace rotorflow;
using namespace rotorflow::rotor_cfd;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Sections at z = 3 .. 5 (five k planes), pitched nose-up by `pitch_deg`
// about the quarter chord: the blade mesh frame (x aft, y up, z radial).
grid::Grid wing(double pitch_deg) {
  std::vector<grid::Grid> sections;
  std::vector<double> z;
  for (int k = 0; k < 5; ++k) {
    grid::Grid s = flow::fixtures::naca0012_c_mesh(65, 17);
    grid::transform_section(s, 1.0, pitch_deg, 0.25, -0.25, 0.0);  // quarter chord at x = 0
    sections.push_back(s);
    z.push_back(3.0 + 0.5 * k);
  }
  return grid::stack_sections(sections, z);
}

}  // namespace

TEST(BladeSections, StripsOfASpanwiseUniformFlowAreTheTwoDimensionalLoads) {
  const grid::Grid g = wing(0.0);
  flow::FlowConditions fc = flow::fixtures::naca_flow(0.5, 3.0);
  fc.x_ref = 0.0;  // quarter chord
  flow::FlowSolver s(g, fc, flow::fixtures::roe("koren"));
  // A state that depends on (x, y) only, with an asymmetric pressure bump
  // near the section so the loads are not trivial. (Iterating would not do:
  // LU-SGS sweeps break spanwise uniformity until converged.)
  s.set_state([&](double x, double y, double) {
    const double bump = 0.1 * std::exp(-((x - 0.1) * (x - 0.1) + (y - 0.3) * (y - 0.3)) / 0.2);
    return flow::State{1.0, 0.5, 0.02, 0.0, (1.0 + bump) / 1.4};
  });
  s.compute_residual();
  const flow::Forces f = s.forces();
  const BladeSections b(g, s.wall_loads());
  ASSERT_EQ(b.strips().size(), 4u);
  const double m2 = fc.mach * fc.mach;
  // The chord frame of the unpitched wing is the body axes: Cn = cy, Cc = cx.
  ASSERT_GT(std::abs(f.cy), 1e-3);
  for (const StripLoad& st : b.strips()) {
    EXPECT_NEAR(st.frame.chord, 1.0, 1e-12);
    EXPECT_NEAR(st.frame.quarter_chord[0], 0.0, 1e-12);
    EXPECT_NEAR(st.m2cn, m2 * f.cy, 1e-10 * std::abs(m2 * f.cy));
    EXPECT_NEAR(st.m2cc, m2 * f.cx, 1e-9 * std::abs(m2 * f.cy));
    EXPECT_NEAR(st.m2cm, m2 * f.cm, 1e-9 * std::abs(m2 * f.cy));
  }
  // Stations: interpolation between strip centres (3.25 .. 4.75); outside refused.
  const auto at = b.at({3.25, 4.0, 4.75}, "output.stations");
  for (const auto& a : at) EXPECT_NEAR(a.m2cn, m2 * f.cy, 1e-10 * std::abs(m2 * f.cy));
  EXPECT_THROW(b.at({3.1}, "output.stations"), ConfigError);
  EXPECT_THROW(b.at({4.9}, "output.stations"), ConfigError);
  // Pressures: one value per wall face of the row, lower then upper, x/c in [0, 1].
  const auto cp = b.pressures(4.0, s.surface(), "output.stations");
  ASSERT_EQ(cp.size(), static_cast<std::size_t>(b.strips()[0].faces));
  EXPECT_FALSE(cp.front().upper);
  EXPECT_TRUE(cp.back().upper);
  for (const auto& p : cp) {
    EXPECT_GT(p.x_c, -1e-9);
    EXPECT_LT(p.x_c, 1.0 + 1e-9);
  }
}

TEST(BladeSections, FrameFollowsThePitch) {
  const double pitch = 10.0;
  const grid::Grid g = wing(pitch);
  flow::FlowConditions fc = flow::fixtures::naca_flow(0.5, 0.0);
  flow::FlowSolver s(g, fc, flow::fixtures::roe("first_order"));
  s.compute_residual();
  const BladeSections b(g, s.wall_loads());
  for (const StripLoad& st : b.strips()) {
    EXPECT_NEAR(st.frame.chord_dir[0], std::cos(pitch * kDeg), 1e-12);
    EXPECT_NEAR(st.frame.chord_dir[1], -std::sin(pitch * kDeg), 1e-12);  // nose up: trailing edge down
    EXPECT_NEAR(st.frame.normal_dir[0], std::sin(pitch * kDeg), 1e-12);
    EXPECT_NEAR(st.frame.normal_dir[1], std::cos(pitch * kDeg), 1e-12);
    EXPECT_NEAR(st.frame.quarter_chord[0], 0.0, 1e-12);
    EXPECT_NEAR(st.frame.quarter_chord[1], 0.0, 1e-12);
  }
}

TEST(RotorTotals, ThrustTorqueAndCoefficientsOfAKnownLoad) {
  // One face at radius 4 carrying thrust 2 (+y) and drag 0.5 (+x, against the
  // blade's motion towards -x for rotation about -y): two blades, R = 5, c = 1,
  // tip Mach 0.4.
  flow::WallFaceLoad w{};
  w.x = 0.0;
  w.y = 0.0;
  w.z = 4.0;
  w.fx = 0.5;
  w.fy = 2.0;
  w.fz = 0.0;
  const RotorTotals t = rotor_totals({w}, 2, 5.0, 1.0, 0.4, {0.0, -1.0, 0.0}, {0.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(t.thrust, 4.0);
  EXPECT_DOUBLE_EQ(t.torque, 2.0 * 4.0 * 0.5);
  const double area = std::numbers::pi * 25.0, v2 = 0.16;
  EXPECT_DOUBLE_EQ(t.ct, 4.0 / (area * v2));
  EXPECT_DOUBLE_EQ(t.cq, 4.0 / (area * v2 * 5.0));
  EXPECT_DOUBLE_EQ(t.ct_sigma, t.ct / (2.0 / (std::numbers::pi * 5.0)));
  EXPECT_DOUBLE_EQ(t.figure_of_merit, std::pow(t.ct, 1.5) / (std::sqrt(2.0) * t.cq));
}
