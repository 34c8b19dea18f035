// The time-accurate part of the `airfoil` case kind (issue 5): dual time
// stepping through a FlowSession on the moving grid, with the field velocity of
// an indicial step, a travelling gust or a convecting vortex, or a vortex
// resolved by the grid.
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "airfoil_unsteady.hpp"
#include "rotorflow/core/output.hpp"
#include "rotorflow/flow/flow_outputs.hpp"
#include "rotorflow/flow/flow_params.hpp"
#include "rotorflow/motion/field_velocity_sources.hpp"
#include "rotorflow/motion/motion_block.hpp"
#include "rotorflow/sdk/errors.hpp"

namespace rotorflow::flow {

namespace {

// Smallest x of the nodes on the wall patches (1e300 without walls): the
// leading edge that a travelling gust's front is timed against.
double smallest_wall_x(const grid::Grid& g) {
  double xmin = 1e300;
  for_each_wall_node(g, [&](const grid::Block& b, std::size_t n) { xmin = std::min(xmin, b.x[n]); });
  return xmin;
}

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Pitch angle (nose-up, rad) of the rigid motions at t: the sum of the pitch
// motions of the chain (0 without one).
double pitch_angle(const std::vector<motion::RigidMotion>& chain, double t) {
  double a = 0.0;
  for (const auto& m : chain)
    if (const auto* p = std::get_if<motion::PitchMotion>(&m)) a += p->alpha(t);
  return a;
}

}  // namespace

// Time-accurate run (issue 5): dual time stepping on the moving grid, with the
// field velocity of an indicial step or a travelling gust.
RunStatus run_airfoil_unsteady(RunContext& ctx, grid::Grid g, const FlowConditions& fc, FlowModels models,
                               const SessionOptions& options) {
  const Case& c = ctx.c;
  const Params& sp = c.params("solver");
  const Params& op = c.params("output");
  if (int(c.has("indicial")) + int(c.has("gust")) + int(c.has("vortex")) > 1)
    throw ConfigError(fmt::format("{}: more than one of the indicial, gust and vortex blocks: give one unsteady "
                                  "source", c.file));
  const std::vector<motion::RigidMotion> chain =
      c.has("motion") ? motion::rigid_motions_from(c.params("motion"), fc.mach, fc.chord)
                      : std::vector<motion::RigidMotion>{};
  motion::GridMotion gm(std::move(g));
  for (const auto& m : chain) gm.add_rigid(m);
  const double alpha0 = fc.alpha_deg * kDeg;
  motion::FieldVelocity field;
  std::function<double(double)> s_of_t = [&](double t) { return 2.0 * fc.mach * t / fc.chord; };
  std::string source = "none";
  motion::TravellingGust gust;
  if (c.has("indicial")) {
    // Step at t = 0: the first physical step (t = dt) sees it at full strength (Eq. 2.21 at t^{n+1}).
    field = motion::step_in_alpha(fc.mach, alpha0, c.params("indicial").real("step_deg") * kDeg, 0.0);
    source = fmt::format("step in alpha of {} deg", c.params("indicial").real("step_deg"));
  } else if (c.has("gust")) {
    const Params& gp = c.params("gust");
    gust.speed = fc.mach;
    gust.speed_ratio = gp.real("speed_ratio");
    gust.amplitude = gp.real("amplitude_deg") * kDeg;
    gust.start_distance = gp.real("start_distance");
    gust.chord = fc.chord;
    // The leading edge of the reference grid: the wall node of smallest x.
    const double xle = smallest_wall_x(gm.reference());
    gust.x_leading_edge = xle < 1e299 ? xle : 0.0;
    field = motion::travelling_gust(gust);
    s_of_t = [gust](double t) { return gust.s_since_arrival(t); };
    source = fmt::format("gust lambda {} amplitude {} deg", gust.speed_ratio, gp.real("amplitude_deg"));
  }
  // Airfoil-vortex interaction (Section 3.2.1): the vortex of Eq. 2.26 convecting
  // with the free stream from (x0, miss_distance), by the field velocity
  // approach, or superposed on the initial flow and resolved by the grid.
  motion::ConvectingVortex vortex;
  const bool resolved_vortex = c.has("vortex") && c.params("vortex").text("method") == "resolved";
  if (c.has("vortex")) {
    const Params& vp = c.params("vortex");
    vortex.gamma = vp.real("strength") * fc.mach * fc.chord;
    vortex.core_radius = vp.real("core_radius") * fc.chord;
    vortex.x0 = vp.real("x0") * fc.chord;
    vortex.y0 = vp.real("miss_distance") * fc.chord;
    vortex.u_c = fc.mach * std::cos(alpha0);
    vortex.v_c = fc.mach * std::sin(alpha0);
    if (!resolved_vortex) field = motion::convecting_vortex(vortex);
    source = fmt::format("vortex ({}) Gamma/(V c) {} core {} c from x {} c, miss distance {} c", vp.text("method"),
                         vp.real("strength"), vp.real("core_radius"), vp.real("x0"), vp.real("miss_distance"));
  }
  FlowSession session(gm.grid_at(0.0), fc, std::move(models), options);
  session.set_motion(std::move(gm));
  session.set_field_velocity(field);
  FlowSolver& solver = session.solver();
  if (sp.integer("order") != 1 && sp.integer("order") != 2)
    throw ConfigError(fmt::format("{}: solver.order: expected 1 or 2, got {}", c.file, sp.integer("order")));
  UnsteadySettings us = unsteady_settings_from(sp, op, ctx.out_dir / "checkpoint.bin");
  std::unique_ptr<CsvWriter> subit;
  if (op.flag("subiterations")) {
    subit = std::make_unique<CsvWriter>(
        ctx.out_dir / "subiterations.csv",
        std::vector<std::string>{"step", "subiteration", "res_rho", "res_rhou", "res_rhov", "res_e",
                                 "max_res_rho", "max_i", "max_j", "res_turb", "cl", "cd", "cm"});
    us.on_subiteration = [&](int step, int it, const ResidualNorms& n, double rt, const Forces& f) {
      subit->row({static_cast<double>(step), static_cast<double>(it), n.l2[0], n.l2[1], n.l2[2], n.l2[4],
                  n.max[0], static_cast<double>(n.max_i), static_cast<double>(n.max_j), rt, f.cl, f.cd, f.cm});
    };
  }
  if (!ctx.restart && sp.integer("steady_start") > 0) {
    // The flow the unsteady run starts from: steady at the initial position.
    session.set_steady_settings(steady_start_settings_from(sp));
    const SteadyResult r = session.run_steady();
    if (r.status == SteadyStatus::Diverged)
      throw NumericalError(fmt::format("{}: steady start diverged ({})", c.file, r.message));
    ctx.progress.message(fmt::format("steady start: {} iterations, residual drop {:.2f}, CL {:.5f}", r.iterations,
                                     r.residual_drop, r.forces.cl));
  }
  session.start_unsteady(us);
  if (ctx.restart) {
    session.restart(*ctx.restart);
    ctx.progress.message(fmt::format("restarted from {} at step {} (t = {})", ctx.restart->string(), session.step(),
                                     session.time()));
    // Nothing left to run would report the zero forces of no step.
    if (session.step() >= us.steps)
      throw ConfigError(fmt::format("{}: solver.steps: --restart {} is at step {}, at or past solver.steps = {}; "
                                    "raise solver.steps to continue",
                                    c.file, ctx.restart->string(), session.step(), us.steps));
  }
  if (resolved_vortex && !ctx.restart) {
    // Superposed on the initial flow (exact in a uniform stream; the steady
    // airfoil flow at x0 differs from it by its small far-field perturbation):
    // velocity added, rho and p scaled isentropically by the vortex's deficit.
    const double g = fc.gamma;
    solver.update_state([&](double x, double y, double, const State& w) {
      const motion::VortexPerturbation p = motion::vortex_perturbation(vortex, 0.0, x, y, g);
      const double rho = std::pow(p.a2_ratio, 1.0 / (g - 1.0));
      return State{w[0] * rho, w[1] + p.du, w[2] + p.dv, w[3], w[4] * rho * p.a2_ratio};
    });
  }
  ctx.progress.message(fmt::format("{}: {} cells, M = {}, alpha = {} deg, dt = {}, {} steps, BDF{}, field velocity: "
                                   "{}, motion: {}{}",
                                   c.name, solver.cell_count(), fc.mach, fc.alpha_deg, us.dt, us.steps, us.order,
                                   source, c.has("motion") ? c.params("motion").text("type") : "none",
                                   fc.viscous.active()
                                       ? fmt::format(", Re = {:g}, turbulence {}", fc.viscous.reynolds,
                                                     c.has("turbulence") ? c.block("turbulence").plugin : std::string("(default)"))
                                       : std::string(", Euler")));
  // A restart into its own folder continues loads.csv and history.csv from
  // the checkpoint's step instead of truncating them.
  const std::vector<std::string> load_cols{"s", "time", "cl", "cd", "cm", "cn", "alpha_deg"};
  const std::vector<std::string> hist_cols{"step", "time", "subiterations", "residual_first", "residual_last",
                                           "gcl_defect", "wall_seconds"};
  const double s_restart = s_of_t(session.time());
  CsvWriter loads = ctx.restart ? CsvWriter::resume(ctx.out_dir / "loads.csv", load_cols,
                                                    s_restart + 1e-9 * (1.0 + std::abs(s_restart)))
                                : CsvWriter(ctx.out_dir / "loads.csv", load_cols);
  CsvWriter history = ctx.restart ? CsvWriter::resume(ctx.out_dir / "history.csv", hist_cols, session.step())
                                  : CsvWriter(ctx.out_dir / "history.csv", hist_cols);
  const auto w0 = std::chrono::steady_clock::now();
  StepRecord rec;
  int max_sub = 0;
  double sum_sub = 0;
  const int first_step = session.step();
  while (session.step() < us.steps) {
    try {
      rec = session.advance();
    } catch (const NumericalError& e) {
      session.save_checkpoint(us.checkpoint);
      throw NumericalError(fmt::format("{}: {}; last good state in {}", c.file, e.what(), us.checkpoint.string()));
    }
    const double th = pitch_angle(chain, rec.time);
    const Forces& f = rec.forces;
    const double cn = f.cx * std::sin(th) + f.cy * std::cos(th);
    loads.row({s_of_t(rec.time), rec.time, f.cl, f.cd, f.cm, cn, fc.alpha_deg + th / kDeg});
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    history.row({static_cast<double>(rec.step), rec.time, static_cast<double>(rec.subiterations), rec.residual_first,
                 rec.residual_last, rec.gcl_defect, wall});
    // Flushed every step: the files never lag the checkpoint.
    loads.flush();
    history.flush();
    max_sub = std::max(max_sub, rec.subiterations);
    sum_sub += rec.subiterations;
    const int done = rec.step - first_step;
    ctx.progress.status(fmt::format("step {:5d}/{}  t {:.4f}  s {:.3f}  subit {:2d}  res {:.2e} -> {:.2e}  CL {:.5f}  "
                                    "CM {:.5f}  <= {:.0f} s left",
                                    rec.step, us.steps, rec.time, s_of_t(rec.time), rec.subiterations,
                                    rec.residual_first, rec.residual_last, f.cl, f.cm,
                                    wall / done * (us.steps - rec.step)));
  }
  loads.flush();
  history.flush();
  if (subit) subit->flush();
  session.save_checkpoint(us.checkpoint);
  write_fields(ctx.out_dir, session.grid(), solver, op);
  nlohmann::json& s = ctx.summary;
  s["cl"] = rec.forces.cl;
  s["cd"] = rec.forces.cd;
  s["cm"] = rec.forces.cm;
  s["cd_pressure"] = rec.forces.cd - rec.forces.cd_friction;
  s["cd_friction"] = rec.forces.cd_friction;
  s["steps"] = session.step();
  s["time"] = session.time();
  s["max_subiterations"] = max_sub;
  s["mean_subiterations"] = session.step() > first_step ? sum_sub / (session.step() - first_step) : 0.0;
  s["cells"] = solver.cell_count();
  // Converged only if every step of this run met the subiteration tolerance;
  // otherwise the subiterations ran out somewhere (max_iterations).
  const int total = session.steps_taken(), met = session.steps_converged();
  s["steps_total"] = total;
  s["steps_converged"] = met;
  if (met < total)
    ctx.progress.message(fmt::format("{} of {} physical steps reached the subiteration tolerance {:g} within {} "
                                     "subiterations; the others stopped at the limit",
                                     met, total, us.subiteration_tolerance, us.subiterations));
  return met == total ? RunStatus::Converged : RunStatus::MaxIterations;
}


}  // namespace rotorflow::flow
