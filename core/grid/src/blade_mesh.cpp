#include "rotorflow/grid/blade_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "rotorflow/grid/c_mesh.hpp"
#include "rotorflow/grid/extrude.hpp"
#include "rotorflow/grid/plot3d.hpp"
#include "rotorflow/grid/vtk_writer.hpp"
#include "rotorflow/sdk/errors.hpp"

namespace rotorflow::grid {

namespace {

// n nodes from a (first spacing d) to b, spacing growing geometrically;
// uniform when d is not smaller than the uniform spacing.
std::vector<double> geometric_nodes(double a, double b, int n, double d) {
  const int steps = n - 1;
  const double len = std::abs(b - a), dir = b > a ? 1.0 : -1.0;
  std::vector<double> out(static_cast<std::size_t>(n));
  double r = 1.0;
  if (d * steps < len) {
    auto sum = [&](double q) { return d * (std::pow(q, steps) - 1) / (q - 1); };
    double lo = 1.0 + 1e-12, hi = 2.0;
    while (sum(hi) < len) hi *= 2;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      (sum(mid) < len ? lo : hi) = mid;
    }
    r = 0.5 * (lo + hi);
  } else {
    d = len / steps;
  }
  double s = 0, h = d;
  for (int m = 0; m < n; ++m) {
    out[m] = a + dir * s;
    s += h;
    h *= r;
  }
  out.back() = b;
  return out;
}

// Elliptic cap: thickness factor of cap section m (1..n), 0 at m = n.
double cap_thickness(int m, int n) {
  const double u = static_cast<double>(m) / n;
  return m >= n ? 0.0 : std::sqrt(std::max(0.0, 1 - u * u));
}

const BoundaryPatch& find_patch(const Grid& g, const std::string& family, Face f) {
  for (const auto& p : g.patches)
    if (p.family == family && p.face == f) return p;
  throw GridError(fmt::format("blade mesh: the section grid has no '{}' patch on {}", family, to_string(f)));
}

}  // namespace

