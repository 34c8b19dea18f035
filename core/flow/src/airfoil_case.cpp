// The `airfoil` case kind: its blocks, and the steady run through a
// FlowSession (the time-accurate run is airfoil_unsteady.cpp).
#include "rotorflow/flow/airfoil_case.hpp"

#include <chrono>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <tbb/task_arena.h>

#include "airfoil_unsteady.hpp"
#include "rotorflow/core/output.hpp"
#include "rotorflow/flow/flow_outputs.hpp"
#include "rotorflow/flow/flow_params.hpp"
#include "rotorflow/flow/flow_session.hpp"
#include "rotorflow/grid/airfoil_grid.hpp"
#include "rotorflow/motion/motion_block.hpp"
#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/sdk/flux_scheme.hpp"
#include "rotorflow/sdk/turbulence_model.hpp"

namespace rotorflow {
namespace flow {

namespace {
// The case kind's default plugins (its specification below is the one place
// that names them): Roe's flux, and the turbulence plugin of Euler runs.
constexpr const char* kDefaultFlux = "roe";
constexpr const char* kEulerTurbulence = "none";
}  // namespace

CaseKind airfoil_case_kind() {
  CaseKind k;
  k.name = "airfoil";
  k.doc = "Euler or thin-layer Navier-Stokes (flow.reynolds, turbulence plugin) flow around a 2-D airfoil or a PLOT3D grid: steady CL, CD, CM, Cp (thesis Sections 2.2.1-2.2.4), or time-accurate "
          "on a moving grid with indicial-step / gust / convecting-vortex field velocities or a resolved vortex (vortex block; Sections 2.2.2-2.2.3, 3.2, App. D): loads.csv";
  BlockSpec geometry = grid::geometry_block_spec();
  geometry.required = false;  // a PLOT3D mesh needs no geometry block
  k.blocks.push_back(geometry);
  k.blocks.push_back(grid::mesh_block_spec());
  BlockSpec flow;
  flow.name = "flow";
  flow.doc = "free-stream conditions (rho_inf = 1, a_inf = 1, p_inf = 1/gamma, chord 1)";
  flow.required = true;
  flow.schema = flow_schema();
  k.blocks.push_back(flow);
  k.blocks.push_back(flux_block_spec(kDefaultFlux));
  k.blocks.push_back(turbulence_block_spec(kEulerTurbulence));
  BlockSpec solver;
  solver.name = "solver";
  solver.doc = "implicit solver (LU-SGS, Eqs. 2.16-2.17)";
  solver.schema = solver_schema();
  k.blocks.push_back(solver);
  BlockSpec output;
  output.name = "output";
  output.doc = "outputs and checkpoints";
  output.schema = output_schema();
  k.blocks.push_back(output);
  k.blocks.push_back(motion::motion_block_spec());
  BlockSpec indicial;
  indicial.name = "indicial";
  indicial.doc = "unsteady: step change in angle of attack at t = 0 by the field velocity approach (App. D.1)";
  indicial.schema.add_real("step_deg", 1.0).range(-20, 20).with_unit("deg").with_doc("step in alpha");
  k.blocks.push_back(indicial);
  BlockSpec gust;
  gust.name = "gust";
  gust.doc = "unsteady: sharp-edged vertical gust travelling at speed ratio lambda = V/(V + V_g) by the field "
             "velocity approach (App. D.2)";
  gust.schema.add_real("speed_ratio", 1.0).range(0, 1e3, false, true).with_unit("-")
      .with_doc("lambda = V/(V + V_g); 1: frozen gust (Kussner), -> 0: step in alpha");
  gust.schema.add_real("amplitude_deg", 1.0).range(-20, 20).with_unit("deg").with_doc("gust angle atan(v_g/V)");
  gust.schema.add_real("start_distance", 15.0).range(0, 1e3, false, true).with_unit("c")
      .with_doc("front position upstream of the leading edge at t = 0");
  k.blocks.push_back(gust);
  BlockSpec vortex;
  vortex.name = "vortex";
  vortex.doc = "unsteady: airfoil-vortex interaction (Section 3.2.1), the vortex of Eq. 2.26 convecting with the "
               "free stream, by the field velocity approach or resolved by the grid";
  vortex.schema.add_choice("method", {"field_velocity", "resolved"}, std::string("field_velocity"))
      .with_doc("field_velocity: the vortex's velocity enters as apparent grid velocity (its path is prescribed); "
                "resolved: the vortex is superposed on the initial flow and convected by the solver (refine the grid "
                "along its path)");
  vortex.schema.add_real("strength", -0.2).range(-5, 5).with_unit("-")
      .with_doc("Gamma / (V c), positive counter-clockwise (x downstream, y up)");
  vortex.schema.add_real("core_radius", 0.05).range(0, 10, false, true).with_unit("c").with_doc("r_c of Eq. 2.26");
  vortex.schema.add_real("x0", -5.0).with_unit("c").with_doc("vortex centre x at t = 0 (leading edge at 0)");
  vortex.schema.add_real("miss_distance", -0.25).with_unit("c").with_doc("vortex centre y (below the chord: < 0)");
  k.blocks.push_back(vortex);
  k.run = run_airfoil;
  k.restartable = true;
  k.estimate_memory = [](const Case& c) { return std::vector<MemoryItem>{grid::mesh_memory_estimate(c, kFlowBytesPerNode)}; };
  return k;
}

namespace {
// Errors of the grid module name what is wrong, not where in the case file:
// "FILE: mesh.file: ..." (PLOT3D) or "FILE: mesh: ..." (a generated C-mesh).
template <class E>
[[noreturn]] void rethrow_in_mesh_block(const Case& c, const E& e) {
  const std::string m = e.what();
  if (m.rfind(c.file, 0) == 0) throw E(m);
  const bool plot3d = c.params("mesh").has("type") && c.params("mesh").text("type") == "plot3d";
  // A coordinate file's own errors start with its path.
  const Params* geo = c.has("geometry") ? &c.params("geometry") : nullptr;
  const bool from_airfoil_file =
      geo && ((geo->has("file") && m.find(geo->text("file")) != std::string::npos) ||
              (geo->has("airfoil") && m.find(geo->text("airfoil")) != std::string::npos));
  const bool names_block = m.rfind("mesh.", 0) == 0 || m.rfind("mesh:", 0) == 0 || m.rfind("geometry.", 0) == 0 ||
                           m.rfind("geometry:", 0) == 0;
  const std::string where = names_block ? ""
                            : from_airfoil_file                                      ? "geometry: "
                            : plot3d                                                 ? "mesh.file: "
                                                                                     : "mesh: ";
  throw E(c.file + ": " + where + m);
}
}  // namespace

grid::Grid airfoil_case_grid(const Case& c, bool viscous_run, Progress& progress) {
  grid::Grid g;
  try {
    g = grid::build_airfoil_grid(c.params("geometry"), c.params("mesh"),
                                 [&](const std::string& p) { return c.resolve_path(p); });
  } catch (const ConfigError& e) {
    rethrow_in_mesh_block(c, e);
  } catch (const GridError& e) {
    rethrow_in_mesh_block(c, e);
  } catch (const IoError& e) {
    rethrow_in_mesh_block(c, e);
  }
  int viscous = 0;
  for (auto& p : g.patches)
    if (p.type == grid::BcType::ViscousWall) ++viscous;
  if (viscous_run) {
    if (viscous == 0)
      throw ConfigError(fmt::format("{}: flow.reynolds given but the grid has no no-slip wall (mesh.wall viscous)",
                                    c.file));
  } else {
    // Euler: no-slip walls of a viscous grid (e.g. an NMF's viscous_wall) are slip walls here.
    for (auto& p : g.patches)
      if (p.type == grid::BcType::ViscousWall) p.type = grid::BcType::InviscidWall;
    if (viscous > 0)
      progress.message(fmt::format("{} viscous wall patch(es) of the grid treated as slip walls (Euler)", viscous));
  }
  return g;
}

FlowModels airfoil_case_models(const Case& c, const Registry& registry, bool viscous_run) {
  const std::string turb_plugin = c.has("turbulence") ? c.block("turbulence").plugin : std::string();
  if (!viscous_run && !turb_plugin.empty() && turb_plugin != kEulerTurbulence)
    throw ConfigError(fmt::format("{}: turbulence (plugin {}) needs a viscous run: give flow.reynolds "
                                  "(or use plugin none for Euler)",
                                  c.file, turb_plugin));
  FlowModels models;
  models.flux = c.create<FluxScheme>(registry, "flux");
  if (viscous_run) models.turbulence = c.create<TurbulenceModel>(registry, "turbulence");
  return models;
}

RunStatus run_airfoil(RunContext& ctx) {
  const Case& c = ctx.c;
  const Params& fp = c.params("flow");
  const bool viscous_run = fp.has("reynolds");
  const std::string turb_plugin = c.has("turbulence") ? c.block("turbulence").plugin : std::string();
  FlowModels models = airfoil_case_models(c, ctx.registry, viscous_run);
  grid::Grid g = airfoil_case_grid(c, viscous_run, ctx.progress);
  const FlowConditions fc = flow_conditions_from(fp);
  const int threads = ctx.threads > 0 ? ctx.threads : tbb::this_task_arena::max_concurrency();
  const Params& sp = c.params("solver");
  const SessionOptions options = session_options_from(sp, threads);
  if (sp.text("mode") == "unsteady") return run_airfoil_unsteady(ctx, std::move(g), fc, std::move(models), options);
  for (const char* b : {"indicial", "gust", "vortex"})
    if (c.has(b)) throw ConfigError(fmt::format("{}: block {} needs solver {{ mode unsteady }}", c.file, b));
  if (c.has("motion") && c.params("motion").text("type") != "none")
    throw ConfigError(fmt::format("{}: motion.type {} needs solver {{ mode unsteady }}", c.file,
                                  c.params("motion").text("type")));
  FlowSession session(g, fc, std::move(models), options);
  const FlowSolver& solver = session.solver();
  const Params& op = c.params("output");
  const SteadySettings st = steady_settings_from(sp, op, ctx.out_dir / "checkpoint.bin");
  session.set_steady_settings(st);
  if (ctx.restart) {
    session.restart(*ctx.restart);
    ctx.progress.message(fmt::format("restarted from {} at iteration {}", ctx.restart->string(), session.iteration()));
    // Nothing left to run would report the zero forces of no iteration.
    if (session.iteration() >= st.max_iterations)
      throw ConfigError(fmt::format("{}: solver.max_iterations: --restart {} is at iteration {}, at or past "
                                    "solver.max_iterations = {}; raise it to continue",
                                    c.file, ctx.restart->string(), session.iteration(), st.max_iterations));
  }
  ctx.progress.message(fmt::format("{}: {} cells ({}), M = {}, alpha = {} deg, flux {}{}", c.name,
                                   solver.cell_count(), solver.two_dimensional() ? "2-D" : "3-D", fc.mach,
                                   fc.alpha_deg, c.block("flux").plugin,
                                   viscous_run ? fmt::format(", Re = {:g}, T = {} K, turbulence {}", fc.viscous.reynolds,
                                                             fc.viscous.temperature_k, turb_plugin.empty() ? kEulerTurbulence : turb_plugin)
                                               : std::string(", Euler")));
  SteadyHistory history(ctx.out_dir / "history.csv",
                        ctx.restart ? std::optional<int>(session.iteration()) : std::nullopt);
  const auto t0 = std::chrono::steady_clock::now();
  const int first_iteration = session.iteration();
  const SteadyResult r = session.run_steady([&](const IterationRecord& rec) {
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto& n = rec.norms;
    history.row(rec, t);
    const int done = rec.iteration - first_iteration;
    const double left = done > 0 ? t / done * (st.max_iterations - rec.iteration) : 0.0;
    ctx.progress.status(fmt::format("iter {:5d}  res {:.3e} (drop {:.2f})  CL {:.5f}  CD {:.5f}  CM {:.5f}{}  "
                                    "<= {:.0f} s left",
                                    rec.iteration, n.l2[0], rec.residual_drop, rec.forces.cl, rec.forces.cd,
                                    rec.forces.cm,
                                    solver.viscous() ? fmt::format("  CDf {:.6f}  res_turb {:.2e}", rec.forces.cd_friction,
                                                                   solver.viscous_state()->turbulence_residual)
                                                     : std::string(),
                                    left));
  });
  history.flush();
  // Outputs of the last good state, also when the run diverged.
  if (r.status != SteadyStatus::Diverged) session.save_checkpoint(st.checkpoint);
  write_fields(ctx.out_dir, g, solver, op);
  nlohmann::json& s = ctx.summary;
  s["cl"] = r.forces.cl;
  s["cd"] = r.forces.cd;
  s["cm"] = r.forces.cm;
  s["cd_pressure"] = r.forces.cd - r.forces.cd_friction;
  s["cd_friction"] = r.forces.cd_friction;
  if (op.has("cf_at_x")) {
    const std::vector<SurfacePoint> surf = solver.surface();
    for (double x : op.reals("cf_at_x")) {
      double cf = std::numeric_limits<double>::quiet_NaN();
      for (std::size_t m = 1; m < surf.size(); ++m) {
        const SurfacePoint &a = surf[m - 1], &b = surf[m];
        if ((a.x - x) * (b.x - x) <= 0.0 && a.x != b.x) {
          cf = a.cf + (b.cf - a.cf) * (x - a.x) / (b.x - a.x);
          break;
        }
      }
      if (std::isnan(cf))
        throw ConfigError(fmt::format("{}: output.cf_at_x {}: no wall faces bracket this x", c.file, x));
      s[fmt::format("cf_at_x{:g}", x)] = cf;
    }
  }
  s["iterations"] = r.iterations;
  s["residual_drop"] = r.residual_drop;
  s["cells"] = solver.cell_count();
  if (r.status == SteadyStatus::Diverged)
    throw NumericalError(fmt::format("{}: diverged at {}; last good state in {}", c.file, r.message,
                                     st.checkpoint.string()));
  return r.status == SteadyStatus::Converged ? RunStatus::Converged : RunStatus::MaxIterations;
}

}  // namespace flow

void register_flow_case_kinds(CaseKindTable& table) { table.add(flow::airfoil_case_kind()); }

}  // namespace rotorflow
