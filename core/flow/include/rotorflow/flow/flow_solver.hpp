#pragma once
// Finite-volume flow solver on multi-block structured grids (thesis Sections
// 2.2.1-2.2.3): cell-centred conserved variables, inviscid fluxes from a
// FluxScheme plugin called once per grid line, thin-layer viscous terms with a
// TurbulenceModel plugin, ghost cells filled by the halo exchange and the
// boundary-condition objects, point and line LU-SGS implicit iterations
// (Eqs. 2.16-2.17), dual time stepping on moving grids and an explicit SSP-RK3
// step. One code path for 2-D (one cell layer, no k work) and 3-D blocks.
//
// Where each responsibility lives (core/flow/src): flow_solver.cpp (set-up,
// state, residual assembly, update), ghost_cells.cpp + bc/ (boundary
// conditions), halo_exchange.cpp, inviscid_residual.cpp, residual_norms.cpp,
// lusgs.cpp and line_implicit.cpp (implicit operators), dual_time.cpp,
// viscous_setup.cpp and viscous_terms.cpp (viscous + turbulence coupling),
// loads.cpp (forces, surface), checkpoint.cpp. Drivers: steady_driver,
// unsteady_driver, and the FlowSession that case kinds and couplings use.
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rotorflow/flow/boundary_condition.hpp"
#include "rotorflow/flow/boundary_conditions.hpp"
#include "rotorflow/flow/flow_state.hpp"
#include "rotorflow/flow/halo_exchange.hpp"
#include "rotorflow/grid/structured_grid.hpp"
#include "rotorflow/motion/gcl_time_metrics.hpp"
#include "rotorflow/motion/rotating_frame.hpp"
#include "rotorflow/sdk/flux_scheme.hpp"

namespace rotorflow::motion {
class GclTimeMetrics;
}

namespace rotorflow::flow {

// Hash of a grid's block sizes, node coordinates and patches (checkpoint.cpp).
std::uint64_t grid_fingerprint(const grid::Grid& grid);

class FlowSolver {
 public:
  // Throws GridError for bad metrics, faces without a condition or bad patches.
  FlowSolver(const grid::Grid& grid, const FlowConditions& flow,
              std::shared_ptr<const FluxScheme> flux, int threads = 1);

  void set_freestream();
  // Sets every cell from a function of the cell centre (primitive variables).
  template <class F>
  void set_state(F&& prim_of_xyz) {
    update_state([&](double x, double y, double z, const State&) { return prim_of_xyz(x, y, z); });
  }
  // Replaces every cell's primitive state by f(x, y, z, current primitive state)
  // (e.g. a vortex superposed on a converged flow, cases/avi_naca0012_resolved.info).
  template <class F>
  void update_state(F&& f) {
    for (auto& b : blocks_) {
      const BlockLayout& L = b.m.layout;
      for (int k = 0; k < L.ck; ++k)
        for (int j = 0; j < L.cj; ++j)
          for (int i = 0; i < L.ci; ++i) {
            const std::size_t c = L.idx(i, j, k);
            const State w = {b.w[0][c], b.w[1][c], b.w[2][c], b.w[3][c], b.w[4][c]};
            set_cell(b, c, f(b.m.xc[c], b.m.yc[c], b.m.zc[c], w));
          }
    }
  }

  // Ghost cells, then the residual R = sum of outward fluxes of every cell; also
  // records the wall fluxes the forces are integrated from.
  void compute_residual();
  ResidualNorms residual_norms() const;

