#pragma once
// Sectional airloads and surface pressures of a blade from the flow solver's
// wall faces (issue "3-D rotor blade CFD", item 4; thesis Section 3.3).
//
// The blade mesh frame (core/grid blade meshes): x chordwise (aft), y normal
// to the blade's chord plane (up, the thrust direction), z radial (span).
// The blade wall is the j = 0 face of a C-H block; the wall faces of one
// spanwise row k form a strip r_lo(k) < r < r_hi(k), whose section geometry
// (leading edge, trailing edge, quarter chord, chord) comes from the wall
// nodes of its two k planes. Loads are per unit span of each strip, and
// stations between strip centres are linearly interpolated. Faces of walls
// normal to k (a capped tip) belong to the nearest strip.
#include <array>
#include <string>
#include <vector>

#include "rotorflow/flow/flow_state.hpp"
#include "rotorflow/grid/structured_grid.hpp"
#include "rotorflow/motion/vec3.hpp"

namespace rotorflow::rotor_cfd {

using motion::Vec3;

struct SectionFrame {
  Vec3 leading_edge{}, trailing_edge{}, quarter_chord{};
  double chord = 0.0;
  Vec3 chord_dir{};   // leading edge -> trailing edge (unit)
  Vec3 normal_dir{};  // span x chord (unit): up for a blade at positive pitch
  Vec3 span_dir{0.0, 0.0, 1.0};
};

struct StripLoad {
  int block = 0, k = 0;
  double r_lo = 0.0, r_hi = 0.0;  // radii of the strip's k planes (grid units)
  double r() const { return 0.5 * (r_lo + r_hi); }
  SectionFrame frame;
  // Per unit span, rho_inf a_inf^2 (grid length): the force, its normal and
  // chordwise (aft positive) components, the moment about the quarter chord
  // (nose-up positive).
  Vec3 force{};
  double normal = 0.0, chordwise = 0.0, moment = 0.0;
  // M^2 Cn = normal / (rho a^2 c / 2), M^2 Cc, M^2 Cm (c: the strip's chord).
  double m2cn = 0.0, m2cc = 0.0, m2cm = 0.0;
  int faces = 0;
};

struct StationLoad {
  double r = 0.0;
  double m2cn = 0.0, m2cc = 0.0, m2cm = 0.0;
};

struct SectionPressure {
  double x_c = 0.0;  // (x - leading edge) . chord_dir / chord
  bool upper = false;
  double cp = 0.0;   // as given by the solver's surface() (free-stream or reference dynamic pressure)
};

class BladeSections {
 public:
  // Strips of the j-normal wall faces of `loads` (FlowSolver::wall_loads(),
  // any order) on `grid` (the grid the loads live on). GridError if there is
  // no j-normal wall face.
  BladeSections(const grid::Grid& grid, const std::vector<flow::WallFaceLoad>& loads);

  const std::vector<StripLoad>& strips() const { return strips_; }
  // The strips' loads interpolated to radii `r` (grid units). ConfigError
  // naming `what` for a radius outside the first and last strip centres.
  std::vector<StationLoad> at(const std::vector<double>& r, const std::string& what) const;
  // Chordwise pressures at radius r: the surface() values of the two strips
  // whose centres bracket r, interpolated face by face (same i), ordered from
  // the lower trailing edge around the leading edge to the upper trailing edge.
  // `cp` is FlowSolver::surface()'s list, in the order of the loads given.
  std::vector<SectionPressure> pressures(double r, const std::vector<flow::SurfacePoint>& cp,
                                         const std::string& what) const;

 private:
  std::vector<StripLoad> strips_;
  // Per strip: the indices (into the loads list) of its j-normal faces by i.
  std::vector<std::vector<std::size_t>> faces_of_strip_;
  std::vector<std::vector<int>> i_of_face_;
  std::vector<int> le_face_;  // i of the face nearest the leading edge, per strip
  std::size_t bracket(double r, const std::string& what, double& weight) const;
};

// Rotor totals from the loads of one blade (grid units, rho_inf = a_inf = 1):
// thrust along `axis_up`, torque against the rotation about `omega_dir`
// (unit), for `blades` identical blades; coefficients on rho pi R^2 (Omega R)^2
// (and R for the torque), Omega R = tip_mach.
struct RotorTotals {
  double thrust = 0.0, torque = 0.0;  // all blades
  double ct = 0.0, cq = 0.0, ct_sigma = 0.0, figure_of_merit = 0.0;
};
RotorTotals rotor_totals(const std::vector<flow::WallFaceLoad>& loads, int blades, double radius, double chord,
                         double tip_mach, const Vec3& omega_dir, const Vec3& hub);

}  // namespace rotorflow::rotor_cfd