BladeSpanLayout blade_span_layout(const BladePlanform& p, const BladeMeshOptions& o) {
  check_planform(p);
  if (o.span < 3) throw ConfigError(fmt::format("mesh.span: {} nodes on the blade, need >= 3", o.span));
  if (o.tip_cap_sections < 1)
    throw ConfigError(fmt::format("mesh.tip_cap_sections: {} must be >= 1", o.tip_cap_sections));
  if (o.tip_span < o.tip_cap_sections + 1)
    throw ConfigError(fmt::format("mesh.tip_span: {} nodes beyond the tip, need > tip_cap_sections = {} (the cap and "
                                  "at least one plane to the far field)",
                                  o.tip_span, o.tip_cap_sections));
  if (o.hub_span != 0 && o.hub_span < o.tip_cap_sections + 1)
    throw ConfigError(fmt::format("mesh.hub_span: {} nodes inboard of the root, need 0 or > tip_cap_sections = {}",
                                  o.hub_span, o.tip_cap_sections));
  const double c_ref = p.reference_chord(), len = p.radius - p.root_cutout;
  const double mean = len / (o.span - 1) / c_ref;  // reference chords
  const double ds_tip = (o.tip_spacing > 0 ? o.tip_spacing : std::min(0.1, 0.5 * mean)) * c_ref;
  const double ds_root = (o.root_spacing > 0 ? o.root_spacing : 0.5 * mean) * c_ref;
  if (ds_tip >= len / (o.span - 1) * 1.5 || ds_root >= len / (o.span - 1) * 1.5)
    throw ConfigError(fmt::format("mesh: root_spacing {} / tip_spacing {} reference chords exceed 1.5 times the mean "
                                  "spanwise spacing {} on the blade; use more span points or smaller spacings",
                                  ds_root / c_ref, ds_tip / c_ref, mean));
  const double ff_span = (o.farfield_span_chords > 0 ? o.farfield_span_chords : o.farfield_chords) * c_ref;
  const int nc = o.tip_cap_sections;
  if (!(ff_span > (nc + 1) * ds_tip))
    throw ConfigError(fmt::format("mesh.farfield_span_chords: {} reference chords does not reach beyond the tip cap",
                                  ff_span / c_ref));
  BladeSpanLayout L;
  auto push = [&](double z, double r, double t) {
    L.z.push_back(z);
    L.radius.push_back(r);
    L.thickness.push_back(t);
  };
  // Inboard extension: hub_radius -> closed root cap -> root.
  if (o.hub_span > 0) {
    const double z_cap = p.root_cutout - nc * ds_root;
    if (!(o.hub_radius >= 0 && o.hub_radius < z_cap - ds_root))
      throw ConfigError(fmt::format("mesh.hub_radius: {} must be >= 0 and below the root cap at {} ({})", o.hub_radius,
                                    z_cap, p.length_unit));
    const auto zin = geometric_nodes(z_cap, o.hub_radius, o.hub_span - nc + 1, ds_root);
    for (int m = static_cast<int>(zin.size()) - 1; m >= 1; --m) push(zin[m], p.root_cutout, 0.0);
    for (int m = nc; m >= 1; --m) push(p.root_cutout - m * ds_root, p.root_cutout, cap_thickness(m, nc));
  }
  L.k_root = L.nk();
  L.k_wall_begin = o.hub_span > 0 ? L.k_root - nc : 0;
  // The blade: two-sided Vinokur clustering to root and tip.
  const auto f = vinokur_two_sided(o.span, ds_root / len, ds_tip / len);
  for (int m = 0; m < o.span; ++m) {
    const double z = p.root_cutout + f[m] * len;
    push(z, std::clamp(z, p.root_cutout, p.radius), 1.0);
  }
  L.z[L.k_root] = p.root_cutout;
  L.z.back() = p.radius;
  L.radius.back() = p.radius;
  L.k_tip = L.nk() - 1;
  for (int m = 1; m <= nc; ++m) push(p.radius + m * ds_tip, p.radius, cap_thickness(m, nc));
  L.k_wall_end = L.nk() - 1;
  const auto zout = geometric_nodes(p.radius + nc * ds_tip, p.radius + ff_span, o.tip_span - nc + 1, ds_tip);
  for (std::size_t m = 1; m < zout.size(); ++m) push(zout[m], p.radius, 0.0);
  for (int k = 1; k < L.nk(); ++k)
    if (!(L.z[k] > L.z[k - 1]))
      throw ConfigError(fmt::format("mesh: span positions do not increase at k = {} (z = {} after {}); check "
                                    "root_spacing/tip_spacing/hub_radius",
                                    k, L.z[k], L.z[k - 1]));
  return L;
}

void collapse_section(Grid& g, double thickness, double decay) {
  if (thickness >= 1) return;
  const BoundaryPatch& wall = find_patch(g, "wall", Face::JMin);
  Block& b = g.blocks.at(0);
  const int ni = b.ni, nj = b.nj, i0 = wall.begin[0], i1 = wall.end[0];
  if (i0 + i1 != ni - 1)
    throw GridError("collapse_section: the wall is not symmetric in i (mirror pairs i <-> ni-1-i needed)");
  const double keep = std::max(thickness, 0.0);
  // Mid points of the pairs from the unmoved wall first (both halves move).
  std::vector<double> mxs(static_cast<std::size_t>(ni)), mys(mxs);
  for (int i = i0; i <= i1; ++i) {
    const auto wi = b.node(i, 0, 0), wm = b.node(ni - 1 - i, 0, 0);
    mxs[i] = 0.5 * (b.x[wi] + b.x[wm]);
    mys[i] = 0.5 * (b.y[wi] + b.y[wm]);
  }
  for (int i = i0; i <= i1; ++i) {
    const auto wi = b.node(i, 0, 0);
    const double mx = mxs[i], my = mys[i];
    const double dx = (1 - keep) * (mx - b.x[wi]), dy = (1 - keep) * (my - b.y[wi]);
    // Arc length along the (unmoved) j line.
    std::vector<double> arc(static_cast<std::size_t>(nj), 0.0);
    for (int j = 1; j < nj; ++j) {
      const auto a = b.node(i, j - 1, 0), c = b.node(i, j, 0);
      arc[j] = arc[j - 1] + std::hypot(b.x[c] - b.x[a], b.y[c] - b.y[a]);
    }
    for (int j = 0; j < nj; ++j) {
      const double s = arc[j];
      const double u = std::min(s / decay, 1.0), w = 1 - u * u * (3 - 2 * u);
      if (w <= 0) break;
      for (int k = 0; k < b.nk; ++k) {
        const auto n = b.node(i, j, k);
        if (j == 0 && keep == 0) {
          b.x[n] = mx;  // exactly the mid point: both sides of the cut coincide bit for bit
          b.y[n] = my;
        } else {
          b.x[n] += w * dx;
          b.y[n] += w * dy;
        }
      }
    }
  }
}

