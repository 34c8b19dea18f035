// Time accuracy: dual time stepping (thesis Section 2.2.2: BDF1/BDF2 physical
// time term, the grid at t^{n+1} with the GCL grid fluxes and volumes of
// core/motion) and the explicit SSP-RK3 step with its global time step.
#include <algorithm>
#include <limits>
#include <vector>

#include <fmt/format.h>

#include "implicit_terms.hpp"
#include "rotorflow/flow/flow_solver.hpp"
#include "rotorflow/motion/gcl_time_metrics.hpp"
#include "rotorflow/sdk/errors.hpp"

namespace rotorflow::flow {

using detail::for_range;
using detail::spectral_radius;

void FlowSolver::add_physical_time_term() {
  // R* = R + (c_new Vt^{n+1} q + c_old Vt^n q^n + c_older Vt^{n-1} q^{n-1}) / dt
  // (core/motion gcl_time_metrics.hpp; BDF1 / BDF2, thesis Section 2.2.2).
  const double inv = 1.0 / ptime_.dt;
  const double a = ptime_.c_new * inv, bo = ptime_.c_old * inv, co = ptime_.c_older * inv;
  for (auto& b : blocks_) {
    const BlockLayout& L = b.m.layout;
    const double* v0 = b.vt[0].data();
    const double* v1 = b.vt[1].data();
    const double* v2 = b.vt[2].data();
    for_range(threads_, L.ck * L.cj, 16, [&](int r0, int r1) {
      for (int r = r0; r < r1; ++r) {
        const std::size_t c0 = L.idx(0, r % L.cj, r / L.cj);
        for (int v = 0; v < 5; ++v) {
          double* res = b.res[v].data();
          const double* q = b.q[v].data();
          const double* qn = b.qn[v].data();
          const double* qm = b.qnm1[v].data();
          for (std::size_t c = c0; c < c0 + L.ci; ++c)
            res[c] += a * v0[c] * q[c] + bo * v1[c] * qn[c] + co * v2[c] * qm[c];
        }
      }
    });
  }
}

void FlowSolver::begin_physical_step(const grid::Grid& grid_new, const motion::GclTimeMetrics& gcl) {
  if (grid_new.blocks.size() != blocks_.size() || gcl.block_count() != blocks_.size())
    throw GridError(fmt::format("moving grid: {} blocks (GCL metrics {}), the solver has {}",
                                grid_new.blocks.size(), gcl.block_count(), blocks_.size()));
  if (frame_)
    throw ConfigError("begin_physical_step: the solver computes in a rotating frame (set_rotating_frame); a "
                      "time-accurate rotor moves its grid in the inertial frame instead");
  // Time levels: q^{n-1} <- q^n <- q (the first step starts both from q).
  const bool first = !has_levels_;
  has_levels_ = true;
  for (auto& b : blocks_) {
    if (first) {
      b.qn = b.q;
      b.qnm1 = b.q;
    } else {
      std::swap(b.qnm1, b.qn);
      b.qn = b.q;
    }
  }
  std::vector<BlockMetrics> metrics;
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
    metrics.push_back(compute_metrics(grid_new.blocks[bi], static_cast<int>(bi), blocks_[bi].m.layout.two_d, ghosts_));
    const BlockLayout& L = metrics.back().layout;
    const BlockLayout& O = blocks_[bi].m.layout;
    if (L.ci != O.ci || L.cj != O.cj || L.ck != O.ck)
      throw GridError(fmt::format("moving grid: block {} changed from {}x{}x{} to {}x{}x{} cells", bi, O.ci, O.cj,
                                  O.ck, L.ci, L.cj, L.ck));
  }
  set_boundaries(grid_new, metrics);
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
    BlockData& b = blocks_[bi];
    b.m = std::move(metrics[bi]);
    const BlockLayout& L = b.m.layout;
    for (int dir = 0; dir < 3; ++dir) {
      if (dir < L.flux_dirs()) {
        const auto& gf = gcl.grid_flux(static_cast<int>(bi), dir);
        if (gf.size() != L.face_count(dir))
          throw GridError(fmt::format("moving grid: block {} direction {} has {} grid fluxes, expected {}", bi, dir,
                                      gf.size(), L.face_count(dir)));
        b.grid_flux[dir] = gf;
      } else {
        b.grid_flux[dir].assign(L.face_count(dir), 0.0);
      }
    }
    for (int lev = 0; lev < 3; ++lev) {
      const auto& v = gcl.volume(static_cast<int>(bi), lev);
      b.vt[lev].assign(L.padded_size(), 0.0);
      for (int k = 0; k < L.ck; ++k)
        for (int j = 0; j < L.cj; ++j)
          for (int i = 0; i < L.ci; ++i)
            b.vt[lev][L.idx(i, j, k)] =
                v[static_cast<std::size_t>(i) + static_cast<std::size_t>(L.ci) * (j + static_cast<std::size_t>(L.cj) * k)];
    }
  }
  line_stale_ = true;  // new metrics, grid fluxes and BDF weights
  const motion::BdfWeights& w = gcl.weights();
  if (!(w.dt > 0.0)) throw ConfigError("begin_physical_step: the GCL metrics were not advanced (dt = 0)");
  ptime_ = {true, w.dt, w.c_new, w.c_old, w.c_older};
  // Viscous runs: transport time levels, wall distances of the new grid.
  if (visc_) viscous_begin_step(grid_new, first);
}

