#include "rotorflow/grid/c_mesh.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "rotorflow/grid/grid_quality.hpp"
#include "rotorflow/sdk/errors.hpp"

namespace rotorflow::grid {

namespace {

using P2 = std::array<double, 2>;

// Ratio r of a geometric progression of `steps` steps starting at `first` that
// sums to `total`.
double geometric_ratio(double first, int steps, double total) {
  if (first * steps >= total)
    throw ConfigError(
        fmt::format("mesh.wall_spacing: {} x {} steps already reaches the far field at {} chords; "
                    "use a smaller wall_spacing or fewer normal points",
                    first, steps, total));
  double lo = 1.0 + 1e-12, hi = 10.0;
  auto sum = [&](double r) { return first * (std::pow(r, steps) - 1) / (r - 1); };
  // Even a stretching ratio of 10 per step falls short: the far field is too
  // far for `normal` points (1e300 chords), whatever the wall spacing.
  if (sum(hi) < total)
    throw ConfigError(fmt::format("mesh.farfield_chords: {} chords cannot be reached from a wall spacing of {} in {} "
                                  "steps (stretching ratio at most 10); use a smaller farfield_chords, or more "
                                  "normal points or a larger wall_spacing",
                                  total, first, steps));
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (sum(mid) < total ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The wall curve: the redistributed surface with one TE point for both sides.
std::vector<P2> wall_curve(const AirfoilSurface& surf, int n_wall, double ds_le, double ds_te) {
  const auto c = surf.redistribute(n_wall, ds_le, ds_te);
  std::vector<P2> w;
  for (std::size_t k = 0; k < c.size(); ++k) w.push_back({c.x[k], c.y[k]});
  w.back() = w.front();
  return w;
}

// The wall curve of a blunt section meshed with its base: the mid point M of
// the base, the lower half of the base (nb nodes incl. M and the corner,
// clustered to the corner), the redistributed surface lower corner -> LE ->
// upper corner, the upper half of the base back to M. The base is the straight
// segment between the two corners (the NACA open TE and coordinate files end
// there).
std::vector<P2> wall_curve_with_base(const AirfoilSurface& surf, int n_surf, double ds_le, double ds_te, int nb) {
  const auto c = surf.redistribute(n_surf, ds_le, ds_te);
  const P2 lo{c.x.front(), c.y.front()}, up{c.x.back(), c.y.back()};
  const P2 mid{0.5 * (lo[0] + up[0]), 0.5 * (lo[1] + up[1])};
  const double half = 0.5 * std::hypot(up[0] - lo[0], up[1] - lo[1]);
  // Fractions of the half base from the corner: first interval half the uniform
  // one (or the surface TE spacing if that is finer), Vinokur one-sided growth.
  std::vector<double> f{0.0, 1.0};
  if (nb > 2) f = vinokur_one_sided(nb, std::min(ds_te / half, 0.5 / (nb - 1)));
  std::vector<P2> w;
  w.push_back(mid);
  for (int k = nb - 2; k >= 1; --k) w.push_back({lo[0] + f[k] * (mid[0] - lo[0]), lo[1] + f[k] * (mid[1] - lo[1])});
  for (std::size_t k = 0; k < c.size(); ++k) w.push_back({c.x[k], c.y[k]});
  for (int k = 1; k <= nb - 2; ++k) w.push_back({up[0] + f[k] * (mid[0] - up[0]), up[1] + f[k] * (mid[1] - up[1])});
  w.push_back(mid);
  return w;
}

// First-layer step directions near a meshed base. The exact wall normal is
// used everywhere else; within `reach` (arc length along the front) of the base
// corners and of its mid point the unit normals are averaged with a tent weight
// of half-width `reach` (an offset-curve-like rounding of the corners, in the
// spirit of the corner normal averaging of hyperbolic generators, cf. Chan &
// Steger 1992; the tent weight is our choice). Without it the concave corner at the mid point folds as soon
// as the first step exceeds the base spacing (the base nodes would move past
// the mid point's new position).
std::vector<P2> smoothed_base_normals(const std::vector<P2>& layer, const std::vector<P2>& normal,
                                      const std::vector<int>& corners, double reach) {
  const int n = static_cast<int>(layer.size());
  std::vector<double> s(layer.size(), 0.0);
  for (int i = 1; i < n; ++i) s[i] = s[i - 1] + std::hypot(layer[i][0] - layer[i - 1][0], layer[i][1] - layer[i - 1][1]);
  std::vector<P2> out(layer.size());
  for (int i = 0; i < n; ++i) {
    const double l = std::hypot(normal[i][0], normal[i][1]);
    out[i] = {normal[i][0] / l, normal[i][1] / l};
  }
  for (int i = 1; i + 1 < n; ++i) {
    bool near = false;
    for (int c : corners) near = near || std::abs(s[i] - s[c]) < reach;
    if (!near) continue;
    P2 sum{0.0, 0.0};
    for (int k = i; k >= 1 && s[i] - s[k] < reach; --k) {
      const double wgt = (1 - (s[i] - s[k]) / reach) * 0.5 * (s[std::min(k + 1, n - 1)] - s[k - 1]);
      const double l = std::hypot(normal[k][0], normal[k][1]);
      sum = {sum[0] + wgt * normal[k][0] / l, sum[1] + wgt * normal[k][1] / l};
    }
    for (int k = i + 1; k + 1 < n && s[k] - s[i] < reach; ++k) {
      const double wgt = (1 - (s[k] - s[i]) / reach) * 0.5 * (s[k + 1] - s[k - 1]);
      const double l = std::hypot(normal[k][0], normal[k][1]);
      sum = {sum[0] + wgt * normal[k][0] / l, sum[1] + wgt * normal[k][1] / l};
    }
    const double l = std::hypot(sum[0], sum[1]);
    out[i] = {sum[0] / l, sum[1] / l};
  }
  return out;
}

}  // namespace

Grid make_c_mesh(const AirfoilSurface& given, const CMeshOptions& o) {
  const bool blunt = !given.sharp_trailing_edge();
  // `base`: the blunt trailing edge is meshed as it is (wall over the base).
  const bool base = blunt && o.te_treatment == TeTreatment::Base;
  if (blunt && !base && !(o.te_closure_chords > 0))
    throw ConfigError(
        fmt::format("mesh: '{}' has a blunt trailing edge; te_treatment close needs te_closure_chords > 0 "
                    "(or use te_treatment base)",
                    given.name()));
  if (o.te_base_points != 0 && o.te_base_points < 2)
    throw ConfigError(fmt::format("mesh: te_base_points = {} must be >= 2 (corner and mid point)", o.te_base_points));
  const AirfoilSurface surf = !blunt || base
                                  ? given
                                  : AirfoilSurface(close_trailing_edge(given.coordinates(), o.te_closure_chords));
  // Nodes on each half of the base incl. corner and mid point (1: no base).
  const int nb = base ? (o.te_base_points > 0 ? o.te_base_points : 3) : 1;
  if (o.wrap < 21) throw ConfigError(fmt::format("mesh: wrap = {} too small, need >= 21", o.wrap));
  if (o.normal < 5) throw ConfigError(fmt::format("mesh: normal = {} too small, need >= 5", o.normal));
  if (!(o.farfield_chords > 1.0))
    throw ConfigError(fmt::format("mesh: farfield_chords = {} must be > 1", o.farfield_chords));
  // Default wake length: about 0.19 (wrap - 1) intervals, rounded to a multiple
  // of the power of two p <= 8 dividing wrap - 1 (so coarsen() gives nested
  // levels), with p small enough that the rounding moves it by <= 1/8.
  const double wake_target = 0.19 * (o.wrap - 1);
  int pow2 = 1;
  while (pow2 < 8 && (o.wrap - 1) % (2 * pow2) == 0 && 2 * pow2 <= wake_target / 4) pow2 *= 2;
  const int W =
      o.wake_points > 0 ? o.wake_points : std::max(5, 1 + pow2 * static_cast<int>(std::lround(wake_target / pow2)));
  const int n_wall = o.wrap - 2 * (W - 1);  // wall nodes incl. a meshed base
  const int n_surf = n_wall - 2 * (nb - 1);  // of which on the surface, corner to corner
  if (W < 3 || n_surf < 11) {
    if (base)
      throw ConfigError(fmt::format("mesh: wake_points = {} and te_base_points = {} leave {} of wrap = {} points on "
                                    "the airfoil surface, need >= 11",
                                    W, nb, n_surf, o.wrap));
    throw ConfigError(fmt::format("mesh: wake_points = {} leaves {} of wrap = {} points on the airfoil, need >= 11", W,
                                  n_wall, o.wrap));
  }
  // Defaults scale with the mean surface spacing (inviscid-grade clustering).
  const double mean_ds = surf.length() / (n_surf - 1);
  const double ds_le = o.le_spacing > 0 ? o.le_spacing : 0.25 * mean_ds;
  const double ds_te = o.te_spacing > 0 ? o.te_spacing : 0.3 * mean_ds;
  const double ds_wall = o.wall_spacing > 0 ? o.wall_spacing : 0.5 * ds_le;

  const std::vector<P2> wall =
      base ? wall_curve_with_base(surf, n_surf, ds_le, ds_te, nb) : wall_curve(surf, n_wall, ds_le, ds_te);
  const P2 te = wall.front();
  // Spacing of the first wall interval at the TE, continued into the wake.
  double ds_wake0 = std::hypot(wall[1][0] - te[0], wall[1][1] - te[1]);
  if (base) {
    // From the base mid point: the geometric mean of the base interval there and
    // the surface interval at the corner (the base is much finer than the TE
    // surface spacing on Euler-grade grids; the sharp-TE wake starts with the latter).
    const P2 c = wall[nb - 1], d = wall[nb];
    ds_wake0 = std::sqrt(ds_wake0 * std::hypot(d[0] - c[0], d[1] - c[1]));
  }
  const double wake_length = o.farfield_chords;
  const auto wf = vinokur_one_sided(W, std::min(ds_wake0 / wake_length, 0.5 / (W - 1)));

  const int ni = o.wrap, nj = o.normal;
  std::vector<P2> layer(static_cast<std::size_t>(ni));
  for (int i = 0; i < W; ++i) {
    const P2 w{te[0] + wf[W - 1 - i] * wake_length, te[1]};
    layer[i] = w;           // lower copy of the cut, downstream -> TE
    layer[ni - 1 - i] = w;  // upper copy, TE -> downstream (same numbers)
  }
  for (int k = 0; k < n_wall; ++k) layer[W - 1 + k] = wall[k];
  layer[W - 1] = te;
  layer[ni - W] = te;

  Grid g;
  Block b;
  b.name = "c_mesh";
  b.resize_nodes(ni, nj, 2);
  auto store = [&](int j, const std::vector<P2>& l) {
    for (int i = 0; i < ni; ++i)
      for (int k = 0; k < 2; ++k) {
        const auto n = b.node(i, j, k);
        b.x[n] = l[i][0];
        b.y[n] = l[i][1];
        b.z[n] = k;
      }
  };
  store(0, layer);

  // Hyperbolic marching (Steger & Chaussee, J. Sci. Stat. Comput. 1(4), 1980;
  // ref. [92] of the thesis): each new layer satisfies orthogonality
  // x_xi x_eta + y_xi y_eta = 0 and the cell area x_xi y_eta - y_xi x_eta = dA,
  // linearised about the previous layer:  (I + C delta_xi - eps_i delta_xixi) dr
  // = r_eta0 + eps_e delta_xixi r, with C = B^-1 A, solved implicitly along the
  // front (2x2 block tridiagonal). dA = h * (local arc spacing), h growing
  // geometrically from the wall spacing to the far field; dA is smoothed in the
  // far field so the LE/TE clustering spreads out. Second-order implicit and
  // explicit dissipation grow with the layer index and with the local ratio h /
  // spacing, and more where the front is concave (the sensor of Chan & Steger,
  // Appl. Math. Comput. 51, 1992). The two outflow ends move normal to the cut.
  const std::vector<P2> wall_layer = layer;
  // Layer indices of the base mid point (both copies) and corners, and the
  // nodes within 4 of the base (where the base smoothing below acts).
  const std::vector<int> base_keys{W - 1, W - 1 + (nb - 1), ni - W - (nb - 1), ni - W};
  std::vector<char> base_zone(static_cast<std::size_t>(ni), 0);
  if (base)
    for (int i = 0; i < ni; ++i)
      base_zone[i] = (i >= W - 5 && i <= W - 1 + (nb - 1) + 4) || (i >= ni - W - (nb - 1) - 4 && i <= ni - W + 4);
  auto march = [&](double total) {
    std::vector<P2> layer = wall_layer;
    const double r_out = geometric_ratio(ds_wall, nj - 1, total);
    // Coarse normal resolution (growth ratio > 1.7): march `sub` sub-layers per
    // output layer with ratio r_out^(1/sub), so the linearisation stays valid; the
    // output layers keep exactly the geometric distances of ratio r_out.
    const int sub = std::max(1, static_cast<int>(std::ceil(std::log(r_out) / std::log(1.7))));
    const double r = std::pow(r_out, 1.0 / sub);
    const int n_layers = (nj - 1) * sub;
    double h = ds_wall * (r - 1) / (r_out - 1);
    if (sub == 1) h = ds_wall;
    using M2 = std::array<double, 4>;  // row-major 2x2
    auto mul = [](const M2& m, const P2& v) { return P2{m[0] * v[0] + m[1] * v[1], m[2] * v[0] + m[3] * v[1]}; };
    auto mmul = [](const M2& p, const M2& q) {
      return M2{p[0] * q[0] + p[1] * q[2], p[0] * q[1] + p[1] * q[3], p[2] * q[0] + p[3] * q[2],
                p[2] * q[1] + p[3] * q[3]};
    };
    auto inv = [](const M2& m) {
      const double d = m[0] * m[3] - m[1] * m[2];
      return M2{m[3] / d, -m[1] / d, -m[2] / d, m[0] / d};
    };
    const auto n_i = static_cast<std::size_t>(ni);
    std::vector<M2> A(n_i), B(n_i), Cm(n_i), gam(n_i);
    std::vector<P2> rhs(n_i), rhs_normal(n_i), dr(n_i);
    std::vector<double> area(n_i), spacing(n_i), prev_spacing(n_i);
    auto local_spacing = [&](const std::vector<P2>& l, std::vector<double>& out) {
      for (int i = 0; i < ni; ++i) {
        const int a = std::max(i - 1, 0), c = std::min(i + 1, ni - 1);
        out[i] = std::hypot(l[c][0] - l[a][0], l[c][1] - l[a][1]) / (c - a);
      }
    };
    local_spacing(layer, prev_spacing);
    for (int j = 1; j <= n_layers; ++j, h *= r) {
      const double sl = std::sqrt(static_cast<double>(j - 1) / (n_layers - 1));
      local_spacing(layer, spacing);
      for (int i = 0; i < ni; ++i) area[i] = h * spacing[i];
      // Area smoothing: pulls the spacing towards uniform away from the wall.
      const int area_passes = static_cast<int>(std::lround(4 * sl * sl));
      for (int pass = 0; pass < area_passes; ++pass) {
        const auto a0 = area;
        for (int i = 1; i + 1 < ni; ++i) area[i] = 0.5 * a0[i] + 0.25 * (a0[i - 1] + a0[i + 1]);
      }
      for (int i = 0; i < ni; ++i) {
        const int a = std::max(i - 1, 0), c = std::min(i + 1, ni - 1);
        const P2 rx{(layer[c][0] - layer[a][0]) / (c - a), (layer[c][1] - layer[a][1]) / (c - a)};
        const double g = rx[0] * rx[0] + rx[1] * rx[1];
        const P2 re{-rx[1] * area[i] / g, rx[0] * area[i] / g};  // orthogonal, area dA
        A[i] = {re[0], re[1], re[1], -re[0]};
        const M2 binv{rx[0] / g, -rx[1] / g, rx[1] / g, rx[0] / g};
        Cm[i] = mmul(binv, A[i]);
        rhs[i] = re;
        rhs_normal[i] = re;
      }
      // Block tridiagonal: a_i dr_{i-1} + b_i dr_i + c_i dr_{i+1} = rhs_i, Dirichlet ends.
      std::vector<M2> lo(n_i), di(n_i), up(n_i);
      for (int i = 1; i + 1 < ni; ++i) {
        // Dissipation: grows with the layer, with h/spacing, and where the front
        // contracts (concave): sensor = previous / current spacing.
        const double ratio = std::min(h / spacing[i], 10.0);
        const double conv = std::max(prev_spacing[i] / spacing[i], 0.1);
        // Scaled with h / spacing so that the explicit term, which also acts normal
        // to the front (curvature), stays a fraction of the step near the wall.
        // Convergence sensor of Chan & Steger: (previous/current spacing)^(2/S_l),
        // strong near the wall where the front contracts (concave corners).
        const double sensor = std::min(std::pow(conv, 2.0 / std::max(sl, 0.05)), 50.0);
        double eps_e = 0.1 * ratio * std::max(sl * std::max(sensor, 0.1), 0.0);
        if (base_zone[i]) {
          // Near a meshed base: the base nodes are much closer together than the
          // step (h / spacing up to 30 and more) and the mid point is a concave
          // 90-degree corner of the front, both near the wall where the
          // dissipation above is still off (S_l ~ 0). Far-field-like explicit
          // smoothing there, proportional to h / spacing (capped at 30), plus a
          // term for the front contracting (the concave corner); without it the
          // base nodes overtake each other within a few layers. Coefficients
          // chosen by trial: every size of the README is valid for 3..8 (cap 30)
          // and 4 (caps 10..100); 4 is the middle.
          const double rb = std::min(h / spacing[i], 30.0);
          if (rb > 1) eps_e = std::max(eps_e, 4.0 * rb);
          if (conv > 1) eps_e = std::max(eps_e, std::min(20.0 * (conv - 1), 2.0));
        }
        const double eps_i = 2.0 * eps_e;
        const P2 lap{layer[i + 1][0] - 2 * layer[i][0] + layer[i - 1][0],
                     layer[i + 1][1] - 2 * layer[i][1] + layer[i - 1][1]};
        rhs[i] = {rhs[i][0] + eps_e * lap[0], rhs[i][1] + eps_e * lap[1]};
        const M2& c = Cm[i];
        lo[i] = {-0.5 * c[0] - eps_i, -0.5 * c[1], -0.5 * c[2], -0.5 * c[3] - eps_i};
        di[i] = {1 + 2 * eps_i, 0, 0, 1 + 2 * eps_i};
        up[i] = {0.5 * c[0] - eps_i, 0.5 * c[1], 0.5 * c[2], 0.5 * c[3] - eps_i};
      }
      // Ends: the outflow boundaries move straight down / up by h (x fixed).
      dr[0] = {0.0, -h};
      dr[ni - 1] = {0.0, h};
      // Forward elimination with the known ends moved to the right-hand side.
      rhs[1] = {rhs[1][0] - mul(lo[1], dr[0])[0], rhs[1][1] - mul(lo[1], dr[0])[1]};
      rhs[ni - 2] = {rhs[ni - 2][0] - mul(up[ni - 2], dr[ni - 1])[0], rhs[ni - 2][1] - mul(up[ni - 2], dr[ni - 1])[1]};
      std::vector<P2> y(n_i);
      M2 binv = inv(di[1]);
      gam[1] = mmul(binv, up[1]);
      y[1] = mul(binv, rhs[1]);
      for (int i = 2; i + 1 < ni; ++i) {
        const M2 lg = mmul(lo[i], gam[i - 1]);
        const M2 den{di[i][0] - lg[0], di[i][1] - lg[1], di[i][2] - lg[2], di[i][3] - lg[3]};
        binv = inv(den);
        gam[i] = mmul(binv, up[i]);
        const P2 ly = mul(lo[i], y[i - 1]);
        y[i] = mul(binv, P2{rhs[i][0] - ly[0], rhs[i][1] - ly[1]});
      }
      dr[ni - 2] = y[ni - 2];
      for (int i = ni - 3; i >= 1; --i) {
        const P2 gd = mul(gam[i], dr[i + 1]);
        dr[i] = {y[i][0] - gd[0], y[i][1] - gd[1]};
      }
      if (j <= sub && !base) {
        // First output layer: exactly the wall spacing along the wall normals.
        for (int i = 1; i + 1 < ni; ++i) {
          const double l = std::hypot(rhs_normal[i][0], rhs_normal[i][1]);
          dr[i] = {h * rhs_normal[i][0] / l, h * rhs_normal[i][1] / l};
        }
      } else if (j <= sub) {
        // With a meshed base: the same, except near the base corners and its mid
        // point, where the normals are averaged over twice the wall spacing.
        const auto nrm = smoothed_base_normals(layer, rhs_normal, base_keys, 2.0 * ds_wall);
        for (int i = 1; i + 1 < ni; ++i) dr[i] = {h * nrm[i][0], h * nrm[i][1]};
      }
      prev_spacing = spacing;
      for (int i = 0; i < ni; ++i) layer[i] = {layer[i][0] + dr[i][0], layer[i][1] + dr[i][1]};
      // Outflow ends: x fixed, height of the neighbouring node (the last cells of
      // each layer stay rectangles even where the front redistributes points).
      if (j > sub) {
        layer[0][1] = layer[1][1];
        layer[ni - 1][1] = layer[ni - 2][1];
      }
      if (j % sub == 0) store(j / sub, layer);
    }
    // Distance of the outer layer from the wall (nearest wall node).
    double dmin = 1e300;
    for (int i = 0; i < ni; ++i)
      for (int w = W - 1; w <= ni - W; ++w)
        dmin = std::min(dmin, std::hypot(layer[i][0] - wall_layer[w][0], layer[i][1] - wall_layer[w][1]));
    return dmin;
  };
  // The area-controlled march with dissipation falls somewhat short of the sum of
  // the steps: rescale the total so the far field is at farfield_chords (to 0.2 %).
  double total = o.farfield_chords;
  for (int it = 0; it < 12; ++it) {
    const double d = march(total);
    if (std::abs(d / o.farfield_chords - 1) < 2e-3) break;
    total *= o.farfield_chords / d;
  }
  g.blocks.push_back(std::move(b));

  // Patches: tangential ranges (i, k) on J faces, (j, k) on I faces, (i, j) on K faces.
  BoundaryPatch wall_p;
  wall_p.face = Face::JMin;
  wall_p.begin = {W - 1, 0};
  wall_p.end = {ni - W, 1};
  wall_p.type = o.wall_bc;
  wall_p.family = "wall";
  g.patches.push_back(wall_p);

  BoundaryPatch cut;
  cut.face = Face::JMin;
  cut.begin = {0, 0};
  cut.end = {W - 1, 1};
  cut.type = BcType::Connection;
  cut.family = "wake_cut";
  cut.donor_block = 0;
  cut.donor_face = Face::JMin;
  cut.donor_begin = {ni - 1, 0};  // reversed: i runs backwards on the other side
  cut.donor_end = {ni - W, 1};
  g.patches.push_back(cut);
  g.patches.push_back(mirror_connection(cut));

  auto add = [&](Face f, std::array<int, 2> e, BcType t, const char* family) {
    BoundaryPatch p;
    p.face = f;
    p.begin = {0, 0};
    p.end = e;
    p.type = t;
    p.family = family;
    g.patches.push_back(p);
  };
  add(Face::JMax, {ni - 1, 1}, BcType::FarField, "farfield");
  add(Face::IMin, {nj - 1, 1}, BcType::FarField, "farfield");
  add(Face::IMax, {nj - 1, 1}, BcType::FarField, "farfield");
  add(Face::KMin, {ni - 1, nj - 1}, BcType::TwoD, "span");
  add(Face::KMax, {ni - 1, nj - 1}, BcType::TwoD, "span");
  if (o.check_volumes) check_cell_volumes(g);
  return g;
}

}  // namespace rotorflow::grid
