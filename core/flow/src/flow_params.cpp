#include "rotorflow/flow/flow_params.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/sdk/flux_scheme.hpp"
#include "rotorflow/sdk/turbulence_model.hpp"

namespace rotorflow::flow {

BlockSpec flux_block_spec(const std::string& default_plugin) {
  BlockSpec b;
  b.name = "flux";
  b.doc = "inviscid numerical flux";
  b.plugin_kind = FluxScheme::kKind;
  b.default_plugin = default_plugin;
  return b;
}

BlockSpec turbulence_block_spec(const std::string& default_plugin) {
  BlockSpec b;
  b.name = "turbulence";
  b.doc = "turbulence model (none for Euler)";
  b.plugin_kind = TurbulenceModel::kKind;
  b.default_plugin = default_plugin;
  return b;
}

void add_gas_and_viscous_keys(ParamSchema& s) {
  s.add_real("gamma", 1.4).range(1, 2, false, true).with_unit("-").with_doc("ratio of specific heats");
  s.add_choice("wall_pressure", {"flux", "extrapolated"}, "flux")
      .with_doc("wall pressure of forces and Cp: the scheme's wall flux (consistent with the discrete momentum "
                "balance) or the first two cells' pressure extrapolated to the wall");
  s.add_choice("slip_wall", {"mirror", "mirror_linear"}, "mirror")
      .with_doc("inviscid-wall ghost cells: mirror images of the first two cells, or mirror_linear: normal "
                "velocity mirrored, density, pressure and tangential velocity continued linearly across the "
                "wall (MUSCL keeps the first cell second order in the wall-normal direction)");
  // Viscous flow (thin-layer Navier-Stokes, issue 4): given reynolds, the run is viscous.
  s.add_real("reynolds").range(0, 1e10, false, true).with_unit("-")
      .with_doc("Reynolds number per unit grid length (per chord), based on the reference speed (V_inf; a "
                "rotor: the tip speed); given: viscous (thin-layer Navier-Stokes) run, no-slip walls; absent: Euler");
  s.add_real("temperature_k", 288.15).range(0, 5000, false, true).with_unit("K")
      .with_doc("free-stream static temperature (Sutherland's law; TMR: 540 R = 300 K)");
  s.add_real("prandtl", 0.72).range(0, 100, false, true).with_unit("-").with_doc("laminar Prandtl number");
  s.add_real("prandtl_turbulent", 0.9).range(0, 100, false, true).with_unit("-")
      .with_doc("turbulent Prandtl number");
  s.add_real("wall_temperature_k", 0.0).at_least(0).with_unit("K")
      .with_doc("no-slip wall temperature; 0: adiabatic walls");
  s.add_choice("viscous_direction", {"auto", "i", "j", "k"}, "auto")
      .with_doc("thin-layer grid direction; auto: normal to each block's no-slip walls (j without walls)");
}

void gas_and_viscous_from(const Params& fp, FlowConditions& fc) {
  fc.gamma = fp.real("gamma");
  if (fp.text("wall_pressure") == "extrapolated") fc.wall_pressure = FlowConditions::WallPressure::Extrapolated;
  if (fp.text("slip_wall") == "mirror_linear") fc.wall = FlowConditions::Wall::MirrorLinear;
  if (fp.has("reynolds")) {
    fc.viscous.reynolds = fp.real("reynolds");
    fc.viscous.temperature_k = fp.real("temperature_k");
    fc.viscous.prandtl = fp.real("prandtl");
    fc.viscous.prandtl_turbulent = fp.real("prandtl_turbulent");
    fc.viscous.wall_temperature_k = fp.real("wall_temperature_k");
    const std::string& vd = fp.text("viscous_direction");
    fc.viscous.direction = vd == "i" ? 0 : vd == "j" ? 1 : vd == "k" ? 2 : -1;
  }
}

ParamSchema flow_schema() {
  ParamSchema s;
  s.add_real("mach").make_required().range(0, 5, false, true).with_unit("-").with_doc("free-stream Mach number");
  s.add_real("alpha_deg", 0.0).range(-90, 90).with_unit("deg").with_doc("angle of attack");
  s.add_bool("farfield_vortex", false)
      .with_doc("point-vortex correction of the far-field state (2-D lifting airfoils)");
  s.add_real("x_ref", 0.25).with_unit("chord").with_doc("moment reference point x (quarter chord)");
  s.add_real("y_ref", 0.0).with_unit("chord").with_doc("moment reference point y");
  add_gas_and_viscous_keys(s);
  s.add_real("ref_length", 1.0).range(0, 1e6, false, true).with_unit("grid units")
      .with_doc("reference length of the force coefficients (chord; the TMR flat plate: 2)");
  return s;
}

ParamSchema solver_schema() {
  ParamSchema s;
  s.add_choice("mode", {"steady", "unsteady"}, "steady")
      .with_doc("steady: LU-SGS with local time stepping; unsteady: BDF2 dual time stepping (Newton "
                "subiterations with LU-SGS in pseudo time) on the grid moved by the motion block");
  s.add_real("cfl", 20.0).range(0, 1e6, false, true).with_unit("-")
      .with_doc("CFL number after the ramp (unsteady: pseudo-time CFL of the subiterations)");
  s.add_choice("implicit", {"lusgs", "line_lusgs"}, "lusgs")
      .with_doc("inner implicit solver: lusgs = point LU-SGS (Eqs. 2.16-2.17); line_lusgs = LU-SGS with 5x5 "
                "block-tridiagonal solves along the grid lines normal to the walls (Euler Jacobian with Roe-matrix "
                "dissipation, exact thin-layer viscous Jacobian, implicit no-slip wall; core/flow/README.md); "
                "try cfl 100-500");
  s.add_int("point_start", 0).at_least(0)
      .with_doc("implicit line_lusgs, steady iterations: the first N use the point LU-SGS (a robust start from the "
                "free stream at high incidence, where the line operator can diverge), then line_lusgs; 0: none");
  s.add_int("line_refresh", 1).at_least(1)
      .with_doc("implicit line_lusgs: assemble and factor the line operators every N iterations (1: every "
                "iteration; N > 1 reuses them, a chord-Newton approximation with the same converged state)");
  s.add_real("dt", 0.05).range(0, 1e3, false, true).with_unit("c / a_inf").with_doc("unsteady: physical time step");
  s.add_int("steps", 200).at_least(1).with_doc("unsteady: physical time steps");
  s.add_int("order", 2).at_least(1).with_doc("unsteady: BDF order, 1 or 2 (2 starts with one BDF1 step)");
  s.add_int("subiterations", 20).at_least(1).with_doc("unsteady: Newton subiterations per physical step (at most)");
  s.add_real("subiteration_tolerance", 1e-2).range(0, 1, false, true).with_unit("-")
      .with_doc("unsteady: a step's subiterations stop when the L2 density residual R*/V fell by this factor");
  s.add_int("steady_start", 0).at_least(0)
      .with_doc("unsteady: steady LU-SGS iterations at the initial position before time stepping "
                "(the flow the step, gust or motion starts from)");
  s.add_real("cfl_start", 2.0).range(0, 1e6, false, true).with_unit("-").with_doc("CFL number of the first iteration");
  s.add_int("cfl_ramp", 100).at_least(0).with_doc("iterations of the linear CFL ramp");
  s.add_int("max_iterations", 2000).at_least(1).with_doc("iteration limit");
  s.add_real("residual_drop", 10.0).range(0, 20, false, true).with_unit("orders")
      .with_doc("converged when the L2 density residual fell by this many orders");
  s.add_real("force_tolerance", 0.0).at_least(0).with_unit("-")
      .with_doc("> 0: also converged when CL, CD, CM vary less than this over force_window iterations");
  s.add_int("force_window", 100).at_least(2).with_doc("iterations of the force-tolerance window");
  return s;
}

ParamSchema output_schema() {
  ParamSchema s;
  s.add_int("every", 0).at_least(0).with_doc("checkpoint every N iterations (0: only at the end)");
  s.add_bool("vtk", true).with_doc("write flow.vts");
  s.add_bool("plot3d", true).with_doc("write grid.xyz and solution.q");
  s.add_bool("subiterations", false)
      .with_doc("unsteady: write subiterations.csv, one row per Newton subiteration (residuals before its update, "
                "location of the largest density residual, forces)");
  s.add_real_list("cf_at_x")
      .with_doc("viscous runs: summary.json gets cf_at_xX, the skin friction linearly interpolated between "
                "the wall face centres bracketing x = X (the first bracket along the wall)");
  return s;
}

FlowConditions flow_conditions_from(const Params& fp) {
  FlowConditions fc;
  // (airfoil_table: mach and alpha_deg are set per point, not in the block.)
  if (fp.has("mach")) fc.mach = fp.real("mach");
  if (fp.has("alpha_deg")) fc.alpha_deg = fp.real("alpha_deg");
  fc.farfield_vortex = fp.flag("farfield_vortex");
  fc.x_ref = fp.real("x_ref");
  fc.y_ref = fp.real("y_ref");
  fc.chord = fp.real("ref_length");
  gas_and_viscous_from(fp, fc);
  return fc;
}

SessionOptions session_options_from(const Params& sp, int threads) {
  SessionOptions o;
  o.implicit = sp.text("implicit") == "line_lusgs" ? ImplicitScheme::LineLusgs : ImplicitScheme::Lusgs;
  o.line_refresh = static_cast<int>(sp.integer("line_refresh"));
  o.threads = threads;
  return o;
}

namespace {
// What a steady run and the steady start of a time-accurate run share: the
// CFL ramp, the residual criterion, the point-LU-SGS start.
SteadySettings steady_iterations_from(const Params& sp, const char* iterations_key) {
  SteadySettings st;
  st.cfl = sp.real("cfl");
  st.cfl_start = std::min(sp.real("cfl_start"), st.cfl);
  st.cfl_ramp_iterations = static_cast<int>(sp.integer("cfl_ramp"));
  st.max_iterations = static_cast<int>(sp.integer(iterations_key));
  st.residual_drop = sp.real("residual_drop");
  st.point_start = static_cast<int>(sp.integer("point_start"));
  return st;
}
}  // namespace

SteadySettings steady_settings_from(const Params& sp, const Params& op, const std::filesystem::path& checkpoint) {
  SteadySettings st = steady_iterations_from(sp, "max_iterations");
  st.force_tolerance = sp.real("force_tolerance");
  st.force_window = static_cast<int>(sp.integer("force_window"));
  st.checkpoint_every = static_cast<int>(op.integer("every"));
  st.checkpoint = checkpoint;
  return st;
}

SteadySettings steady_start_settings_from(const Params& sp) { return steady_iterations_from(sp, "steady_start"); }

UnsteadySettings unsteady_settings_from(const Params& sp, const Params& op, const std::filesystem::path& checkpoint) {
  UnsteadySettings us;
  us.dt = sp.real("dt");
  if (sp.has("steps")) us.steps = static_cast<int>(sp.integer("steps"));
  us.order = static_cast<int>(sp.integer("order"));
  us.subiterations = static_cast<int>(sp.integer("subiterations"));
  us.subiteration_tolerance = sp.real("subiteration_tolerance");
  us.cfl = sp.real("cfl");
  us.checkpoint_every = static_cast<int>(op.integer("every"));
  us.checkpoint = checkpoint;
  if (us.order != 1 && us.order != 2)
    throw ConfigError(fmt::format("solver.order: expected 1 or 2, got {}", us.order));
  return us;
}

}  // namespace rotorflow::flow
