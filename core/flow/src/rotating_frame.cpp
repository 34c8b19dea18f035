// Steady flow in a rotating frame (hover): grid fluxes of the frame velocity,
// the momentum source of the rotating axes and its implicit diagonal term
// (flow_solver.hpp set_rotating_frame; motion/rotating_frame.hpp).
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "implicit_terms.hpp"
#include "rotorflow/flow/flow_solver.hpp"
#include "rotorflow/sdk/errors.hpp"

namespace rotorflow::flow {

using detail::for_range;

void FlowSolver::set_rotating_frame(const grid::Grid& grid, const motion::RotatingFrame& frame,
                                    const motion::FieldVelocity& field) {
  if (grid.blocks.size() != blocks_.size())
    throw GridError(fmt::format("rotating frame: the grid has {} blocks, the solver {}", grid.blocks.size(),
                                blocks_.size()));
  if (ptime_.active) throw ConfigError("rotating frame: the solver is already stepping in physical time");
  if (!std::isfinite(motion::norm(frame.omega)) || !std::isfinite(motion::norm(frame.origin)))
    throw ConfigError("rotating frame: omega and origin must be finite");
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
    BlockData& b = blocks_[bi];
    const BlockLayout& L = b.m.layout;
    const grid::Block& g = grid.blocks[bi];
    if (g.ni - 1 != L.ci || g.nj - 1 != L.cj || g.nk - 1 != L.ck)
      throw GridError(fmt::format("rotating frame: block {} has {}x{}x{} cells, the solver {}x{}x{}", bi, g.ni - 1,
                                  g.nj - 1, g.nk - 1, L.ci, L.cj, L.ck));
    motion::FaceArrays gf = motion::rotating_grid_flux(g, frame);
    for (int dir = 0; dir < 3; ++dir) {
      if (dir < L.flux_dirs()) {
        if (field) {
          // Eq. 2.21: the apparent grid velocity x_t - u' at the face centres.
          const std::size_t n = gf[dir].size();
          std::vector<double> u(n), v(n), w(n);
          motion::FieldVelocitySamples fs;
          fs.block = static_cast<int>(bi);
          fs.dir = dir;
          fs.n = n;
          fs.x = b.m.fx[dir].data();
          fs.y = b.m.fy[dir].data();
          fs.z = b.m.fz[dir].data();
          fs.u = u.data();
          fs.v = v.data();
          fs.w = w.data();
          field(fs);
          for (std::size_t f = 0; f < n; ++f) {
            if (!std::isfinite(u[f] + v[f] + w[f]))
              throw NumericalError(fmt::format("rotating frame: field velocity not finite at block {} direction {} "
                                               "face {} ({}, {}, {})",
                                               bi, dir, f, fs.x[f], fs.y[f], fs.z[f]));
            gf[dir][f] -= u[f] * b.m.sx[dir][f] + v[f] * b.m.sy[dir][f] + w[f] * b.m.sz[dir][f];
          }
        }
        b.grid_flux[dir] = std::move(gf[dir]);
      } else {
        b.grid_flux[dir].assign(L.face_count(dir), 0.0);
      }
    }
  }
  // The steady apparent-volume term: each cell's outward sum of grid fluxes
  // (motion::outward_sum, compact cell order, copied to the padded index).
  // Without u' it is round-off and left out.
  frame_divergence_.assign(blocks_.size(), {});
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
    const BlockData& b = blocks_[bi];
    const BlockLayout& L = b.m.layout;
    auto& div = frame_divergence_[bi];
    div.assign(L.padded_size(), 0.0);
    if (!field) continue;
    const motion::FaceLayout F(grid.blocks[bi]);
    const std::vector<double> sum = motion::outward_sum(F, b.grid_flux, L.flux_dirs());
    for (int k = 0; k < L.ck; ++k)
      for (int j = 0; j < L.cj; ++j)
        for (int i = 0; i < L.ci; ++i) div[L.idx(i, j, k)] = sum[F.cell_index(i, j, k)];
  }
  frame_ = frame;
  line_stale_ = true;
  if (visc_)
    set_wall_velocity([&](const std::array<double, 3>& x) { return frame.velocity_at(x); });
}

void FlowSolver::add_rotation_source() {
  // R += V rho omega x u: the absolute momentum written in rotating axes;
  // and q times the cell's net grid flux (the apparent volume's rate, with a
  // field velocity).
  const motion::Vec3 w = frame_->omega;
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
    BlockData& b = blocks_[bi];
    const double* div = frame_divergence_[bi].data();
    const BlockLayout& L = b.m.layout;
    const double* vol = b.m.volume.data();
    for_range(threads_, L.ck * L.cj, 16, [&](int r0, int r1) {
      for (int r = r0; r < r1; ++r) {
        const std::size_t c0 = L.idx(0, r % L.cj, r / L.cj);
        for (std::size_t c = c0; c < c0 + L.ci; ++c) {
          const double mx = b.q[1][c], my = b.q[2][c], mz = b.q[3][c];
          b.res[1][c] += vol[c] * (w[1] * mz - w[2] * my);
          b.res[2][c] += vol[c] * (w[2] * mx - w[0] * mz);
          b.res[3][c] += vol[c] * (w[0] * my - w[1] * mx);
          if (div[c] != 0.0)
            for (int v = 0; v < 5; ++v) b.res[v][c] += b.q[v][c] * div[c];
        }
      }
    });
  }
}

}  // namespace rotorflow::flow
