// Set-up of the thin-layer Navier-Stokes terms of FlowSolver (thesis Section
// 2.2.1, Eqs. 2.11-2.13; the equations and the non-dimensionalisation are in
// viscous.hpp): per-block arrays, the thin-layer direction, the transport
// ghost couplings and wall-normal line kinds for the turbulence model, the
// exact wall distance, moving-wall velocities and time levels.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "face_position.hpp"
#include "rotorflow/flow/flow_solver.hpp"
#include "rotorflow/sdk/errors.hpp"

namespace rotorflow::flow {

namespace {

constexpr double kSutherlandK = 110.4;  // Sutherland's constant, K

using detail::face_node;

}  // namespace

void FlowSolver::setup_viscous(const grid::Grid& grid) {
  const ViscousSettings& vs = flow_.viscous;
  if (!(vs.temperature_k > 0.0))
    throw ConfigError(fmt::format("flow.temperature_k: expected > 0 K, got {}", vs.temperature_k));
  if (!(flow_.coefficient_mach() > 0.0))
    throw ConfigError("flow.mach: a viscous run needs a free-stream (or reference) Mach number > 0");
  visc_ = std::make_shared<ViscousState>();
  ViscousState& V = *visc_;
  V.settings = vs;
  V.re_a = vs.reynolds / flow_.coefficient_mach();  // Re on the reference speed
  V.s_ratio = kSutherlandK / vs.temperature_k;
  V.t_wall = vs.wall_temperature_k > 0.0 ? vs.wall_temperature_k / vs.temperature_k : 0.0;
  V.blocks.resize(blocks_.size());
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
    ViscousBlock& vb = V.blocks[bi];
    const BlockLayout& L = blocks_[bi].m.layout;
    const std::size_t n = L.padded_size();
    // Thin-layer direction: the one normal to the block's no-slip walls.
    vb.dir = vs.direction >= 0 ? vs.direction : 1;
    if (vs.direction < 0)
      for (std::size_t n = 0; n < bcs_.size(); ++n)
        if (bcs_[n].block == static_cast<int>(bi) && bc_of_[n]->is_no_slip()) vb.dir = bcs_[n].dir;
    if (vb.dir >= L.flux_dirs())
      throw ConfigError(fmt::format("flow.viscous_direction: block {} has no flux direction {}", bi, vb.dir));
    vb.mu.assign(n, 1.0);
    vb.mu_t.assign(n, 0.0);
    vb.dt_local.assign(n, 0.0);
    vb.sigma_v.assign(L.face_count(vb.dir), 0.0);
    vb.wall_distance.assign(n, 0.0);
    // Wall-normal line kinds and the ghost couplings of the transport equations.
    vb.line_kind.assign(L.line_count(vb.dir), static_cast<std::uint8_t>(WallLine::None));
    for (int d = 0; d < L.flux_dirs(); ++d)
      for (int side = 0; side < 2; ++side) vb.ghost_coupling[d][side].assign(L.line_count(d), 0);
  }
  compute_wall_distance(grid);
  // Ghost couplings of the transport equations' implicit operator: -1 on a
  // no-slip wall (ghost = 2 wall - interior), +1 where the ghost follows the
  // interior (symmetry, extrapolation), 0 where it is held (far field; the
  // halo's donor copies). Wall-normal lines: wall or wake-cut ends.
  for (std::size_t n = 0; n < bcs_.size(); ++n) {
    const BoundaryPatchCells& pc = bcs_[n];
    ViscousBlock& vb = V.blocks[pc.block];
    const BlockLayout& L = blocks_[pc.block].m.layout;
    if (pc.dir >= L.flux_dirs()) continue;
    const int nf = L.cells(pc.dir) + 1;
    const TransportBoundary kind = bc_of_[n]->transport_boundary();
    const std::int8_t coupling = kind == TransportBoundary::Wall ? -1 : kind == TransportBoundary::FarField ? 0 : 1;
    for (const auto& c : pc.cells) {
      const int line = static_cast<int>(c.face / nf);
      vb.ghost_coupling[pc.dir][pc.hi ? 1 : 0][line] = coupling;
      if (pc.dir == vb.dir && bc_of_[n]->is_no_slip())
        vb.line_kind[line] = static_cast<std::uint8_t>(pc.hi ? WallLine::WallHigh : WallLine::WallLow);
    }
  }
  // A connection of a block face to itself is the C-mesh wake cut.
  for (const auto& pc : halo_.links()) {
    ViscousBlock& vb = V.blocks[pc.block];
    const BlockLayout& L = blocks_[pc.block].m.layout;
    if (pc.dir >= L.flux_dirs() || pc.dir != vb.dir || pc.type != grid::BcType::Connection) continue;
    bool wake_cut = false;
    for (const auto& p : grid.patches)
      if (p.block == pc.block && p.type == grid::BcType::Connection && p.donor_block == pc.block &&
          static_cast<int>(p.face) / 2 == pc.dir && p.donor_face == p.face)
        wake_cut = true;
    if (!wake_cut) continue;
    const int nf = L.cells(pc.dir) + 1;
    for (const auto& c : pc.cells)
      vb.line_kind[static_cast<int>(c.face / nf)] =
          static_cast<std::uint8_t>(pc.hi ? WallLine::WakeCutHigh : WallLine::WakeCutLow);
  }
}

