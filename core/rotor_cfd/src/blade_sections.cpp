#include "rotorflow/rotor_cfd/blade_sections.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include <fmt/format.h>

#include "rotorflow/sdk/errors.hpp"

namespace rotorflow::rotor_cfd {
namespace {

using motion::operator+;
using motion::operator-;
using motion::operator*;
using motion::cross;
using motion::dot;

Vec3 unit(const Vec3& a) { return (1.0 / motion::norm(a)) * a; }

Vec3 node_at(const grid::Block& b, int i, int j, int k) {
  const std::size_t n = b.node(i, j, k);
  return {b.x[n], b.y[n], b.z[n]};
}

// Leading edge, trailing edge and mean radius of the wall nodes i0..i1 of
// plane (j, k): the trailing edge is the mean of the two ends of the wrap (the
// lower and upper trailing-edge corners), the leading edge the wall node
// farthest from it (the section's chord line).
struct PlaneSection {
  Vec3 le{}, te{};
  double r = 0.0;
  int le_i = 0;
};
PlaneSection plane_section(const grid::Block& b, int i0, int i1, int j, int k) {
  PlaneSection s;
  s.te = 0.5 * (node_at(b, i0, j, k) + node_at(b, i1, j, k));
  double far = -1.0, rsum = 0.0;
  for (int i = i0; i <= i1; ++i) {
    const Vec3 x = node_at(b, i, j, k);
    rsum += x[2];
    const Vec3 d = x - s.te;
    if (dot(d, d) > far) {
      far = dot(d, d);
      s.le = x;
      s.le_i = i;
    }
  }
  s.r = rsum / (i1 - i0 + 1);
  return s;
}

}  // namespace

BladeSections::BladeSections(const grid::Grid& grid, const std::vector<flow::WallFaceLoad>& loads) {
  // (block, k) -> faces of the j-normal wall rows.
  std::map<std::pair<int, int>, std::vector<std::size_t>> rows;
  std::vector<std::size_t> other;
  for (std::size_t n = 0; n < loads.size(); ++n) {
    if (loads[n].dir == 1)
      rows[{loads[n].block, loads[n].node[2]}].push_back(n);
    else
      other.push_back(n);
  }
  if (rows.empty()) throw GridError("blade sections: the grid has no wall on a j face (a C-H blade's j = 0)");
  for (auto& [key, faces] : rows) {
    const auto [block, k] = key;
    if (block < 0 || block >= static_cast<int>(grid.blocks.size()))
      throw GridError(fmt::format("blade sections: wall face of block {} not in the grid", block));
    const grid::Block& b = grid.blocks[block];
    std::sort(faces.begin(), faces.end(), [&](std::size_t a, std::size_t c) { return loads[a].node[0] < loads[c].node[0]; });
    const int j = loads[faces.front()].node[1];
    const int i0 = loads[faces.front()].node[0], i1 = loads[faces.back()].node[0] + 1;
    if (i1 - i0 != static_cast<int>(faces.size()))
      throw GridError(fmt::format("blade sections: the wall of block {} row k = {} is not one contiguous i range", block, k));
    const PlaneSection lo = plane_section(b, i0, i1, j, k), hi = plane_section(b, i0, i1, j, k + 1);
    StripLoad s;
    s.block = block;
    s.k = k;
    s.r_lo = lo.r;
    s.r_hi = hi.r;
    SectionFrame& f = s.frame;
    f.leading_edge = 0.5 * (lo.le + hi.le);
    f.trailing_edge = 0.5 * (lo.te + hi.te);
    const Vec3 chord = f.trailing_edge - f.leading_edge;
    f.chord = motion::norm(chord);
    f.chord_dir = unit(chord);
    f.quarter_chord = f.leading_edge + 0.25 * chord;
    f.span_dir = {0.0, 0.0, 1.0};
    f.normal_dir = unit(cross(f.span_dir, f.chord_dir));
    strips_.push_back(s);
    faces_of_strip_.push_back(faces);
    std::vector<int> is;
    for (std::size_t n : faces) is.push_back(loads[n].node[0]);
    i_of_face_.push_back(is);
    le_face_.push_back(std::min(lo.le_i, hi.le_i));
  }
  // Inboard to outboard.
  std::vector<std::size_t> order(strips_.size());
  for (std::size_t n = 0; n < order.size(); ++n) order[n] = n;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return strips_[a].r() < strips_[b].r(); });
  auto permute = [&](auto& v) {
    auto copy = v;
    for (std::size_t n = 0; n < order.size(); ++n) v[n] = copy[order[n]];
  };
  permute(strips_);
  permute(faces_of_strip_);
  permute(i_of_face_);
  permute(le_face_);
  // Loads: the strip's own faces, plus other wall faces (a tip cap) of the nearest strip.
  std::vector<std::vector<std::size_t>> members = faces_of_strip_;
  for (std::size_t n : other) {
    std::size_t best = 0;
    for (std::size_t s = 1; s < strips_.size(); ++s)
      if (std::abs(strips_[s].r() - loads[n].z) < std::abs(strips_[best].r() - loads[n].z)) best = s;
    members[best].push_back(n);
  }
  for (std::size_t s = 0; s < strips_.size(); ++s) {
    StripLoad& st = strips_[s];
    const double dr = st.r_hi - st.r_lo;
    if (!(dr > 0.0))
      throw GridError(fmt::format("blade sections: block {} wall row k = {} has span {} (k planes must go outboard)",
                                  st.block, st.k, dr));
    Vec3 force{}, moment{};
    for (std::size_t n : members[s]) {
      const flow::WallFaceLoad& w = loads[n];
      const Vec3 fw{w.fx, w.fy, w.fz};
      force = force + fw;
      moment = moment + cross(Vec3{w.x, w.y, w.z} - st.frame.quarter_chord, fw);
    }
    st.faces = static_cast<int>(members[s].size());
    st.force = (1.0 / dr) * force;
    st.normal = dot(st.force, st.frame.normal_dir);
    st.chordwise = dot(st.force, st.frame.chord_dir);
    // Nose-up: the leading edge (-chord_dir) moving along +normal_dir, i.e. a
    // rotation about normal x chord = -span.
    st.moment = -dot(moment, st.frame.span_dir) / dr;
    const double q = 0.5 * st.frame.chord;  // rho a^2 c / 2 with rho_inf = a_inf = 1
    st.m2cn = st.normal / q;
    st.m2cc = st.chordwise / q;
    st.m2cm = st.moment / (q * st.frame.chord);
  }
}

