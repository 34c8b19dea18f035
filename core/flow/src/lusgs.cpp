// Point LU-SGS (thesis Eqs. 2.16-2.17): the scalar diagonal with the local
// (pseudo-)time step, and the forward and backward sweeps (2-D: a pipelined
// wavefront over rows; 3-D: hyperplanes), bit-identical for any thread count.
#include <algorithm>
#include <vector>

#include "implicit_terms.hpp"
#include "wavefront.hpp"
#include "rotorflow/flow/flow_solver.hpp"

namespace rotorflow::flow {

using detail::for_range;
using detail::kLusgsEpsilon;
using detail::spectral_radius;

void FlowSolver::implicit_diagonal(BlockData& b, double cfl, bool line) {
  const BlockLayout& L = b.m.layout;
  const double g = flow_.gamma;
  const int nd = L.flux_dirs();
  const double eps1 = 1.0 + kLusgsEpsilon;
  auto& W = b.w;
  const auto& M = b.m;
  auto face_of = [&](int dir, int f, int i, int j, int k) {
    return dir == 0 ? L.face_index(0, f, j, k) : dir == 1 ? L.face_index(1, f, i, k) : L.face_index(2, f, i, j);
  };
  // Padded index of cell (i, j, k) as cell0 + i + sj j + sk k: the ghost
  // offsets folded once (the layout's ghost count is a run-time value).
  const std::size_t cell0 = L.idx(0, 0, 0), sj = L.stride(1), sk = L.stride(2);
  auto wstate = [&](std::size_t c) { return State{W[0][c], W[1][c], W[2][c], W[3][c], W[4][c]}; };
  const bool moving = !b.grid_flux[0].empty();
  const double time_diag = ptime_.active ? ptime_.c_new / ptime_.dt : 0.0;
  const double omega_abs = frame_ ? motion::norm(frame_->omega) : 0.0;
  const double* frame_div = frame_ ? frame_divergence_[&b - blocks_.data()].data() : nullptr;
  // Viscous runs: the thin-layer direction's faces add their viscous spectral
  // radius sigma_v to the diagonal and 2 sigma_v to the split Jacobians (the
  // scalar viscous Jacobian is symmetric: +sigma_v on the diagonal, -sigma_v
  // on the neighbour), and sigma_v to the local time step.
  ViscousBlock* vb = visc_ ? &visc_->blocks[&b - blocks_.data()] : nullptr;
  const int vdir = vb ? vb->dir : -1;
  const double* sigv = vb ? vb->sigma_v.data() : nullptr;
  // Diagonal (Eq. 2.17, D): V/dt + sum over faces of sigma/2, with the local
  // time step dt = CFL V / sum_dir sigma_dir.
  for_range(threads_, L.ck * L.cj, 4, [&](int r0, int r1) {
    for (int r = r0; r < r1; ++r) {
      const int j = r % L.cj, k = r / L.cj;
      for (int i = 0; i < L.ci; ++i) {
        const std::size_t c = cell0 + static_cast<std::size_t>(i) + sj * j + sk * k;
        const State w = wstate(c);
        const int cc[3] = {i, j, k};
        double sum = 0;
        for (int d = 0; d < nd; ++d) {
          const std::size_t f0 = face_of(d, cc[d], i, j, k), f1 = face_of(d, cc[d] + 1, i, j, k);
          const double g0 = moving ? b.grid_flux[d][f0] : 0.0, g1 = moving ? b.grid_flux[d][f1] : 0.0;
          sum += 0.5 * (spectral_radius(w, M.sx[d][f0], M.sy[d][f0], M.sz[d][f0], g, g0) +
                        spectral_radius(w, M.sx[d][f1], M.sy[d][f1], M.sz[d][f1], g, g1));
        }
        // Pseudo-time local step dtau = CFL V / sum sigma; dual time stepping
        // adds the implicit physical-time term c_new Vt^{n+1} / dt.
        // The line solver (line) adds its 5x5 blocks of the flux Jacobians
        // to V/dtau + BDF term itself.
        // Rotating frame: the momentum source's spectral radius |omega| V.
        const double sum_extra = frame_ ? omega_abs * M.volume[c] + std::abs(frame_div[c]) : 0.0;
        if (!vb) {
          b.diag[c] = sum_extra + (line ? sum / cfl + (ptime_.active ? time_diag * b.vt[0][c] : 0.0)
                                        : sum * (1.0 / cfl + eps1) + (ptime_.active ? time_diag * b.vt[0][c] : 0.0));
        } else {
          const std::size_t f0 = face_of(vdir, cc[vdir], i, j, k);
          const double sv = sigv[f0] + sigv[f0 + 1];
          b.diag[c] = sum_extra + (line ? (sum + sv) / cfl + (ptime_.active ? time_diag * b.vt[0][c] : 0.0)
                                        : (sum + sv) / cfl + sum * eps1 + sv +
                                              (ptime_.active ? time_diag * b.vt[0][c] : 0.0));
          vb->dt_local[c] = cfl * M.volume[c] / (sum + sv);
        }
      }
    }
  });
}

void FlowSolver::lusgs_sweeps(BlockData& b, double cfl) {
  const BlockLayout& L = b.m.layout;
  const double g = flow_.gamma;
  const int nd = L.flux_dirs();
  const std::array<std::size_t, 3> st = {L.stride(0), L.stride(1), L.stride(2)};
  auto& DQ = b.dq;
  const std::size_t cell0 = L.idx(0, 0, 0);  // cell (i, j, k) at cell0 + i + st[1] j + st[2] k
  auto face_of = [&](int dir, int f, int i, int j, int k) {
    return dir == 0 ? L.face_index(0, f, j, k) : dir == 1 ? L.face_index(1, f, i, k) : L.face_index(2, f, i, j);
  };
  ViscousBlock* vb = visc_ ? &visc_->blocks[&b - blocks_.data()] : nullptr;
  const int vdir = vb ? vb->dir : -1;
  const double* sigv = vb ? vb->sigma_v.data() : nullptr;
  implicit_diagonal(b, cfl, false);
  auto neighbour = [&](std::size_t nb, std::size_t f, int d, double s, State& acc) {
    detail::split_jacobian_term(b, nb, f, d, s, g, vdir, sigv, acc);
  };
  // always_inline: called from the wavefront's row kernels, which g++ 12 did
  // not inline them into (separate symbols in perf, ~2 % slower on one thread
  // than the old triple loop).
  auto forward = [&](int i, int j, int k) __attribute__((always_inline)) {
    const std::size_t c = cell0 + static_cast<std::size_t>(i) + st[1] * j + st[2] * k;
    State acc = {-b.res[0][c], -b.res[1][c], -b.res[2][c], -b.res[3][c], -b.res[4][c]};
    const int cc[3] = {i, j, k};
    for (int d = 0; d < nd; ++d)
      if (cc[d] > 0) neighbour(c - st[d], face_of(d, cc[d], i, j, k), d, 1.0, acc);
    const double inv = 1.0 / b.diag[c];
    for (int v = 0; v < 5; ++v) DQ[v][c] = acc[v] * inv;
  };
  auto backward = [&](int i, int j, int k) __attribute__((always_inline)) {
    const std::size_t c = cell0 + static_cast<std::size_t>(i) + st[1] * j + st[2] * k;
    State acc{};
    const int cc[3] = {i, j, k};
    for (int d = 0; d < nd; ++d)
      if (cc[d] < L.cells(d) - 1) neighbour(c + st[d], face_of(d, cc[d] + 1, i, j, k), d, -1.0, acc);
    const double inv = 1.0 / b.diag[c];
    for (int v = 0; v < 5; ++v) DQ[v][c] -= acc[v] * inv;
  };
  // One cell layer (2-D): the hyperplanes i + j = s hold at most cj cells, too
  // few to split (2 threads gave 1.08x), so the sweeps run as a pipelined
  // wavefront over rows j instead: the i range is cut into one chunk per
  // thread and chunk p of row j follows chunk p - 1 of row j (wavefront.hpp).
  // A cell reads its lower (forward) or upper (backward) neighbours inside the
  // block only (block connections, the C-mesh wake cut and periodic faces
  // enter through ghost cells filled before the sweep, with dq = 0), so the
  // dependencies are the i - 1 / j - 1 neighbours the pipeline orders, and the
  // result is the serial lexicographic sweep's, bit for bit. With one thread
  // this is the serial sweep itself.
  if (threads_ <= 1 || L.ck == 1) {
    const int rows = L.cj * L.ck;
    detail::wavefront_rows(threads_, L.ci, rows, false, [&](int i0, int i1, int r) {
      const int j = r % L.cj, k = r / L.cj;
      for (int i = i0; i < i1; ++i) forward(i, j, k);
    });
    detail::wavefront_rows(threads_, L.ci, rows, true, [&](int i0, int i1, int r) {
      const int j = r % L.cj, k = r / L.cj;
      for (int i = i1 - 1; i >= i0; --i) backward(i, j, k);
    });
    return;
  }
  // 3-D: hyperplanes i + j + k = s: a cell depends only on its lower (forward) or
  // upper (backward) neighbours, which lie on earlier planes, so the result is
  // the same as the lexicographic sweep, bit for bit, for any thread count.
  // The whole plane is one parallel loop: in 3-D a plane's rows of constant k
  // hold at most cj cells, too few to split on their own (the earlier per-row
  // loop ran serially and 2 threads gave no speed-up), so the cells of all its
  // rows are numbered k by k and split into chunks of kCellsPerTask.
  constexpr int kCellsPerTask = 64;
  const int smax = L.ci + L.cj + L.ck - 3;
  std::vector<int> row_start;  // cells of plane rows before row k - klo
  row_start.reserve(L.ck + 1);
  auto plane = [&](int s, auto&& kernel) {
    const int klo = std::max(0, s - (L.ci - 1) - (L.cj - 1)), khi = std::min(L.ck - 1, s);
    auto jlo_of = [&](int k) { return std::max(0, s - k - (L.ci - 1)); };
    auto jhi_of = [&](int k) { return std::min(L.cj - 1, s - k); };
    row_start.assign(1, 0);
    for (int k = klo; k <= khi; ++k) row_start.push_back(row_start.back() + std::max(0, jhi_of(k) - jlo_of(k) + 1));
    for_range(threads_, row_start.back(), kCellsPerTask, [&](int a, int e) {
      int row = static_cast<int>(std::upper_bound(row_start.begin(), row_start.end(), a) - row_start.begin()) - 1;
      for (int m = a; m < e; ++row) {
        const int k = klo + row, t = s - k;
        const int stop = std::min(e, row_start[row + 1]);
        for (int jj = jlo_of(k) + (m - row_start[row]); m < stop; ++m, ++jj) kernel(t - jj, jj, k);
      }
    });
  };
  for (int s = 0; s <= smax; ++s) plane(s, forward);
  for (int s = smax; s >= 0; --s) plane(s, backward);
}

}  // namespace rotorflow::flow