  // One LU-SGS iteration with local time stepping at `cfl` (compute_residual
  // first, then the two sweeps, then the update). Returns false, and leaves the
  // state unchanged, if the update would give a non-positive density/pressure
  // or a NaN.
  bool lusgs_iteration(double cfl);
  // Inner solver of lusgs_iteration (default: point LU-SGS).
  void set_implicit_scheme(ImplicitScheme s) {
    implicit_ = s;
    line_stale_ = true;
  }
  ImplicitScheme implicit_scheme() const { return implicit_; }
  // LineLusgs: assemble and factor the line operators every `n` iterations
  // (1: every iteration; n > 1 keeps the factored blocks of an earlier state,
  // a chord-Newton approximation: same residual, same converged state, a
  // cheaper iteration). A new physical step, a restart or a state change
  // through set_state/update_state always refactors. ConfigError for n < 1.
  void set_line_refresh(int n);
  int line_refresh() const { return line_refresh_; }
  // Dual time stepping (thesis Section 2.2.2, BDF2 with Newton subiterations):
  // once per physical step, before the subiterations. Shifts the time levels
  // (q^{n-1} <- q^n <- q), takes the grid at t^{n+1} (metrics S^{n+1}, V^{n+1},
  // boundary normals) and the GCL grid fluxes, volumes and BDF weights of `gcl`
  // (already advanced to t^{n+1}). From then on compute_residual() returns
  // R*(q) and lusgs_iteration() is one Newton subiteration: LU-SGS in pseudo
  // time with local steps at `cfl`, diagonal + c_new Vt^{n+1}/dt, spectral radii
  // of the velocity relative to the moving face. Slip walls move with the
  // normal speed grid_flux/|S|. Throws GridError if the grid's topology changed.
  void begin_physical_step(const grid::Grid& grid_new, const motion::GclTimeMetrics& gcl);
  const PhysicalTimeTerm& physical_time() const { return ptime_; }
  // Viscous runs on moving grids: the grid velocity of the no-slip wall faces
  // at t^{n+1}, from the wall face centres of the grid at t^{n+1} + h and
  // t^{n+1} - h (central difference, `two_h` = 2h); its wall-normal component
  // is replaced by the GCL grid flux / |S| so the wall face carries no mass
  // flux. Call after begin_physical_step. The no-slip ghosts then give the
  // fluid the wall's velocity (u = x_t at the wall face).
  void set_wall_velocity(const grid::Grid& plus, const grid::Grid& minus, double two_h);
  // Steady flow in a rotating frame (hover; motion/rotating_frame.hpp), the
  // grid fixed in the frame and the absolute velocity as the variable: every
  // face gets the grid flux of the frame velocity omega x (x - origin) (exact,
  // so the free stream at rest is preserved to round-off), the momentum
  // residual the source V rho omega x u, the implicit diagonal |omega| V (the
  // source's spectral radius: lets the local pseudo-time steps of the far
  // field exceed 1/|omega| without changing the converged state), and viscous
  // runs' no-slip walls the frame velocity. `grid` is the solver's grid.
  // Time-accurate steps are for grids moving in the inertial frame:
  // begin_physical_step refuses a solver with a rotating frame.
  // `field` (optional): an external velocity u' (a vortex wake, in the
  // frame's axes) by the field velocity approach (Eqs. 2.20-2.21): every
  // face's grid flux gets -u' . S at its centre. Steady, so there is no
  // apparent volume to absorb the discrete divergence of u': a non-uniform u'
  // would leave that discrete divergence as a mass source; the residual gets
  // q times each cell's outward sum of grid fluxes instead, the steady limit of
  // the thesis's apparent volume (d(Vt q)/dt = q sum(grid flux) for a steady
  // q), so a uniform state stays exact whatever u' (a vortex filament crossing
  // a coarse cell included). Call again to replace u' (e.g. after a wake update).
  void set_rotating_frame(const grid::Grid& grid, const motion::RotatingFrame& frame,
                          const motion::FieldVelocity& field = {});
  const std::optional<motion::RotatingFrame>& rotating_frame() const { return frame_; }
  // Viscous runs: the no-slip wall faces move with velocity(face centre); the
  // wall-normal part is replaced by the grid flux / |S| as in set_wall_velocity.
  void set_wall_velocity(const std::function<std::array<double, 3>(const std::array<double, 3>&)>& velocity);
  // One explicit SSP-RK3 step of global time step dt (time-accurate).
  void rk3_step(double dt);
  // Largest stable explicit global time step at `cfl`.
  double global_time_step(double cfl);

  // From the wall fluxes of the last compute_residual().
  Forces forces() const;
  std::vector<SurfacePoint> surface() const;

  // Viscous runs (flow.viscous.active()): the turbulence model supplying mu_t
  // (nullptr or a model without eddy viscosity: laminar). Sets the transport
  // variables to their free-stream values. Call before the first iteration.
  void set_turbulence_model(std::shared_ptr<TurbulenceModel> model);
  bool viscous() const { return visc_ != nullptr; }
  const ViscousState* viscous_state() const { return visc_.get(); }
  ViscousState* viscous_state() { return visc_.get(); }

  // Point-vortex far-field correction uses this lift coefficient.
  void set_vortex_cl(double cl) { vortex_cl_ = cl; }
  double vortex_cl() const { return vortex_cl_; }

  // Binary checkpoint: state of every cell plus `extra` driver values, written
  // atomically. load_checkpoint throws IoError for a missing/mismatching file.
  // Time-accurate runs also store q^n, q^{n-1} and `aux` (the driver's GCL state).
  void save_checkpoint(const std::filesystem::path& path, const std::vector<double>& extra,
                       const std::vector<double>* aux = nullptr) const;
  std::vector<double> load_checkpoint(const std::filesystem::path& path, std::vector<double>* aux = nullptr);
  // The same record in memory (FlowSession::state()); `name` labels errors.
  // Format 2: a fingerprint of the grid and the equations, and a checksum of
  // the payload, both verified (IoError naming the file) before anything is
  // read; the state read must be physical (positive density and pressure).
  std::string checkpoint_bytes(const std::vector<double>& extra, const std::vector<double>* aux = nullptr) const;
  std::vector<double> restore_checkpoint_bytes(const std::string& bytes, const std::string& name,
                                               std::vector<double>* aux = nullptr);

