// Thin-layer Navier-Stokes terms of FlowSolver (thesis Section 2.2.1,
// Eqs. 2.11-2.13) and the coupling with TurbulenceModel plugins, per iteration:
// molecular viscosity, transport and eddy-viscosity ghosts, mu_t from the
// model, the viscous face fluxes, the model's implicit step. The equations and
// the non-dimensionalisation are in viscous.hpp.
#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "rotorflow/flow/flow_solver.hpp"
#include "rotorflow/sdk/errors.hpp"

namespace rotorflow::flow {

namespace {

template <class F>
void for_lines(int threads, int n, F&& f) {
  if (threads <= 1 || n <= 8) {
    f(0, n);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<int>(0, n, 8),
                    [&](const tbb::blocked_range<int>& r) { f(r.begin(), r.end()); });
}

}  // namespace

void FlowSolver::fill_turbulence_block(int bi) {
  ViscousBlock& vb = visc_->blocks[bi];
  BlockData& b = blocks_[bi];
  const BlockLayout& L = b.m.layout;
  TurbulenceBlock& t = vb.tb;
  static_cast<BlockLayout&>(t) = L;  // the same layout declaration (sdk/block_layout.hpp)
  t.wall_normal_direction = vb.dir;
  t.line_kind = vb.line_kind.data();
  for (int d = 0; d < 3; ++d)
    for (int side = 0; side < 2; ++side)
      t.ghost_coupling[d][side] = d < L.flux_dirs() ? vb.ghost_coupling[d][side].data() : nullptr;
  t.rho = b.w[0].data();
  t.u = b.w[1].data();
  t.v = b.w[2].data();
  t.w = b.w[3].data();
  t.p = b.w[4].data();
  t.mu_laminar = vb.mu.data();
  t.vorticity = nullptr;
  t.wall_distance = vb.wall_distance.data();
  t.volume = b.m.volume.data();
  t.xc = b.m.xc.data();
  t.yc = b.m.yc.data();
  t.zc = b.m.zc.data();
  for (int d = 0; d < 3; ++d) {
    t.sx[d] = b.m.sx[d].data();
    t.sy[d] = b.m.sy[d].data();
    t.sz[d] = b.m.sz[d].data();
    t.fx[d] = b.m.fx[d].data();
    t.fy[d] = b.m.fy[d].data();
    t.fz[d] = b.m.fz[d].data();
    t.grid_flux[d] = b.grid_flux[d].empty() ? nullptr : b.grid_flux[d].data();
  }
  for (int e = 0; e < kMaxTransportEquations; ++e)
    t.transport[e] = e < visc_->transport_equations ? vb.transport[e].data() : nullptr;
  t.reynolds = visc_->re_a;
  t.mach = flow_.coefficient_mach();
  t.gamma = flow_.gamma;
  // Dual time stepping: the BDF physical-time term of the transport equations.
  t.dt_physical = ptime_.active ? ptime_.dt : 0.0;
  t.bdf_new = ptime_.c_new;
  t.bdf_old = ptime_.c_old;
  t.bdf_older = ptime_.c_older;
  for (int e = 0; e < kMaxTransportEquations; ++e) {
    const bool lev = ptime_.active && e < visc_->transport_equations && !vb.transport_n[e].empty();
    t.transport_n[e] = lev ? vb.transport_n[e].data() : nullptr;
    t.transport_nm1[e] = lev ? vb.transport_nm1[e].data() : nullptr;
  }
}

void FlowSolver::viscous_prepare() {
  ViscousState& V = *visc_;
  const double g = flow_.gamma, s = V.s_ratio;
  // Molecular viscosity (Sutherland) everywhere the flow state is defined
  // (interior and face ghosts; the unused corner ghosts keep mu = 1).
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
    const BlockData& b = blocks_[bi];
    double* mu = V.blocks[bi].mu.data();
    const double* r = b.w[0].data();
    const double* p = b.w[4].data();
    // Cell by cell, in parallel over chunks of 1024 cells.
    const int n = static_cast<int>(b.m.layout.padded_size()), chunks = (n + 1023) / 1024;
    for_lines(threads_, chunks, [&](int c0, int c1) {
      for (int c = 1024 * c0; c < std::min(n, 1024 * c1); ++c)
        mu[c] = r[c] > 0.0 && p[c] > 0.0 ? sutherland(g * p[c] / r[c], s) : 1.0;
    });
  }
  if (!V.model) return;
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) fill_turbulence_block(static_cast<int>(bi));
  // Transport ghosts: the halo exchange copies the donors; boundaries by the
  // SDK's rules (fill_transport_ghosts: two layers; the models read no more,
  // so further layers of a wide flux stencil repeat the second).
  std::vector<std::size_t> g0, g1, i0, i1;
  std::vector<double> un;
  for (int e = 0; e < V.transport_equations; ++e) {
    halo_.exchange_scalar([&](int block) { return V.blocks[block].transport[e].data(); });
    for (std::size_t n = 0; n < bcs_.size(); ++n) {
      const BoundaryPatchCells& pc = bcs_[n];
      double* q = V.blocks[pc.block].transport[e].data();
      const TransportBoundary kind = bc_of_[n]->transport_boundary();
      const BlockData& b = blocks_[pc.block];
      const auto& w = b.w;
      g0.clear();
      g1.clear();
      i0.clear();
      i1.clear();
      un.clear();
      for (const auto& c : pc.cells) {
        g0.push_back(c.ghost[0]);
        g1.push_back(c.ghost[1]);
        i0.push_back(c.inner[0]);
        i1.push_back(c.inner[1]);
        const std::size_t in = c.inner[0];
        // Relative to a moving boundary face (grid_flux along +dir).
        un.push_back(w[1][in] * c.nx + w[2][in] * c.ny + w[3][in] * c.nz - boundary_face_speed(b, pc, c));
      }
      fill_transport_ghosts(kind, V.variables[e], g0.size(), g0.data(), g1.data(), i0.data(), i1.data(), un.data(),
                            q);
      for (const auto& c : pc.cells)
        for (int l = 2; l < pc.layers; ++l) q[c.ghost[l]] = q[c.ghost[1]];
    }
  }
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi)
    V.model->eddy_viscosity(V.blocks[bi].tb, V.blocks[bi].mu_t.data());
  // mu_t ghosts: connections the donor, no-slip walls -interior (mu_t = 0 on
  // the wall face), elsewhere the adjacent interior cell.
  halo_.exchange_scalar([&](int block) { return V.blocks[block].mu_t.data(); });
  for (std::size_t n = 0; n < bcs_.size(); ++n) {
    const BoundaryPatchCells& pc = bcs_[n];
    double* mt = V.blocks[pc.block].mu_t.data();
    if (bc_of_[n]->is_no_slip()) {
      for (const auto& c : pc.cells)
        for (int l = 0; l < pc.layers; ++l) mt[c.ghost[l]] = -mt[c.inner[l]];
    } else {
      for (const auto& c : pc.cells)
        for (int l = 0; l < pc.layers; ++l) mt[c.ghost[l]] = mt[c.inner[0]];
    }
  }
}