std::size_t BladeSections::bracket(double r, const std::string& what, double& weight) const {
  const double lo = strips_.front().r(), hi = strips_.back().r();
  if (!(r >= lo && r <= hi))
    throw ConfigError(fmt::format("{}: radius {:.6g} is outside the blade's strip centres [{:.6g}, {:.6g}] (grid units)",
                                  what, r, lo, hi));
  std::size_t s = 0;
  while (s + 2 < strips_.size() && strips_[s + 1].r() < r) ++s;
  if (strips_.size() == 1) {
    weight = 0.0;
    return 0;
  }
  weight = (r - strips_[s].r()) / (strips_[s + 1].r() - strips_[s].r());
  return s;
}

std::vector<StationLoad> BladeSections::at(const std::vector<double>& r, const std::string& what) const {
  std::vector<StationLoad> out;
  for (double x : r) {
    double w = 0.0;
    const std::size_t s = bracket(x, what, w);
    const StripLoad& a = strips_[s];
    const StripLoad& b = strips_.size() > 1 ? strips_[s + 1] : a;
    out.push_back({x, (1 - w) * a.m2cn + w * b.m2cn, (1 - w) * a.m2cc + w * b.m2cc, (1 - w) * a.m2cm + w * b.m2cm});
  }
  return out;
}

std::vector<SectionPressure> BladeSections::pressures(double r, const std::vector<flow::SurfacePoint>& cp,
                                                      const std::string& what) const {
  double w = 0.0;
  const std::size_t s = bracket(r, what, w);
  const std::size_t t = strips_.size() > 1 ? s + 1 : s;
  const auto& fa = faces_of_strip_[s];
  const auto& fb = faces_of_strip_[t];
  if (fa.size() != fb.size() || i_of_face_[s] != i_of_face_[t])
    throw GridError(fmt::format("{}: the wall rows k = {} and {} around radius {:.6g} differ in their i ranges", what,
                                strips_[s].k, strips_[t].k, r));
  auto x_c = [&](std::size_t strip, std::size_t n) {
    const SectionFrame& f = strips_[strip].frame;
    return dot(Vec3{cp[n].x, cp[n].y, cp[n].z} - f.leading_edge, f.chord_dir) / f.chord;
  };
  std::vector<SectionPressure> out;
  for (std::size_t m = 0; m < fa.size(); ++m) {
    SectionPressure p;
    p.x_c = (1 - w) * x_c(s, fa[m]) + w * x_c(t, fb[m]);
    p.cp = (1 - w) * cp[fa[m]].cp + w * cp[fb[m]].cp;
    p.upper = i_of_face_[s][m] >= le_face_[s];
    out.push_back(p);
  }
  return out;
}

RotorTotals rotor_totals(const std::vector<flow::WallFaceLoad>& loads, int blades, double radius, double chord,
                         double tip_mach, const Vec3& omega_dir, const Vec3& hub) {
  Vec3 force{}, moment{};
  for (const auto& w : loads) {
    const Vec3 fw{w.fx, w.fy, w.fz};
    force = force + fw;
    moment = moment + cross(Vec3{w.x, w.y, w.z} - hub, fw);
  }
  RotorTotals t;
  // Thrust along -omega_dir x ... the rotor's thrust axis: the blade mesh's +y
  // with the rotation about -y, i.e. -omega_dir; the torque the drive must
  // supply opposes the aerodynamic moment about omega_dir.
  t.thrust = blades * -dot(force, omega_dir);
  t.torque = blades * -dot(moment, omega_dir);
  const double area = std::numbers::pi * radius * radius, v2 = tip_mach * tip_mach;
  t.ct = t.thrust / (area * v2);
  t.cq = t.torque / (area * v2 * radius);
  const double sigma = blades * chord / (std::numbers::pi * radius);
  t.ct_sigma = t.ct / sigma;
  t.figure_of_merit = t.cq > 0.0 && t.ct > 0.0 ? std::pow(t.ct, 1.5) / (std::sqrt(2.0) * t.cq) : 0.0;
  return t;
}

}  // namespace rotorflow::rotor_cfd