namespace {

// Scales a section grid (chord units) by `chord` with its quarter chord at the
// origin and blends its outer part into the reference section's (scaled by
// c_ref alike): weight beta = 0 out to 10 % of each j line's arc length, then
// a smoothstep to 1 at the far field. The hyperbolic march distributes the
// outer nodes differently for different airfoils (a 0.6 m jump at the UH-60A
// sc1095 -> sc1094r8 blend, 67 deg skew there); with the blend every plane has
// the same far field before twist and offsets.
void blend_outer_layers(Grid& g, double chord, const Grid& ref, double c_ref) {
  Block& b = g.blocks.at(0);
  const Block& rb = ref.blocks.at(0);
  if (rb.ni != b.ni || rb.nj != b.nj || rb.nk != b.nk)
    throw GridError("blade mesh: the reference section grid differs in size");
  const double u0 = 0.1;
  std::vector<double> arc(static_cast<std::size_t>(b.nj));
  for (int i = 0; i < b.ni; ++i) {
    arc[0] = 0;
    for (int j = 1; j < b.nj; ++j) {
      const auto a = b.node(i, j - 1, 0), c = b.node(i, j, 0);
      arc[j] = arc[j - 1] + std::hypot(b.x[c] - b.x[a], b.y[c] - b.y[a]);
    }
    for (int j = 0; j < b.nj; ++j) {
      const double u = std::clamp((arc[j] / arc.back() - u0) / (1 - u0), 0.0, 1.0), beta = u * u * (3 - 2 * u);
      for (int k = 0; k < b.nk; ++k) {
        const auto n = b.node(i, j, k);
        const double ox = (b.x[n] - 0.25) * chord, oy = b.y[n] * chord;
        const double rx = (rb.x[n] - 0.25) * c_ref, ry = rb.y[n] * c_ref;
        b.x[n] = (1 - beta) * ox + beta * rx;
        b.y[n] = (1 - beta) * oy + beta * ry;
      }
    }
  }
}

// The 2-D section grids of planes [k0, k1] of the layout: C-mesh of the
// section at the plane's radius, collapsed to its thickness factor, scaled,
// twisted and offset.
std::vector<Grid> section_grids(const BladePlanform& p, const BladeMeshOptions& o, const BladeSpanLayout& L, int k0,
                                int k1) {
  const double c_ref = p.reference_chord();
  // 2-D C-meshes in local chord units, cached by (section, chord): sections
  // of equal airfoil and chord (most of a blade) are generated once.
  std::map<std::pair<std::string, double>, Grid> cache;
  auto c_mesh = [&](double r) -> const Grid& {
    const double chord = p.chord.at(r);
    const SectionBlend bl = p.blend_at(r);
    const auto key = std::make_pair(fmt::format("{}|{}|{:.12g}", bl.a, bl.b, bl.weight), chord);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
    CMeshOptions co;
    co.wrap = o.wrap;
    co.normal = o.normal;
    co.wake_points = o.wake_points;
    co.farfield_chords = o.farfield_chords * c_ref / chord;  // the same far field for every chord
    co.wall_spacing = o.wall_spacing * c_ref / chord;
    co.le_spacing = o.le_spacing;
    co.te_spacing = o.te_spacing;
    co.te_treatment = TeTreatment::Close;
    co.te_closure_chords = o.te_closure_chords;
    co.wall_bc = o.wall_bc;
    AirfoilCoordinates sec = p.section(r);
    try {
      return cache.emplace(key, make_c_mesh(AirfoilSurface(sec), co)).first->second;
    } catch (const GridError& e) {
      throw GridError(fmt::format("blade mesh: section at r = {} ({}): {}", r, sec.name, e.what()));
    }
  };
  std::vector<Grid> sections;
  sections.reserve(static_cast<std::size_t>(k1 - k0 + 1));
  // The reference section (0.75 R, chord c_ref) whose outer layers every plane
  // takes over (std::map references stay valid as the cache grows).
  const Grid* ref = o.farfield_blend ? &c_mesh(0.75 * p.radius) : nullptr;
  for (int k = k0; k <= k1; ++k) {
    const double r = L.radius[k];
    Grid s = c_mesh(r);
    collapse_section(s, L.thickness[k]);
    const double chord = p.chord.at(r);
    if (ref) {
      blend_outer_layers(s, chord, *ref, c_ref);  // absolute units, quarter chord at the origin
      transform_section(s, 1.0, p.twist_deg.at(r), 0.0, p.sweep.at(r), p.droop.at(r));
    } else {
      // Quarter chord to (sweep, droop); nose-up twist about it (transform_section).
      transform_section(s, chord, p.twist_deg.at(r), 0.25, p.sweep.at(r) - 0.25 * chord, p.droop.at(r));
    }
    sections.push_back(std::move(s));
  }
  return sections;
}

void check_common_options(const BladeMeshOptions& o) {
  if (o.wrap % 2 == 0) throw ConfigError(fmt::format("mesh.wrap: {} must be odd (one node on the leading edge)", o.wrap));
  if (o.root_bc != BcType::Symmetry && o.root_bc != BcType::InviscidWall)
    throw ConfigError("mesh.root: the root plane is symmetry or inviscid_wall");
}

}  // namespace

