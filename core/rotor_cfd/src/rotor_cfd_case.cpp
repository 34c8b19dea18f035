// The `rotor_cfd` case kind: its blocks, the blade grid in the rotor's
// position, and the hover run in the rotating frame through a FlowSession.
#include "rotorflow/rotor_cfd/rotor_cfd_case.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <numbers>
#include <optional>

#include <fmt/format.h>
#include <tbb/task_arena.h>

#include "rotorflow/core/output.hpp"
#include "rotorflow/flow/airfoil_case.hpp"
#include "rotorflow/flow/flow_outputs.hpp"
#include "rotorflow/flow/flow_params.hpp"
#include "rotorflow/flow/flow_session.hpp"
#include "rotorflow/grid/blade_mesh.hpp"
#include "rotorflow/grid/blade_mesh_params.hpp"
#include "rotorflow/rotor_cfd/blade_sections.hpp"
#include "rotorflow/rotor_cfd/hover_wake.hpp"
#include "rotor_cfd_internal.hpp"
#include "rotorflow/wake_rotor/wake_coupling.hpp"
#include "rotorflow/wake_rotor/wake_plugins.hpp"
#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/sdk/flux_scheme.hpp"
#include "rotorflow/sdk/turbulence_model.hpp"

namespace rotorflow {
namespace rotor_cfd {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

ParamSchema rotor_schema() {
  ParamSchema s;
  s.add_int("blades", 2).range(1, 20).with_doc("number of blades (identical; CT and CQ count all of them)");
  s.add_real("collective_deg", 0.0).range(-30, 40).with_unit("deg")
      .with_doc("collective pitch theta_0, nose-up about the blade's pitch axis (the z axis through the "
                "quarter chord of the untwisted, unswept section); the planform's twist adds to it");
  s.add_real("theta1c_deg", 0.0).range(-30, 30).with_unit("deg")
      .with_doc("lateral cyclic: theta = theta_0 + theta_1c cos psi + theta_1s sin psi (psi = 0 blade aft)");
  s.add_real("theta1s_deg", 0.0).range(-30, 30).with_unit("deg").with_doc("longitudinal cyclic (see theta1c_deg)");
  s.add_real("beta0_deg", 0.0).range(-20, 20).with_unit("deg")
      .with_doc("rigid flapping beta = beta_0 + beta_1c cos psi + beta_1s sin psi about the hub centre, tip up positive");
  s.add_real("beta1c_deg", 0.0).range(-20, 20).with_unit("deg").with_doc("rigid flapping, cos psi part");
  s.add_real("beta1s_deg", 0.0).range(-20, 20).with_unit("deg").with_doc("rigid flapping, sin psi part");
  return s;
}

ParamSchema rotor_flow_schema() {
  ParamSchema s;
  s.add_real("tip_mach").make_required().range(0, 2, false, true).with_unit("-")
      .with_doc("tip Mach number Omega R / a_inf (hover: the free stream is at rest)");
  s.add_real("mu", 0.0).range(0, 1).with_unit("-")
      .with_doc("advance ratio V / (Omega R); > 0 needs solver.mode unsteady (forward flight)");
  s.add_real("alpha_s_deg", 0.0).range(-30, 30).with_unit("deg")
      .with_doc("longitudinal shaft tilt, forward positive (thesis Eqs. 2.71-2.72): the free stream V = mu Omega R / "
                "cos(alpha_s) passes down through the disc at mu tan(alpha_s) Omega R");
  flow::add_gas_and_viscous_keys(s);
  return s;
}

ParamSchema inflow_schema() {
  ParamSchema s;
  s.add_choice("model", {"none", "wake"}, std::string("none"))
      .with_doc("none: the grid's own flow only (a single-blade mesh then misses most of the induced inflow); wake: "
                "the velocity of the `wake` block's WakeModel by the field velocity approach (Section 2.2.6)");
  s.add_real("skip_age_deg", 30.0).range(0, 360).with_unit("deg")
      .with_doc("the blade's own wake younger than this is left to the grid (thesis: 30 deg)");
  s.add_int("first_update", 200).at_least(1).with_doc("iteration of the first wake update");
  s.add_int("update_every", 200).at_least(1).with_doc("iterations between wake updates");
  s.add_real("relaxation", 0.5).range(0, 1, false, true).with_unit("-")
      .with_doc("of the circulation handed to the wake at each update");
  s.add_real("tolerance", 2e-3).range(0, 1, false, true).with_unit("-")
      .with_doc("wake converged when |dCT|/CT between updates (Kutta-Joukowski CT of the circulation) is below this");
  s.add_real("kinematic_viscosity_m2_s", 1.46e-5).range(0, 1, false, true).with_unit("m^2/s")
      .with_doc("air viscosity of the vortex core growth (sea level)");
  s.add_real("sound_speed_m_s", 340.3).range(0, 2000, false, true).with_unit("m/s")
      .with_doc("speed of sound: tip speed = tip_mach * this (core growth only)");
  return s;
}

ParamSchema rotor_output_schema() {
  ParamSchema s = flow::output_schema();
  s.add_real_list("stations", std::vector<double>{0.50, 0.68, 0.80, 0.89, 0.96}).with_unit("r/R")
      .with_doc("radial stations of sections.csv and airloads.csv (between the first and last spanwise strip "
                "centres of the mesh)");
  return s;
}

void write_sections(const std::filesystem::path& file, const BladeSections& sections,
                    const std::vector<flow::SurfacePoint>& surface, const std::vector<double>& stations_r_R,
                    double radius, const std::string& what) {
  std::ofstream out(file);
  if (!out) throw IoError(fmt::format("{}: cannot write", file.string()));
  out << "r_R,x_c,surface,cp\n";
  for (double s : stations_r_R) {
    // surface() is on the tip speed; the experiment's Cp is on the local
    // speed Omega r: cp_local = cp_tip / (r/R)^2.
    for (const SectionPressure& p : sections.pressures(s * radius, surface, what))
      out << fmt::format("{},{:.8g},{},{:.8g}\n", s, p.x_c, p.upper ? "upper" : "lower", p.cp / (s * s));
  }
  if (!out) throw IoError(fmt::format("{}: write failed", file.string()));
}

}  // namespace

// The blade grid in solver units (the reference chord, the chord at 0.75 R)
// at the collective pitch: every node rotated nose-up about the z axis.
BladeGrid blade_grid(const Case& c, Progress& progress, bool viscous, bool pitched) {
  const grid::BladePlanform planform =
      grid::planform_from_params(c.params("blade"), [&](const std::string& p) { return c.resolve_path(p); });
  grid::BladeMeshOptions options = grid::blade_mesh_options_from_params(c.params("mesh"));
  options.wall_bc = viscous ? grid::BcType::ViscousWall : grid::BcType::InviscidWall;
  BladeGrid b;
  b.grid = grid::make_blade_mesh(planform, options);
  // In the rotating frame the root end plane (z = r_root) is not a surface of
  // revolution: its points at chordwise distance x move along z at omega x,
  // up to ~0.7 a_inf at the far field of a model rotor. A symmetry or slip
  // plane would push that much air through the domain; a characteristic far
  // field (air at rest, relative to the moving face) lets it pass.
  for (auto& p : b.grid.patches)
    if (p.family == "root") p.type = grid::BcType::FarField;
  progress.message(grid::blade_mesh_quality(b.grid).summary());
  b.chord_m = planform.reference_chord();
  b.radius = planform.radius / b.chord_m;
  b.root_cutout = planform.root_cutout / planform.radius;
  const double theta = pitched ? c.params("rotor").real("collective_deg") * kDeg : 0.0;
  const double cs = std::cos(theta), sn = std::sin(theta);
  for (auto& blk : b.grid.blocks)
    for (std::size_t n = 0; n < blk.node_count(); ++n) {
      const double x = blk.x[n] / b.chord_m, y = blk.y[n] / b.chord_m;
      // Nose-up (leading edge at -x towards +y): rotation by -theta about +z.
      blk.x[n] = cs * x + sn * y;
      blk.y[n] = -sn * x + cs * y;
      blk.z[n] /= b.chord_m;
    }
  return b;
}

flow::FlowConditions rotor_flow_conditions(const Params& flow) {
  flow::FlowConditions fc;
  fc.mach = 0.0;
  fc.reference_mach = flow.real("tip_mach");
  fc.chord = 1.0;  // lengths in reference chords
  fc.x_ref = 0.0;  // the pitch axis (quarter chord of the untwisted, unswept section)
  fc.y_ref = 0.0;
  flow::gas_and_viscous_from(flow, fc);
  return fc;
}

CaseKind rotor_cfd_case_kind() {
  CaseKind k;
  k.name = "rotor_cfd";
  k.doc = "3-D Euler or thin-layer Navier-Stokes flow around a rotor blade on a C-H / C-O blade mesh from its "
          "planform (thesis Sections 2.2.4-2.2.7, 3.3, App. C): hover as a steady problem in the rotating blade "
          "frame; CT, CQ, figure of merit, sectional airloads and surface pressures at output.stations";
  BlockSpec blade = grid::blade_block_spec();
  blade.required = true;
  k.blocks.push_back(blade);
  BlockSpec mesh = grid::blade_mesh_block_spec();
  k.blocks.push_back(mesh);
  BlockSpec rotor;
  rotor.name = "rotor";
  rotor.doc = "blade count and controls";
  rotor.schema = rotor_schema();
  k.blocks.push_back(rotor);
  BlockSpec flow;
  flow.name = "flow";
  flow.doc = "rotor conditions (rho_inf = 1, a_inf = 1, p_inf = 1/gamma; lengths in reference chords, the chord at "
             "0.75 R)";
  flow.required = true;
  flow.schema = rotor_flow_schema();
  k.blocks.push_back(flow);
  k.blocks.push_back(flow::flux_block_spec("roe"));
  k.blocks.push_back(flow::turbulence_block_spec("none"));
  BlockSpec solver;
  solver.name = "solver";
  solver.doc = "implicit solver (LU-SGS, Eqs. 2.16-2.17); hover: mode steady";
  solver.schema = flow::solver_schema();
  solver.schema.add_real("revolutions", 1.0).range(0, 100, false, true).with_unit("rev")
      .with_doc("unsteady (forward flight): revolutions to run (may be a fraction)");
  solver.schema.add_real("dpsi_deg", 0.25).range(0, 30, false, true).with_unit("deg")
      .with_doc("unsteady: azimuth step per physical time step (dt = dpsi / Omega)");
  k.blocks.push_back(solver);
  BlockSpec output;
  output.name = "output";
  output.doc = "outputs and checkpoints";
  output.schema = rotor_output_schema();
  k.blocks.push_back(output);
  BlockSpec inflow;
  inflow.name = "inflow";
  inflow.doc = "induced inflow from a vortex wake model (field velocity approach)";
  inflow.schema = inflow_schema();
  k.blocks.push_back(inflow);
  k.blocks.push_back(wake_rotor::wake_block("prescribed_wake"));
  k.validate_plugins = [](const Case& c, const Registry& registry) {
    if (c.params("inflow").text("model") == "wake") wake_rotor::validate_wake_plugins(c, registry);
  };
  k.validate = [](const Case& c) {
    for (double s : c.params("output").reals("stations"))
      if (!(s > 0.0 && s < 1.0))
        throw ConfigError(fmt::format("{}: output.stations: {} is not inside the blade (0 < r/R < 1)", c.file, s));
    const bool steady = c.params("solver").text("mode") == "steady";
    const Params& rp = c.params("rotor");
    const bool cyclic = rp.real("theta1c_deg") != 0.0 || rp.real("theta1s_deg") != 0.0 || rp.real("beta0_deg") != 0.0 ||
                        rp.real("beta1c_deg") != 0.0 || rp.real("beta1s_deg") != 0.0;
    if (steady && c.params("flow").real("mu") > 0.0)
      throw ConfigError(fmt::format("{}: flow.mu {} needs solver.mode unsteady (steady is hover in the rotating "
                                    "frame)", c.file, c.params("flow").real("mu")));
    if (steady && cyclic)
      throw ConfigError(fmt::format("{}: rotor cyclic pitch or flapping needs solver.mode unsteady", c.file));
    if (!steady && c.params("inflow").text("model") == "wake")
      throw ConfigError(fmt::format("{}: inflow.model wake: only for hover (solver.mode steady) so far", c.file));
  };
  k.run = run_rotor_cfd;
  k.restartable = true;
  return k;
}

RunStatus run_rotor_cfd(RunContext& ctx) {
  const Case& c = ctx.c;
  const Params& fp = c.params("flow");
  const bool viscous = fp.has("reynolds");
  const std::string turb_plugin = c.has("turbulence") ? c.block("turbulence").plugin : std::string("none");
  flow::FlowModels models = flow::airfoil_case_models(c, ctx.registry, viscous);
  const Params& sp = c.params("solver");
  if (sp.text("mode") == "unsteady") return run_forward_flight(ctx, blade_grid(c, ctx.progress, viscous, false));
  const BladeGrid bg = blade_grid(c, ctx.progress, viscous, true);
  const Params& rp = c.params("rotor");
  const int blades = static_cast<int>(rp.integer("blades"));
  const double tip_mach = fp.real("tip_mach");

  const flow::FlowConditions fc = rotor_flow_conditions(fp);  // hover: the air at rest
  const int threads = ctx.threads > 0 ? ctx.threads : tbb::this_task_arena::max_concurrency();
  flow::FlowSession session(bg.grid, fc, std::move(models), flow::session_options_from(sp, threads));
  // Rotation about -y (the blade moves towards its leading edge, -x; thrust +y).
  motion::RotatingFrame frame;
  const double omega = tip_mach / bg.radius;
  frame.omega = {0.0, -omega, 0.0};
  session.solver().set_rotating_frame(bg.grid, frame);
  const Params& op = c.params("output");
  const flow::SteadySettings st = flow::steady_settings_from(sp, op, ctx.out_dir / "checkpoint.bin");
  session.set_steady_settings(st);
  if (ctx.restart) {
    session.restart(*ctx.restart);
    ctx.progress.message(fmt::format("restarted from {} at iteration {}", ctx.restart->string(), session.iteration()));
  }
  const flow::FlowSolver& solver = session.solver();
  ctx.progress.message(fmt::format("{}: {} cells (3-D blade), {} blades, R = {:.4g} reference chords ({:.4g} m), "
                                   "tip Mach {}, collective {} deg, flux {}, {}",
                                   c.name, solver.cell_count(), blades, bg.radius, bg.radius * bg.chord_m, tip_mach,
                                   rp.real("collective_deg"), c.block("flux").plugin,
                                   viscous ? fmt::format("Re_tip = {:g}, turbulence {}", fc.viscous.reynolds, turb_plugin)
                                           : std::string("Euler")));
  const motion::Vec3 omega_dir{0.0, -1.0, 0.0};
  auto totals = [&] { return rotor_totals(solver.wall_loads(), blades, bg.radius, bg.chord, tip_mach, omega_dir, {0, 0, 0}); };
  // Wake inflow (inflow.model wake): updated from the strips' circulation
  // every `update_every` iterations from `first_update` on.
  const Params& ip = c.params("inflow");
  std::unique_ptr<HoverWakeInflow> wake;
  int next_update = static_cast<int>(ip.integer("first_update"));
  double wake_ct = 0.0, wake_change = 1.0;
  if (ip.text("model") == "wake") {
    auto model = wake_rotor::make_wake_model(c, ctx.registry);
    auto inducer = wake_rotor::make_inducer(c, ctx.registry, model->inducer_name());
    const double radius_m = bg.radius * bg.chord_m;
    RotorWakeInput in;
    in.blades = blades;
    in.root_cutout = bg.root_cutout;
    in.solidity = blades * bg.chord / (std::numbers::pi * bg.radius);
    const double tip_speed = tip_mach * ip.real("sound_speed_m_s");
    in.nu = ip.real("kinematic_viscosity_m2_s") / (tip_speed * radius_m);
    HoverWakeSettings ws;
    ws.skip_age_deg = ip.real("skip_age_deg");
    ws.relaxation = ip.real("relaxation");
    wake = std::make_unique<HoverWakeInflow>(model, inducer, in, bg.radius, tip_mach, ws);
  }
  std::optional<CsvWriter> wake_history;
  if (wake)
    wake_history.emplace(ctx.out_dir / "wake_updates.csv",
                         std::vector<std::string>{"update", "iteration", "ct_circulation", "ct_change"});
  auto update_wake = [&](int iteration) {
    const BladeSections sec(bg.grid, solver.wall_loads());
    const double ct = wake->update(sec.strips());
    wake_change = wake_ct > 0.0 ? std::abs(ct - wake_ct) / ct : 1.0;
    wake_ct = ct;
    session.solver().set_rotating_frame(bg.grid, frame, wake->field());
    wake_history->row({static_cast<double>(wake->updates()), static_cast<double>(iteration), ct, wake_change});
    ctx.progress.message(fmt::format("wake update {} at iteration {}: CT (circulation) {:.6f}, change {:.2e}",
                                     wake->updates(), iteration, ct, wake_change));
  };
  CsvWriter history(ctx.out_dir / "history.csv", {"iteration", "time", "residual", "residual_drop", "cfl", "ct", "cq",
                                                  "max_res_rho", "max_block", "max_i", "max_j", "max_k"});
  const auto t0 = std::chrono::steady_clock::now();
  const int first_iteration = session.iteration();
  const flow::SteadyResult r = session.run_steady([&](const flow::IterationRecord& rec) {
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const RotorTotals tt = totals();
    const auto& n = rec.norms;
    history.row({static_cast<double>(rec.iteration), t, n.l2[0], rec.residual_drop, rec.cfl, tt.ct, tt.cq, n.max[0],
                 static_cast<double>(n.max_block), static_cast<double>(n.max_i), static_cast<double>(n.max_j),
                 static_cast<double>(n.max_k)});
    const int done = rec.iteration - first_iteration;
    const double left = done > 0 ? t / done * (st.max_iterations - rec.iteration) : 0.0;
    ctx.progress.status(fmt::format("iter {:5d}  res {:.3e} (drop {:.2f})  CT {:.6f}  CQ {:.7f}  <= {:.0f} s left",
                                    rec.iteration, rec.norms.l2[0], rec.residual_drop, tt.ct, tt.cq, left));
    if (wake && rec.iteration >= next_update && rec.iteration < st.max_iterations) {
      update_wake(rec.iteration);
      next_update = rec.iteration + static_cast<int>(ip.integer("update_every"));
    }
  });
  history.flush();
  if (r.status != flow::SteadyStatus::Diverged) session.save_checkpoint(st.checkpoint);
  flow::write_fields(ctx.out_dir, bg.grid, solver, op);

  const std::vector<flow::WallFaceLoad> loads = solver.wall_loads();
  const BladeSections sections(bg.grid, loads);
  const std::vector<double> stations = op.reals("stations");
  std::vector<double> stations_r;
  for (double s : stations) stations_r.push_back(s * bg.radius);
  const std::string what = fmt::format("{}: output.stations", c.file);
  const std::vector<StationLoad> at = sections.at(stations_r, what);
  write_sections(ctx.out_dir / "sections.csv", sections, solver.surface(), stations, bg.radius, what);
  {
    CsvWriter air(ctx.out_dir / "airloads.csv", {"r_R", "psi_deg", "M2cn", "M2cm", "M2cc"});
    for (std::size_t n = 0; n < at.size(); ++n) air.row({stations[n], 0.0, at[n].m2cn, at[n].m2cm, at[n].m2cc});
    CsvWriter strips(ctx.out_dir / "strips.csv", {"r_R", "r_lo_R", "r_hi_R", "chord", "M2cn", "M2cm", "M2cc"});
    for (const StripLoad& s : sections.strips())
      strips.row({s.r() / bg.radius, s.r_lo / bg.radius, s.r_hi / bg.radius, s.frame.chord, s.m2cn, s.m2cm, s.m2cc});
  }
  const RotorTotals tt = totals();
  if (wake_history) wake_history->flush();
  if (wake && wake->ready()) {
    // The last wake geometry (DESIGN.md §5 wake.csv, metres and m^2/s; the
    // hub frame of the wake model, i.e. of the mirror-image counter-clockwise
    // rotor, see hover_wake.hpp).
    const double radius_m = bg.radius * bg.chord_m;
    const double tip_speed = tip_mach * ip.real("sound_speed_m_s");
    wake_rotor::write_wake_csv(ctx.out_dir / "wake.csv", wake->solution().geometry, 0, radius_m, tip_speed * radius_m);
    if (op.flag("vtk"))
      wake_rotor::write_wake_vtk(ctx.out_dir / "wake.vtk", wake->solution().geometry, 0, radius_m, tip_speed * radius_m);
    // The wake's induced velocity at the strips' quarter chords (Omega R units,
    // blade frame: lambda positive down, radial outward, in-plane along -x,
    // the direction the blade moves).
    const BladeSections sec(bg.grid, solver.wall_loads());
    const auto& strips = sec.strips();
    std::vector<double> px, py, pz;
    for (const StripLoad& st : strips) {
      px.push_back(st.frame.quarter_chord[0]);
      py.push_back(st.frame.quarter_chord[1]);
      pz.push_back(st.frame.quarter_chord[2]);
    }
    std::vector<double> u(px.size()), v(px.size()), w(px.size());
    motion::FieldVelocitySamples fs;
    fs.n = px.size();
    fs.x = px.data();
    fs.y = py.data();
    fs.z = pz.data();
    fs.u = u.data();
    fs.v = v.data();
    fs.w = w.data();
    wake->field()(fs);
    CsvWriter inflow(ctx.out_dir / "inflow.csv", {"r_R", "lambda", "radial", "inplane"});
    for (std::size_t n = 0; n < strips.size(); ++n)
      inflow.row({strips[n].r() / bg.radius, -v[n] / tip_mach, w[n] / tip_mach, -u[n] / tip_mach});
  }
  nlohmann::json& s = ctx.summary;
  const bool wake_converged = !wake || (wake->updates() >= 2 && wake_change < ip.real("tolerance"));
  if (wake) {
    s["wake_updates"] = wake->updates();
    s["wake_ct_change"] = wake_change;
    s["wake_converged"] = wake_converged;
    s["ct_circulation"] = wake_ct;
  }
  s["ct"] = tt.ct;
  s["cq"] = tt.cq;
  s["ct_sigma"] = tt.ct_sigma;
  s["figure_of_merit"] = tt.figure_of_merit;
  s["iterations"] = r.iterations;
  s["residual_drop"] = r.residual_drop;
  s["cells"] = solver.cell_count();
  nlohmann::json st_json = nlohmann::json::array();
  for (std::size_t n = 0; n < at.size(); ++n)
    st_json.push_back({{"r_R", stations[n]}, {"M2cn", at[n].m2cn}, {"M2cm", at[n].m2cm}, {"M2cc", at[n].m2cc},
                       {"cn", at[n].m2cn / (tip_mach * tip_mach * stations[n] * stations[n])}});
  s["stations"] = st_json;
  ctx.progress.message(fmt::format("CT {:.6f}  CQ {:.7f}  CT/sigma {:.5f}  FM {:.4f}  ({} iterations, residual drop {:.2f})",
                                   tt.ct, tt.cq, tt.ct_sigma, tt.figure_of_merit, r.iterations, r.residual_drop));
  if (r.status == flow::SteadyStatus::Diverged)
    throw NumericalError(fmt::format("{}: diverged at {}; last good state in {}", c.file, r.message,
                                     st.checkpoint.string()));
  // Converged: the residual criterion met and, with a wake, the last wake
  // update changed CT by less than inflow.tolerance.
  return r.status == flow::SteadyStatus::Converged && wake_converged ? RunStatus::Converged : RunStatus::MaxIterations;
}

}  // namespace rotor_cfd

void register_rotor_cfd_case_kinds(CaseKindTable& table) { table.add(rotor_cfd::rotor_cfd_case_kind()); }

}  // namespace rotorflow
