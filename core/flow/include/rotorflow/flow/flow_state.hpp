#pragma once
// The flow solver's data: free-stream and wall conditions, the per-block state
// (conserved and primitive variables, residual, implicit correction, time
// levels) in the padded layout of rotorflow::BlockLayout, and what a solve
// reports (residual norms, forces, surface points). Kept apart from the solver
// class so boundary conditions, the halo exchange, loads and checkpoints can be
// written against the data alone.
#include <array>
#include <optional>
#include <cstddef>
#include <vector>

#include "rotorflow/flow/gas.hpp"
#include "rotorflow/flow/metrics.hpp"
#include "rotorflow/flow/viscous.hpp"

namespace rotorflow::flow {

struct FlowConditions {
  double mach = 0.5;
  double alpha_deg = 0.0;  // angle of attack in the x-y plane
  // Unit direction of the free stream in 3-D (a rotor in forward flight);
  // unset: (cos alpha, sin alpha, 0). Forces' cl/cd keep alpha's axes.
  std::optional<std::array<double, 3>> direction;
  double gamma = 1.4;
  // Far-field point-vortex correction for 2-D lifting airfoils (compressible
  // form of Thomas & Salas, AIAA J. 24(7), 1986): the far-field state gets the
  // velocity of a vortex of circulation Gamma = 0.5 M c CL at the reference point.
  bool farfield_vortex = false;
  // Slip-wall treatment. Extrapolated: ghost cells continue the interior
  // linearly (the limiter sees smooth data at the wall) and the wall face
  // carries only the pressure p_w S, p_w linearly extrapolated from the first
  // two cells. Mirror: ghost cells are mirror images and the flux scheme's
  // Riemann solution gives the wall flux. MirrorLinear: the normal velocity
  // as Mirror (reflected, so the wall face carries no mass flux), density,
  // pressure and tangential velocity of the ghosts continued linearly from the
  // first two cells (see mirror_linear_ghosts).
  enum class Wall { Extrapolated, Mirror, MirrorLinear };
  Wall wall = Wall::Mirror;
  // Wall pressure of forces and Cp: Flux = from the momentum flux the scheme
  // puts through the wall face (the Riemann pressure); Extrapolated = linear
  // extrapolation of the first two cells' pressure to the wall.
  enum class WallPressure { Flux, Extrapolated };
  WallPressure wall_pressure = WallPressure::Flux;
  double chord = 1.0;
  // Speed (Mach number) of the coefficients' dynamic pressure and of the
  // Reynolds number; 0: the free stream's. A hovering rotor (free stream at
  // rest) uses its tip Mach number.
  double reference_mach = 0.0;
  double coefficient_mach() const { return reference_mach > 0.0 ? reference_mach : mach; }
  double x_ref = 0.25, y_ref = 0.0, z_ref = 0.0;  // moment reference (quarter chord)
  // Thin-layer Navier-Stokes terms (viscous.hpp); reynolds 0 = Euler.
  ViscousSettings viscous;
  // Free-stream primitive state: rho = 1, |V| = M, p = 1/gamma (DESIGN.md §7).
  State freestream() const;
};

struct ResidualNorms {
  std::array<double, 5> l2{};   // RMS over cells of R/V per equation
  std::array<double, 5> max{};  // max |R/V| per equation
  // Where each equation's max is: {block, i, j, k}.
  std::array<std::array<int, 4>, 5> max_at{};
  // Location of the max of the density residual (= max_at[0]).
  int max_block = 0, max_i = 0, max_j = 0, max_k = 0;
};

struct Forces {
  double cl = 0, cd = 0, cm = 0;  // cm about the reference point, nose-up positive
  double cd_friction = 0;         // skin-friction part of cd (viscous runs; cd = pressure + friction)
  double cx = 0, cy = 0, cz = 0;  // body axes
};

struct SurfacePoint {
  double x, y, z, cp;
  // Skin friction |tau_t| / q_inf, signed by tau_t . (free-stream direction);
  // 0 for inviscid runs.
  double cf = 0.0;
};

// The force on the body through one wall face (pressure and viscous
// traction, the same terms as Forces) at the face centre.
struct WallFaceLoad {
  double x, y, z;     // face centre
  double fx, fy, fz;  // force on the body, rho_inf a_inf^2 L^2
  // Where the face is: block, the direction of its normal (0 = i, 1 = j,
  // 2 = k) and its low-corner node (i, j, k) (e.g. the spanwise strip k of a
  // C-H blade mesh's j = 0 wall).
  int block = 0, dir = 0;
  std::array<int, 3> node{};
};

struct BlockData {
  BlockMetrics m;
  std::array<std::vector<double>, 5> q;    // conserved, padded index (ghost entries unused)
  std::array<std::vector<double>, 5> w;    // primitive, padded index, ghosts from the BCs
  std::array<std::vector<double>, 5> res;  // sum of outward face fluxes, padded index
  std::array<std::vector<double>, 5> dq;   // LU-SGS correction, padded index (ghosts 0)
  std::vector<double> diag;                // LU-SGS scalar diagonal
  // Wall face numbers at the low/high end of each line per direction, -1 if none.
  std::array<std::vector<int>, 3> wall_lo, wall_hi;
  // Time-accurate runs on moving grids (dual time stepping, unsteady_driver.hpp).
  // Grid flux x~_t . S per face (face layout of the area vectors); empty on a fixed grid.
  std::array<std::vector<double>, 3> grid_flux;
  // Volumes of the physical-time term Vt^{n+1}, Vt^n, Vt^{n-1} (padded index).
  std::array<std::vector<double>, 3> vt;
  // Conserved state at t^n and t^{n-1} (padded index).
  std::array<std::vector<double>, 5> qn, qnm1;
  // Line-implicit inner solver (ImplicitScheme::LineLusgs): the direction of
  // its lines (normal to the block's walls) and the factored 5x5 blocks of
  // every line (block_tridiagonal.hpp; 25 doubles per cell, line-major:
  // cell m of line L at L * cells(line_dir) + m). Empty for point LU-SGS.
  int line_dir = 1;
  std::vector<double> line_sub, line_dinv, line_e;
};

// Inner (pseudo-time) solver of lusgs_iteration.
//   Lusgs: point LU-SGS (Eqs. 2.16-2.17), scalar diagonal.
//   LineLusgs: symmetric Gauss-Seidel over the lines of the wall-normal grid
//     direction with a 5x5 block-tridiagonal solve along each line (Euler
//     Jacobian with Roe-matrix dissipation 1/2 (A +/- |A|) and the exact
//     thin-layer viscous Jacobian, the no-slip wall implicit); the other
//     directions as in LU-SGS (line_implicit.cpp, core/flow/README.md).
enum class ImplicitScheme { Lusgs, LineLusgs };

// Physical-time term of the dual-time residual (BDF weights of core/motion):
//   R*(q) = (c_new Vt^{n+1} q + c_old Vt^n q^n + c_older Vt^{n-1} q^{n-1}) / dt + R(q).
struct PhysicalTimeTerm {
  bool active = false;
  double dt = 0.0;
  double c_new = 1.0, c_old = -1.0, c_older = 0.0;
};

}  // namespace rotorflow::flow