Grid make_blade_ch_mesh(const BladePlanform& p, const BladeMeshOptions& o) {
  check_common_options(o);
  const BladeSpanLayout L = blade_span_layout(p, o);
  const std::vector<Grid> sections = section_grids(p, o, L, 0, L.nk() - 1);
  Grid g = stack_sections(sections, L.z, o.root_bc);
  g.blocks[0].name = "blade_ch";
  const int nk = L.nk(), ni = g.blocks[0].ni;
  std::vector<BoundaryPatch> out;
  for (BoundaryPatch q : g.patches) {
    if (q.face == Face::KMin) {
      q.family = "root";
      q.type = o.root_bc;
    } else if (q.face == Face::KMax) {
      q.family = "farfield";
      q.type = BcType::FarField;
    } else if (q.family == "wall") {
      const int i0 = q.begin[0], i1 = q.end[0], mid = (ni - 1) / 2;
      q.begin[1] = L.k_wall_begin;
      q.end[1] = L.k_wall_end;
      // Beyond the closed sections: the collapsed j = 0 plane connects the
      // upper and lower halves, i <-> ni-1-i (as the wake cut does).
      auto cut = [&](int k0, int k1, const char* family) {
        BoundaryPatch c;
        c.block = 0;
        c.face = Face::JMin;
        c.begin = {i0, k0};
        c.end = {mid, k1};
        c.type = BcType::Connection;
        c.family = family;
        c.donor_block = 0;
        c.donor_face = Face::JMin;
        c.donor_begin = {i1, k0};
        c.donor_end = {mid, k1};
        out.push_back(c);
        out.push_back(mirror_connection(c));
      };
      cut(L.k_wall_end, nk - 1, "tip_cut");
      if (L.k_wall_begin > 0) cut(0, L.k_wall_begin, "root_cut");
    }
    out.push_back(q);
  }
  g.patches = std::move(out);
  if (o.check) {
    check_boundary_coverage(g);
    check_cell_volumes(g);
  }
  return g;
}