double FlowSolver::global_time_step(double cfl) {
  const double g = flow_.gamma;
  double dt = std::numeric_limits<double>::max();
  for (auto& b : blocks_) {
    const BlockLayout& L = b.m.layout;
    for (int k = 0; k < L.ck; ++k)
      for (int j = 0; j < L.cj; ++j)
        for (int i = 0; i < L.ci; ++i) {
          const std::size_t c = L.idx(i, j, k);
          const State w{b.w[0][c], b.w[1][c], b.w[2][c], b.w[3][c], b.w[4][c]};
          const int cc[3] = {i, j, k};
          double sum = 0;
          for (int d = 0; d < L.flux_dirs(); ++d) {
            const std::size_t f0 = d == 0 ? L.face_index(0, cc[0], j, k)
                                   : d == 1 ? L.face_index(1, cc[1], i, k)
                                            : L.face_index(2, cc[2], i, j);
            const std::size_t f1 = f0 + 1;
            sum += 0.5 * (spectral_radius(w, b.m.sx[d][f0], b.m.sy[d][f0], b.m.sz[d][f0], g) +
                          spectral_radius(w, b.m.sx[d][f1], b.m.sy[d][f1], b.m.sz[d][f1], g));
          }
          dt = std::min(dt, cfl * b.m.volume[c] / sum);
        }
  }
  return dt;
}

void FlowSolver::rk3_step(double dt) {
  // Shu-Osher SSP-RK3: q1 = q0 + dt L(q0); q2 = 3/4 q0 + 1/4 (q1 + dt L(q1));
  // q3 = 1/3 q0 + 2/3 (q2 + dt L(q2)), with L(q) = -R(q)/V.
  const double g = flow_.gamma;
  std::vector<std::array<std::vector<double>, 5>> q0(blocks_.size());
  for (std::size_t b = 0; b < blocks_.size(); ++b) q0[b] = blocks_[b].q;
  const double a0[3] = {0.0, 0.75, 1.0 / 3.0};
  for (int stage = 0; stage < 3; ++stage) {
    compute_residual();
    const double a = a0[stage], bcoef = 1.0 - a;
    for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
      BlockData& b = blocks_[bi];
      const BlockLayout& L = b.m.layout;
      for (int k = 0; k < L.ck; ++k)
        for (int j = 0; j < L.cj; ++j)
          for (int i = 0; i < L.ci; ++i) {
            const std::size_t c = L.idx(i, j, k);
            const double f = dt / b.m.volume[c];
            State q;
            for (int v = 0; v < 5; ++v)
              q[v] = a * q0[bi][v][c] + bcoef * (b.q[v][c] - f * b.res[v][c]);
            const State w = to_primitive(q, g);
            for (int v = 0; v < 5; ++v) {
              b.q[v][c] = q[v];
              b.w[v][c] = w[v];
            }
          }
    }
  }
}

}  // namespace rotorflow::flow
