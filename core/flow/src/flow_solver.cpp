// FlowSolver: set-up from the grid, the state, residual assembly and the
// implicit update (the other responsibilities are in the files listed in
// flow_solver.hpp).
#include "rotorflow/flow/flow_solver.hpp"

#include "implicit_terms.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "rotorflow/sdk/errors.hpp"

namespace rotorflow::flow {

using detail::for_range;

State FlowConditions::freestream() const {
  if (direction) {
    const auto& d = *direction;
    const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    return {1.0, mach * d[0] / n, mach * d[1] / n, mach * d[2] / n, 1.0 / gamma};
  }
  const double al = alpha_deg * std::numbers::pi / 180.0;
  return {1.0, mach * std::cos(al), mach * std::sin(al), 0.0, 1.0 / gamma};
}

FlowSolver::FlowSolver(const grid::Grid& grid, const FlowConditions& flow,
                         std::shared_ptr<const FluxScheme> flux, int threads)
    : flow_(flow), flux_(std::move(flux)), threads_(std::max(1, threads)) {
  if (!flux_) throw ConfigError("FlowSolver: no flux scheme");
  if (grid.blocks.empty()) throw GridError("grid has no blocks");
  grid_fingerprint_ = grid_fingerprint(grid);
  const int half_width = flux_->stencil_half_width();
  ghosts_ = ghost_layers_for(half_width);
  if (half_width < 1 || ghosts_ > kMaxGhostLayers)
    throw ConfigError(fmt::format("flux: stencil half width {} of the flux scheme, the solver supports 1 to {}",
                                  half_width, kMaxGhostLayers));
  std::vector<BlockMetrics> metrics;
  two_d_ = true;
  for (std::size_t b = 0; b < grid.blocks.size(); ++b) {
    bool block_2d = false;
    for (const auto& p : grid.patches)
      if (p.block == static_cast<int>(b) && p.type == grid::BcType::TwoD) block_2d = true;
    block_2d = block_2d && grid.blocks[b].nk == 2;
    two_d_ = two_d_ && block_2d;
    metrics.push_back(compute_metrics(grid.blocks[b], static_cast<int>(b), block_2d, ghosts_));
  }
  set_boundaries(grid, metrics);
  if (!flow_.viscous.active())
    for (std::size_t n = 0; n < bcs_.size(); ++n)
      if (const auto& pc = bcs_[n]; bc_of_[n]->is_no_slip())
        throw GridError(fmt::format("block {}, {} face: a no-slip (viscous) wall needs a viscous run (flow.reynolds)",
                                    pc.block, face_name(static_cast<grid::Face>(2 * pc.dir + (pc.hi ? 1 : 0)))));
  blocks_.resize(metrics.size());
  for (std::size_t b = 0; b < metrics.size(); ++b) {
    BlockData& d = blocks_[b];
    d.m = std::move(metrics[b]);
    const std::size_t n = d.m.layout.padded_size();
    for (int v = 0; v < 5; ++v) {
      d.q[v].assign(n, 0.0);
      d.w[v].assign(n, 0.0);
      d.res[v].assign(n, 0.0);
      d.dq[v].assign(n, 0.0);
    }
    d.diag.assign(n, 0.0);
    for (int dir = 0; dir < 3; ++dir) {
      d.wall_lo[dir].assign(d.m.layout.line_count(dir), -1);
      d.wall_hi[dir].assign(d.m.layout.line_count(dir), -1);
    }
  }
  // Wall faces: forces are integrated from the fluxes the scheme computes there.
  // The span of the force coefficients: the wall's extent in z.
  double zmin = std::numeric_limits<double>::max(), zmax = -zmin;
  for_each_wall_node(grid, [&](const grid::Block& blk, std::size_t n) {
    zmin = std::min(zmin, blk.z[n]);
    zmax = std::max(zmax, blk.z[n]);
  });
  for (std::size_t n = 0; n < bcs_.size(); ++n) {
    const BoundaryPatchCells& pc = bcs_[n];
    if (!bc_of_[n]->is_wall()) continue;
    BlockData& d = blocks_[pc.block];
    const int nf = d.m.layout.cells(pc.dir) + 1;
    for (const auto& c : pc.cells) {
      const int line = static_cast<int>(c.face / nf);
      (pc.hi ? d.wall_hi : d.wall_lo)[pc.dir][line] = static_cast<int>(walls_.size());
      walls_.push_back({pc.block, pc.dir, c.face, pc.hi, c.inner[0], c.inner[1], {}});
    }
  }
  span_ = zmax > zmin ? zmax - zmin : 1.0;
  // Line-implicit solver: lines normal to the block's walls (j without walls,
  // or flow.viscous_direction when given); viscous runs: the thin-layer direction.
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
    BlockData& d = blocks_[bi];
    d.line_dir = flow_.viscous.direction >= 0 ? flow_.viscous.direction : 1;
    if (flow_.viscous.direction < 0)
      for (std::size_t n = 0; n < bcs_.size(); ++n)
        if (bcs_[n].block == static_cast<int>(bi) && bc_of_[n]->is_wall()) d.line_dir = bcs_[n].dir;
    d.line_dir = std::min(d.line_dir, d.m.layout.flux_dirs() - 1);
  }
  if (flow_.viscous.active()) {
    setup_viscous(grid);
    for (std::size_t bi = 0; bi < blocks_.size(); ++bi) blocks_[bi].line_dir = visc_->blocks[bi].dir;
  }
  set_freestream();
}