std::string BladeMeshQuality::summary() const {
  return fmt::format("{}\nwall spacing (first cell height): min {:.4e} at (i {}, k {}), max {:.4e} at (i {}, k {})",
                     grid.summary(), wall_spacing_min, wall_spacing_min_at.i, wall_spacing_min_at.k,
                     wall_spacing_max, wall_spacing_max_at.i, wall_spacing_max_at.k);
}

BladeMeshQuality blade_mesh_quality(const Grid& grid) {
  BladeMeshQuality q;
  q.grid = grid_quality(grid);
  q.wall_spacing_min = 1e300;
  q.wall_spacing_max = 0;
  for (const auto& p : grid.patches) {
    if (p.family != "wall" || p.face != Face::JMin) continue;
    const Block& b = grid.blocks[static_cast<std::size_t>(p.block)];
    for (int k = p.begin[1]; k <= p.end[1]; ++k)
      for (int i = p.begin[0]; i <= p.end[0]; ++i) {
        const auto a = b.node(i, 0, k), c = b.node(i, 1, k);
        const double h = std::hypot(b.x[c] - b.x[a], b.y[c] - b.y[a], b.z[c] - b.z[a]);
        if (h < q.wall_spacing_min) q.wall_spacing_min = h, q.wall_spacing_min_at = {p.block, i, 0, k};
        if (h > q.wall_spacing_max) q.wall_spacing_max = h, q.wall_spacing_max_at = {p.block, i, 0, k};
      }
  }
  if (q.wall_spacing_max == 0) q.wall_spacing_min = 0;
  return q;
}

std::filesystem::path write_blade_mesh(const std::filesystem::path& dir, const Grid& grid) {
  std::filesystem::create_directories(dir);
  write_plot3d_grid(dir / "grid.xyz", grid);
  return write_vts_grid(dir / "grid.vts", grid);
}

}  // namespace rotorflow::grid