void FlowSolver::compute_wall_distance(const grid::Grid& grid) {
  // Exact wall distance: minimum distance to the no-slip wall faces (quads of
  // their four nodes; sdk/wall_distance.hpp). Recomputed on every physical
  // step of a moving grid (a deforming grid changes the distances).
  ViscousState& V = *visc_;
  V.walls = WallDistance();
  const BoundaryConditionRegistry& conditions = BoundaryConditionRegistry::standard();
  for (const auto& p : grid.patches) {
    if (!conditions.has(p.type) || !conditions.at(p.type).is_no_slip()) continue;
    const grid::Block& blk = grid.blocks[p.block];
    const int d = static_cast<int>(p.face) / 2;
    const bool hi = static_cast<int>(p.face) % 2 == 1;
    const int f = hi ? (d == 0 ? blk.ni : d == 1 ? blk.nj : blk.nk) - 1 : 0;
    for (int b2 = std::min(p.begin[1], p.end[1]); b2 < std::max(p.begin[1], p.end[1]); ++b2)
      for (int b1 = std::min(p.begin[0], p.end[0]); b1 < std::max(p.begin[0], p.end[0]); ++b1) {
        std::array<Point3, 4> q;
        const int corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        for (int c = 0; c < 4; ++c) {
          const auto n = face_node(d, f, b1, b2, corner[c][0], corner[c][1]);
          const std::size_t id = blk.node(n[0], n[1], n[2]);
          q[c] = {blk.x[id], blk.y[id], blk.z[id]};
        }
        V.walls.add_quad(q[0], q[1], q[2], q[3]);
      }
  }
  V.walls.build();
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
    ViscousBlock& vb = V.blocks[bi];
    const BlockLayout& L = blocks_[bi].m.layout;
    const BlockMetrics& M = blocks_[bi].m;
    vb.wall_distance.assign(L.padded_size(), 0.0);
    for (int k = 0; k < L.ck; ++k)
      for (int j = 0; j < L.cj; ++j) {
        const std::size_t c0 = L.idx(0, j, k);
        std::size_t hint = WallDistance::kNoHint;
        for (std::size_t c = c0; c < c0 + L.ci; ++c)
          vb.wall_distance[c] = V.walls.distance({M.xc[c], M.yc[c], M.zc[c]}, hint);
      }
  }
}