std::size_t FlowSolver::cell_count() const {
  std::size_t n = 0;
  for (const auto& b : blocks_) n += b.m.layout.cell_count();
  return n;
}

void FlowSolver::set_line_refresh(int n) {
  if (n < 1) throw ConfigError(fmt::format("solver.line_refresh: expected at least 1, got {}", n));
  line_refresh_ = n;
  line_stale_ = true;
}

void FlowSolver::set_cell(BlockData& b, std::size_t c, const State& prim) {
  line_stale_ = true;
  const State q = to_conserved(prim, flow_.gamma);
  for (int v = 0; v < 5; ++v) {
    b.q[v][c] = q[v];
    b.w[v][c] = prim[v];
  }
}

void FlowSolver::set_freestream() {
  const State w = flow_.freestream();
  set_state([&](double, double, double) { return w; });
}

State FlowSolver::primitive(int b, int i, int j, int k) const {
  const BlockData& d = blocks_[b];
  const std::size_t c = d.m.layout.idx(i, j, k);
  return {d.w[0][c], d.w[1][c], d.w[2][c], d.w[3][c], d.w[4][c]};
}

void FlowSolver::compute_residual() {
  apply_boundary_conditions();
  if (visc_) viscous_prepare();
  for (auto& b : blocks_)
    for (int dir = 0; dir < b.m.layout.flux_dirs(); ++dir) residual_direction(b, dir);
  if (visc_)
    for (std::size_t bi = 0; bi < blocks_.size(); ++bi)
      viscous_residual_direction(blocks_[bi], static_cast<int>(bi), visc_->blocks[bi].dir);
  if (frame_) add_rotation_source();
  if (ptime_.active) add_physical_time_term();
  if (flow_.farfield_vortex && two_d_) vortex_cl_ = forces().cl;
}

bool FlowSolver::lusgs_iteration(double cfl) {
  // A rejected update leaves everything as before the iteration, the far-field
  // vortex's lift coefficient included (a restart from the last good state is
  // then the same computation).
  const double vortex_cl_before = vortex_cl_;
  compute_residual();
  if (implicit_ == ImplicitScheme::LineLusgs) {
    const bool refactor = line_stale_ || line_age_ + 1 >= line_refresh_ || blocks_[0].line_dinv.empty();
    line_age_ = refactor ? 0 : line_age_ + 1;
    line_stale_ = false;
    for (auto& b : blocks_)
      if (!line_sweeps(b, cfl, refactor)) {  // a singular line block: q untouched
        line_stale_ = true;
        vortex_cl_ = vortex_cl_before;
        return false;
      }
  } else {
    for (auto& b : blocks_) lusgs_sweeps(b, cfl);
  }
  // Turbulence transport equations: one implicit step on the state the flow
  // residual was evaluated at (ghosts consistent), loosely coupled.
  if (visc_ && visc_->transport_equations > 0) turbulence_advance();
  const double g = flow_.gamma;
  // First the primitive variables of q + dq (checked), then q itself, so a bad
  // update leaves q exactly at the last good state. Cell by cell, so parallel
  // over rows without changing a bit.
  std::atomic<bool> ok{true};
  for (auto& b : blocks_) {
    const BlockLayout& L = b.m.layout;
    for_range(threads_, L.ck * L.cj, 8, [&](int r0, int r1) {
      bool row_ok = true;
      for (int r = r0; r < r1; ++r) {
        const std::size_t c0 = L.idx(0, r % L.cj, r / L.cj);
        for (std::size_t c = c0; c < c0 + L.ci; ++c) {
          State q;
          for (int v = 0; v < 5; ++v) q[v] = b.q[v][c] + b.dq[v][c];
          const State w = to_primitive(q, g);
          if (!(w[0] > 0.0) || !(w[4] > 0.0) || !std::isfinite(w[4]) || !std::isfinite(w[1] + w[2] + w[3]))
            row_ok = false;
          for (int v = 0; v < 5; ++v) b.w[v][c] = w[v];
        }
      }
      if (!row_ok) ok.store(false, std::memory_order_relaxed);
    });
  }
  const bool good = ok.load();
  for (auto& b : blocks_) {
    const BlockLayout& L = b.m.layout;
    for_range(threads_, L.ck * L.cj, 8, [&](int r0, int r1) {
      for (int r = r0; r < r1; ++r) {
        const std::size_t c0 = L.idx(0, r % L.cj, r / L.cj);
        for (std::size_t c = c0; c < c0 + L.ci; ++c) {
          if (good) {
            for (int v = 0; v < 5; ++v) b.q[v][c] += b.dq[v][c];
          } else {
            const State w = to_primitive({b.q[0][c], b.q[1][c], b.q[2][c], b.q[3][c], b.q[4][c]}, g);
            for (int v = 0; v < 5; ++v) b.w[v][c] = w[v];
          }
        }
      }
    });
  }
  if (!good) vortex_cl_ = vortex_cl_before;
  return good;
}

}  // namespace rotorflow::flow