  // Loads of every wall face on the body (pressure + viscous traction, solver
  // units: rho_inf a_inf^2 times grid length^2), from the last compute_residual().
  std::vector<WallFaceLoad> wall_loads() const;

  const std::vector<BlockData>& blocks() const { return blocks_; }
  std::vector<BlockData>& blocks() { return blocks_; }
  const FlowConditions& flow() const { return flow_; }
  std::size_t cell_count() const;
  bool two_dimensional() const { return two_d_; }
  // Ghost layers of every block (the flux scheme's stencil half width, two at least).
  int ghost_layers() const { return ghosts_; }
  const FluxScheme& flux() const { return *flux_; }
  // Primitive state of interior cell (i, j, k) of block b.
  State primitive(int b, int i, int j, int k) const;

 private:
  void set_cell(BlockData& b, std::size_t c, const State& prim);
  void apply_boundary_conditions();
  void residual_direction(BlockData& b, int dir);
  void lusgs_sweeps(BlockData& b, double cfl);
  // Scalar diagonal (V/dtau + 1/2 sum sigma (1 + eps) + sigma_v + BDF term) and
  // the viscous local time step; line: V/dtau + BDF term only (the line
  // solver adds its 5x5 Jacobian blocks).
  void implicit_diagonal(BlockData& b, double cfl, bool line);
  // Line-implicit sweeps (line_implicit.cpp); false if a line block is singular.
  bool line_sweeps(BlockData& b, double cfl, bool refactor);
  void line_factor(BlockData& b);
  // Viscous terms (viscous_terms.cpp).
  void setup_viscous(const grid::Grid& grid);
  void viscous_prepare();  // mu, transport ghosts, mu_t (after the flow ghosts)
  void viscous_residual_direction(BlockData& b, int block, int dir);
  void fill_turbulence_block(int block);
  void turbulence_advance();
  void compute_wall_distance(const grid::Grid& grid);
  void viscous_begin_step(const grid::Grid& grid_new, bool first);
  void save_transport(std::string& s) const;
  void load_transport(const std::string& s, std::size_t& pos, const std::string& name);
  std::shared_ptr<ViscousState> visc_;

  FlowConditions flow_;
  std::shared_ptr<const FluxScheme> flux_;
  int threads_ = 1;
  bool two_d_ = false;
  // What a checkpoint must match: the grid (at construction) and the equations.
  std::uint64_t grid_fingerprint_ = 0;
  std::uint64_t fingerprint() const;
  int ghosts_ = 2;  // ghost layers of every block: ghost_layers_for(flux stencil half width)
  std::vector<BlockData> blocks_;
  // Physical boundary patches and their conditions (parallel vectors), and the
  // connections / periodic faces.
  std::vector<BoundaryPatchCells> bcs_;
  std::vector<const BoundaryCondition*> bc_of_;
  HaloExchange halo_;
  void set_boundaries(const grid::Grid& grid, const std::vector<BlockMetrics>& metrics);
  struct WallFace {
    int block, dir;
    std::size_t face;
    bool hi;
    std::size_t c0, c1;  // first and second cell from the wall
    std::array<double, 5> flux{};
    std::array<double, 5> vflux{};  // viscous flux F_v.S (along +dir), viscous runs
  };
  std::vector<WallFace> walls_;
  double wall_pressure(const WallFace& wf) const;
  struct FaceForce {
    std::array<double, 3> total{}, friction{};
  };
  FaceForce face_force(const WallFace& wf) const;
  double span_ = 1.0;
  double vortex_cl_ = 0.0;
  PhysicalTimeTerm ptime_;
  std::optional<motion::RotatingFrame> frame_;
  // Per block, padded cell index: the outward sum of the frame's grid fluxes
  // (zero to round-off without a field velocity).
  std::vector<std::vector<double>> frame_divergence_;
  void add_rotation_source();
  void store_wall_velocity(const WallFace& wf, std::array<double, 3> v);
  ImplicitScheme implicit_ = ImplicitScheme::Lusgs;
  int line_refresh_ = 1;
  int line_age_ = 0;         // iterations since the last line factorisation
  bool line_stale_ = true;   // refactor at the next line iteration
  bool has_levels_ = false;  // q^n, q^{n-1} hold time levels (after a step or a restart)
  void add_physical_time_term();
};

}  // namespace rotorflow::flow