void FlowSolver::viscous_residual_direction(BlockData& b, int bi, int dir) {
  // Thin-layer viscous flux (Eq. 2.12) through every face of direction `dir`,
  // boundary faces included (the ghosts carry the wall / far-field state).
  ViscousState& V = *visc_;
  ViscousBlock& vb = V.blocks[bi];
  const BlockLayout& L = b.m.layout;
  const int n = L.cells(dir), nf = n + 1;
  const std::size_t st = L.stride(dir);
  const double g = flow_.gamma, inv_re = 1.0 / V.re_a;
  const double pr = V.settings.prandtl, prt = V.settings.prandtl_turbulent;
  const double kfac = 1.0 / (g - 1.0);
  const double* vol = b.m.volume.data();
  const double* mu = vb.mu.data();
  const double* mt = vb.mu_t.data();
  for_lines(threads_, L.line_count(dir), [&](int l0, int l1) {
    for (int line = l0; line < l1; ++line) {
      int i, j, k;
      L.line_cell(dir, line, 0, i, j, k);
      const std::size_t base = L.idx(i, j, k) - st;  // cell -1 of the line
      const std::size_t off = static_cast<std::size_t>(nf) * line;
      const double* sx = b.m.sx[dir].data() + off;
      const double* sy = b.m.sy[dir].data() + off;
      const double* sz = b.m.sz[dir].data() + off;
      double* sigv = vb.sigma_v.data() + off;
      const int wlo = b.wall_lo[dir][line], whi = b.wall_hi[dir][line];
      for (int f = 0; f < nf; ++f) {
        const std::size_t cl = base + f * st, cr = cl + st;  // cells f - 1 and f
        // Face volume: the mean of the two cells (a ghost mirrors its interior cell).
        const double vf = f == 0 ? vol[cr] : f == n ? vol[cl] : 0.5 * (vol[cl] + vol[cr]);
        const double ax = sx[f], ay = sy[f], az = sz[f], s2 = ax * ax + ay * ay + az * az;
        const double ml = 0.5 * (mu[cl] + mu[cr]), mtf = 0.5 * (mt[cl] + mt[cr]);
        const double muf = (ml + mtf) * inv_re, kf = (ml / pr + mtf / prt) * inv_re * kfac;
        const double rl = b.w[0][cl], rr = b.w[0][cr];
        const double ul = b.w[1][cl], vl = b.w[2][cl], wl = b.w[3][cl];
        const double ur = b.w[1][cr], vr = b.w[2][cr], wr = b.w[3][cr];
        const double du = ur - ul, dv = vr - vl, dw = wr - wl;
        const double dt = g * (b.w[4][cr] / rr - b.w[4][cl] / rl);
        const double c = muf / vf, sdu = (ax * du + ay * dv + az * dw) / 3.0;
        const double tx = c * (s2 * du + ax * sdu), ty = c * (s2 * dv + ay * sdu), tz = c * (s2 * dw + az * sdu);
        const double e = 0.5 * ((ul + ur) * tx + (vl + vr) * ty + (wl + wr) * tz) + kf * s2 / vf * dt;
        // Viscous spectral radius of the face (for LU-SGS and the local time step).
        const double rf = 0.5 * (rl + rr);
        sigv[f] = std::max(4.0 / 3.0 * muf, g * kf * (g - 1.0)) * s2 / (vf * rf);
        if (f > 0) {
          b.res[1][cl] -= tx;
          b.res[2][cl] -= ty;
          b.res[3][cl] -= tz;
          b.res[4][cl] -= e;
        }
        if (f < n) {
          b.res[1][cr] += tx;
          b.res[2][cr] += ty;
          b.res[3][cr] += tz;
          b.res[4][cr] += e;
        }
        if (f == 0 && wlo >= 0) walls_[wlo].vflux = {0.0, tx, ty, tz, e};
        if (f == n && whi >= 0) walls_[whi].vflux = {0.0, tx, ty, tz, e};
      }
    }
  });
}

void FlowSolver::turbulence_advance() {
  ViscousState& V = *visc_;
  double sum = 0.0;
  std::size_t cells = 0;
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
    const double r = V.model->advance(V.blocks[bi].tb, V.blocks[bi].dt_local.data());
    const std::size_t nc = blocks_[bi].m.layout.cell_count();
    sum += r * r * static_cast<double>(nc);
    cells += nc;
  }
  V.turbulence_residual = std::sqrt(sum / static_cast<double>(cells));
}

}  // namespace rotorflow::flow