void FlowSolver::set_wall_velocity(const grid::Grid& plus, const grid::Grid& minus, double two_h) {
  if (!visc_) return;
  if (!(two_h > 0.0)) throw ConfigError("set_wall_velocity: expected 2h > 0");
  // Face centre (vertex average, as BlockMetrics::fx) of face f of line (a, b), direction d.
  auto centre = [](const grid::Block& blk, int d, int f, int a, int b) {
    std::array<double, 3> x{};
    for (int t2 = 0; t2 < 2; ++t2)
      for (int t1 = 0; t1 < 2; ++t1) {
        const auto n = face_node(d, f, a, b, t1, t2);
        const std::size_t id = blk.node(n[0], n[1], n[2]);
        x[0] += 0.25 * blk.x[id];
        x[1] += 0.25 * blk.y[id];
        x[2] += 0.25 * blk.z[id];
      }
    return x;
  };
  for (const auto& wf : walls_) {
    const detail::FacePosition p = detail::face_position(blocks_[wf.block].m.layout, wf.dir, wf.face);
    const auto xp = centre(plus.blocks[wf.block], wf.dir, p.f, p.a, p.b);
    const auto xm = centre(minus.blocks[wf.block], wf.dir, p.f, p.a, p.b);
    store_wall_velocity(wf, {(xp[0] - xm[0]) / two_h, (xp[1] - xm[1]) / two_h, (xp[2] - xm[2]) / two_h});
  }
}

void FlowSolver::set_wall_velocity(
    const std::function<std::array<double, 3>(const std::array<double, 3>&)>& velocity) {
  if (!visc_) return;
  for (const auto& wf : walls_) {
    const BlockMetrics& M = blocks_[wf.block].m;
    store_wall_velocity(wf, velocity({M.fx[wf.dir][wf.face], M.fy[wf.dir][wf.face], M.fz[wf.dir][wf.face]}));
  }
}

void FlowSolver::store_wall_velocity(const WallFace& wf, std::array<double, 3> v) {
  const BlockData& b = blocks_[wf.block];
  const BlockLayout& L = b.m.layout;
  auto& wv = visc_->blocks[wf.block].wall_velocity[wf.dir];
  if (wv[0].size() != L.face_count(wf.dir))
    for (auto& comp : wv) comp.assign(L.face_count(wf.dir), 0.0);
  // Normal component from the grid flux (the one the inviscid flux uses), so
  // the wall face carries no mass flux.
  const double sx = b.m.sx[wf.dir][wf.face], sy = b.m.sy[wf.dir][wf.face], sz = b.m.sz[wf.dir][wf.face];
  const double s2 = sx * sx + sy * sy + sz * sz;
  const double gf = b.grid_flux[wf.dir].empty() ? 0.0 : b.grid_flux[wf.dir][wf.face];
  const double corr = (gf - (v[0] * sx + v[1] * sy + v[2] * sz)) / s2;
  v[0] += corr * sx;
  v[1] += corr * sy;
  v[2] += corr * sz;
  for (int m = 0; m < 3; ++m) wv[m][wf.face] = v[m];
}

void FlowSolver::viscous_begin_step(const grid::Grid& grid_new, bool first) {
  // Time levels of the transport variables (q^{n-1} <- q^n <- q), as the flow's.
  ViscousState& V = *visc_;
  for (auto& vb : V.blocks)
    for (int e = 0; e < V.transport_equations; ++e) {
      if (first || vb.transport_n[e].size() != vb.transport[e].size()) {
        vb.transport_n[e] = vb.transport[e];
        vb.transport_nm1[e] = vb.transport[e];
      } else {
        std::swap(vb.transport_nm1[e], vb.transport_n[e]);
        vb.transport_n[e] = vb.transport[e];
      }
    }
  if (V.model) compute_wall_distance(grid_new);
}

void FlowSolver::set_turbulence_model(std::shared_ptr<TurbulenceModel> model) {
  if (!visc_) throw ConfigError("turbulence model: needs a viscous run (flow.reynolds)");
  ViscousState& V = *visc_;
  V.model = std::move(model);
  V.transport_equations = V.model ? V.model->transport_equations() : 0;
  if (V.transport_equations > kMaxTransportEquations)
    throw ConfigError(fmt::format("turbulence model with {} transport equations (at most {})",
                                  V.transport_equations, kMaxTransportEquations));
  V.variables.clear();
  for (int e = 0; e < V.transport_equations; ++e) V.variables.push_back(V.model->transport_variable(e));
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi)
    for (int e = 0; e < V.transport_equations; ++e)
      V.blocks[bi].transport[e].assign(blocks_[bi].m.layout.padded_size(), V.variables[e].freestream);
}

}  // namespace rotorflow::flow