namespace rotorflow::grid {

namespace {

using V3 = std::array<double, 3>;

// Eqs. C.1-C.2 (thesis): rotation of v by theta about the unit axis n with the
// quaternion q = (cos(theta/2), n sin(theta/2)): (0, v') = q (0, v) conj(q).
V3 quaternion_rotate(const V3& v, const V3& n, double theta) {
  struct Q {
    double s;
    V3 v;
  };
  auto mul = [](const Q& a, const Q& b) {
    return Q{a.s * b.s - (a.v[0] * b.v[0] + a.v[1] * b.v[1] + a.v[2] * b.v[2]),
             {a.s * b.v[0] + b.s * a.v[0] + a.v[1] * b.v[2] - a.v[2] * b.v[1],
              a.s * b.v[1] + b.s * a.v[1] + a.v[2] * b.v[0] - a.v[0] * b.v[2],
              a.s * b.v[2] + b.s * a.v[2] + a.v[0] * b.v[1] - a.v[1] * b.v[0]}};
  };
  const double c = std::cos(0.5 * theta), s = std::sin(0.5 * theta);
  const Q q{c, {n[0] * s, n[1] * s, n[2] * s}}, qc{c, {-n[0] * s, -n[1] * s, -n[2] * s}};
  return mul(mul(q, Q{0.0, v}), qc).v;
}

}  // namespace

Grid make_blade_co_mesh(const BladePlanform& p, const BladeMeshOptions& o) {
  check_common_options(o);
  if (o.hub_span != 0) throw ConfigError("mesh.hub_span: the C-O mesh has no inboard extension (use 0)");
  if (o.tip_span < 2) throw ConfigError(fmt::format("mesh.tip_span: {} fold planes, need >= 2", o.tip_span));
  if (!(o.co_stretching > 0)) throw ConfigError(fmt::format("mesh.co_stretching: {} must be > 0", o.co_stretching));
  // The blade planes of the C-H layout (root to tip).
  BladeMeshOptions ob = o;
  ob.tip_cap_sections = 1;
  ob.tip_span = 2;
  const BladeSpanLayout L = blade_span_layout(p, ob);
  const std::vector<Grid> sections = section_grids(p, o, L, L.k_root, L.k_tip);
  std::vector<double> z(L.z.begin() + L.k_root, L.z.begin() + L.k_tip + 1);
  const Grid ch = stack_sections(sections, z, o.root_bc);
  const Block& cb = ch.blocks[0];
  const int ni = cb.ni, nj = cb.nj, kt = cb.nk - 1, nf = o.tip_span, nk = kt + 1 + nf, mid = (ni - 1) / 2;
  Block b;
  b.name = "blade_co";
  b.resize_nodes(ni, nj, nk);
  for (int k = 0; k <= kt; ++k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i) {
        const auto s = cb.node(i, j, k), d = b.node(i, j, k);
        b.x[d] = cb.x[s];
        b.y[d] = cb.y[s];
        b.z[d] = cb.z[s];
      }
  auto P = [&](int i, int j, int k) {
    const auto n = b.node(i, j, k);
    return V3{b.x[n], b.y[n], b.z[n]};
  };
  auto set = [&](int i, int j, int k, const V3& v) {
    const auto n = b.node(i, j, k);
    b.x[n] = v[0];
    b.y[n] = v[1];
    b.z[n] = v[2];
  };
  const BoundaryPatch* wall = nullptr;
  for (const auto& q : ch.patches)
    if (q.family == "wall" && q.face == Face::JMin) wall = &q;
  if (!wall) throw GridError("make_blade_co_mesh: no wall patch");
  const int i_te = wall->begin[0];
  // Rotation axis: the chord line of the tip plane, LE -> TE (App. C, Step 1).
  const V3 le = P(mid, 0, kt), te = P(i_te, 0, kt);
  V3 axis{te[0] - le[0], te[1] - le[1], te[2] - le[2]};
  const double al = std::hypot(axis[0], axis[1], axis[2]);
  for (double& a : axis) a /= al;
  // Angles: dtheta (1 + lambda + ... + lambda^(nf-1)) = pi/2, theta_m = dtheta sum_{i<m} lambda^i.
  std::vector<double> theta(static_cast<std::size_t>(nf) + 1, 0.0);
  {
    double sum = 0, w = 1;
    for (int m = 0; m < nf; ++m, w *= o.co_stretching) sum += w;
    const double dth = 0.5 * M_PI / sum;
    w = 1;
    for (int m = 1; m <= nf; ++m, w *= o.co_stretching) theta[m] = theta[m - 1] + dth * w;
    theta[nf] = 0.5 * M_PI;
  }
  // Step 1: each node of the tip plane rotates about the chord axis through the
  // mid point of itself and its mirror ni-1-i: the upper half (i > mid) by
  // +theta, the lower half by -theta, so both fold outboard (+z) and meet at
  // theta = pi/2. The component of the half-distance along the axis shrinks
  // with cos(theta) so the pairs coincide there exactly.
  for (int m = 1; m <= nf; ++m) {
    const int k = kt + m;
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i) {
        const V3 a = P(i, j, kt), c0 = P(ni - 1 - i, j, kt);
        const V3 c{0.5 * (a[0] + c0[0]), 0.5 * (a[1] + c0[1]), 0.5 * (a[2] + c0[2])};
        const V3 d{a[0] - c[0], a[1] - c[1], a[2] - c[2]};
        const double dp = d[0] * axis[0] + d[1] * axis[1] + d[2] * axis[2];
        const V3 perp{d[0] - dp * axis[0], d[1] - dp * axis[1], d[2] - dp * axis[2]};
        const double sgn = i > mid ? 1.0 : (i < mid ? -1.0 : 0.0);
        const V3 r = quaternion_rotate(perp, axis, sgn * theta[m]);
        const double f = std::cos(theta[m]);
        set(i, j, k, {c[0] + r[0] + f * dp * axis[0], c[1] + r[1] + f * dp * axis[1], c[2] + r[2] + f * dp * axis[2]});
      }
  }
  // Step 2, trailing edge: aft of the point of maximum thickness (and in the
  // wake) every j = const line of a fold plane moves outboard by the span
  // offset between the maximum-thickness wall node and its own j = 0 node, so
  // the trailing edge and the wake cut do not collapse onto one line.
  int i_max = i_te;
  double t_max = 0;
  for (int i = i_te; i <= mid; ++i) {
    const V3 a = P(i, 0, kt), c = P(ni - 1 - i, 0, kt);
    const double t = std::hypot(a[0] - c[0], a[1] - c[1], a[2] - c[2]);
    if (t > t_max) t_max = t, i_max = i;
  }
  for (int m = 1; m <= nf; ++m) {
    const int k = kt + m;
    const double z_max = P(i_max, 0, k)[2];
    for (int i = 0; i < i_max; ++i)
      for (int side = 0; side < 2; ++side) {
        const int ii = side == 0 ? i : ni - 1 - i;
        const double shift = z_max - P(ii, 0, k)[2];
        for (int j = 0; j < nj; ++j) b.z[b.node(ii, j, k)] += shift;
      }
  }
  // Step 2, leading edge: the j lines of the LE node (which Step 1 leaves in
  // place) are spread between the tip plane and the folded plane's LE
  // neighbour, linearly in theta.
  for (int m = 1; m <= nf; ++m) {
    const int k = kt + m;
    const double f = theta[m] / (0.5 * M_PI);
    for (int j = 0; j < nj; ++j) {
      const V3 a = P(mid, j, kt), c = P(mid - 1, j, kt + nf);
      set(mid, j, k, {a[0] + f * (c[0] - a[0]), a[1] + f * (c[1] - a[1]), a[2] + f * (c[2] - a[2])});
    }
  }
  // The folded plane: mirror pairs bit-identical.
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < mid; ++i) set(i, j, nk - 1, P(ni - 1 - i, j, nk - 1));

  Grid g;
  g.blocks.push_back(std::move(b));
  for (BoundaryPatch q : ch.patches) {
    if (q.face == Face::KMax) continue;
    if (q.face != Face::KMin) {
      q.end[1] = nk - 1;
      if (q.type == BcType::Connection) {
        if (q.donor_begin[1] <= q.donor_end[1]) q.donor_end[1] = nk - 1;
        else q.donor_begin[1] = nk - 1;
      }
    }
    g.patches.push_back(q);
  }
  // The folded k = kmax plane connects with itself, i <-> ni-1-i (the O).
  BoundaryPatch fold;
  fold.block = 0;
  fold.face = Face::KMax;
  fold.begin = {0, 0};
  fold.end = {mid, nj - 1};
  fold.type = BcType::Connection;
  fold.family = "tip_fold";
  fold.donor_block = 0;
  fold.donor_face = Face::KMax;
  fold.donor_begin = {ni - 1, 0};
  fold.donor_end = {mid, nj - 1};
  g.patches.push_back(fold);
  g.patches.push_back(mirror_connection(fold));
  if (o.check) {
    check_boundary_coverage(g);
    check_cell_volumes(g);
  }
  return g;
}

Grid make_blade_mesh(const BladePlanform& p, const BladeMeshOptions& o) {
  return o.topology == BladeTopology::CO ? make_blade_co_mesh(p, o) : make_blade_ch_mesh(p, o);
}

}  // namespace rotorflow::grid
