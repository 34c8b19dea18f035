// Loads on the body: forces and moment from the wall faces' fluxes (the
// Riemann pressure the scheme puts through them, or the extrapolated wall
// pressure, plus the viscous traction), and the surface Cp and Cf.
#include <cmath>
#include <numbers>
#include <vector>

#include "face_position.hpp"
#include "rotorflow/flow/flow_solver.hpp"

namespace rotorflow::flow {

double FlowSolver::wall_pressure(const WallFace& wf) const {
  const auto& p = blocks_[wf.block].w[4];
  const double pw = 1.5 * p[wf.c0] - 0.5 * p[wf.c1];
  return pw > 0.0 ? pw : p[wf.c0];
}

// Force on the body through one wall face: the wall pressure relative to the
// free stream's, (p - p_inf) S (the Riemann pressure of the scheme's wall flux,
// or the extrapolated one), plus the viscous traction, and its friction part.
// p_inf drops out of a closed surface's total only when its area vectors sum
// to zero; an open wall (a flat plate, a wing or blade root on a symmetry
// plane) has no such luck, so it is subtracted face by face.
FlowSolver::FaceForce FlowSolver::face_force(const WallFace& wf) const {
  const BlockMetrics& M = blocks_[wf.block].m;
  // The flux along +dir is what leaves the low-end wall's fluid... with the
  // sign flipped: the force on the body is -F at a low-end wall, +F at a high end.
  const double s = wf.hi ? 1.0 : -1.0;
  const double sx = M.sx[wf.dir][wf.face], sy = M.sy[wf.dir][wf.face], sz = M.sz[wf.dir][wf.face];
  const double pinf = 1.0 / flow_.gamma;
  FaceForce f;
  if (flow_.wall_pressure == FlowConditions::WallPressure::Extrapolated) {
    const double dp = wall_pressure(wf) - pinf;
    f.total = {s * dp * sx, s * dp * sy, s * dp * sz};
  } else {
    f.total = {s * (wf.flux[1] - pinf * sx), s * (wf.flux[2] - pinf * sy), s * (wf.flux[3] - pinf * sz)};
  }
  if (visc_) {
    // Friction on the body: -s F_v.S (the traction tau.n of the fluid).
    f.friction = {-s * wf.vflux[1], -s * wf.vflux[2], -s * wf.vflux[3]};
    for (int m = 0; m < 3; ++m) f.total[m] += f.friction[m];
  }
  return f;
}

Forces FlowSolver::forces() const {
  double fx = 0, fy = 0, fz = 0, mz = 0;
  double fxv = 0, fyv = 0;  // friction part
  for (const auto& wf : walls_) {
    const BlockMetrics& M = blocks_[wf.block].m;
    const FaceForce f = face_force(wf);
    fx += f.total[0];
    fy += f.total[1];
    fz += f.total[2];
    fxv += f.friction[0];
    fyv += f.friction[1];
    mz += (M.fx[wf.dir][wf.face] - flow_.x_ref) * f.total[1] - (M.fy[wf.dir][wf.face] - flow_.y_ref) * f.total[0];
  }
  const double vref = flow_.coefficient_mach();
  const double qinf = 0.5 * vref * vref;  // rho_inf = 1, a_inf = 1
  const double ref = qinf * flow_.chord * span_;
  const double al = flow_.alpha_deg * std::numbers::pi / 180.0;
  Forces f;
  f.cx = fx / ref;
  f.cy = fy / ref;
  f.cz = fz / ref;
  f.cl = (-fx * std::sin(al) + fy * std::cos(al)) / ref;
  f.cd = (fx * std::cos(al) + fy * std::sin(al)) / ref;
  f.cm = -mz / (ref * flow_.chord);  // nose-up positive: a negative z moment
  f.cd_friction = (fxv * std::cos(al) + fyv * std::sin(al)) / ref;
  return f;
}

std::vector<SurfacePoint> FlowSolver::surface() const {
  std::vector<SurfacePoint> out;
  const double qinf = 0.5 * flow_.coefficient_mach() * flow_.coefficient_mach();
  for (const auto& wf : walls_) {
    const BlockMetrics& M = blocks_[wf.block].m;
    const double sx = M.sx[wf.dir][wf.face], sy = M.sy[wf.dir][wf.face], sz = M.sz[wf.dir][wf.face];
    const double p = flow_.wall_pressure == FlowConditions::WallPressure::Extrapolated
                         ? wall_pressure(wf)
                         : (wf.flux[1] * sx + wf.flux[2] * sy + wf.flux[3] * sz) / (sx * sx + sy * sy + sz * sz);
    // Skin friction: tangential part of the traction on the body, signed by
    // its component along the free stream.
    double cf = 0.0;
    if (visc_) {
      const double s = wf.hi ? 1.0 : -1.0, area = std::sqrt(sx * sx + sy * sy + sz * sz);
      const double tx = -s * wf.vflux[1] / area, ty = -s * wf.vflux[2] / area, tz = -s * wf.vflux[3] / area;
      const double nx = sx / area, ny = sy / area, nz = sz / area, tn = tx * nx + ty * ny + tz * nz;
      const double ux = tx - tn * nx, uy = ty - tn * ny, uz = tz - tn * nz;
      const double al = flow_.alpha_deg * std::numbers::pi / 180.0;
      const double along = ux * std::cos(al) + uy * std::sin(al);
      cf = (along < 0 ? -1.0 : 1.0) * std::sqrt(ux * ux + uy * uy + uz * uz) / qinf;
    }
    // DESIGN.md §5: z = 0 in 2-D (the face centre lies mid-layer).
    out.push_back({M.fx[wf.dir][wf.face], M.fy[wf.dir][wf.face], two_d_ ? 0.0 : M.fz[wf.dir][wf.face],
                   (p - 1.0 / flow_.gamma) / qinf, cf});
  }
  return out;
}

std::vector<WallFaceLoad> FlowSolver::wall_loads() const {
  // The per-face terms of forces(), before any reduction.
  std::vector<WallFaceLoad> out;
  out.reserve(walls_.size());
  for (const auto& wf : walls_) {
    const BlockMetrics& M = blocks_[wf.block].m;
    const FaceForce f = face_force(wf);
    const detail::FacePosition p = detail::face_position(M.layout, wf.dir, wf.face);
    const std::array<int, 3> node = detail::face_node(wf.dir, p.f, p.a, p.b);
    out.push_back({M.fx[wf.dir][wf.face], M.fy[wf.dir][wf.face], M.fz[wf.dir][wf.face], f.total[0], f.total[1],
                   f.total[2], wf.block, wf.dir, node});
  }
  return out;
}

}  // namespace rotorflow::flow
