// Forward flight of the rotor_cfd kind: the blade pitched (theta_0 + cyclic),
// flapped (rigid, about the hub centre) and rotated about the shaft by its
// prescribed motion, time-accurate with BDF2 and Newton subiterations (thesis
// Sections 2.2.2, 2.2.7, 3.3), the GCL grid fluxes of core/motion.
//
// Frames. Inertial frame = the blade mesh frame at t = 0: shaft along +y
// (thrust up), rotation about -y (the blade moves towards its leading edge),
// psi = Omega t; at psi = 0 the blade points along +z, which is aft: the free
// stream of speed mu Omega R flows along +z (tilted by the shaft angle), so
// psi = 90 deg is the advancing side. The loads are resolved in the rotating
// blade frame (the inverse shaft rotation applied to the moved grid).
#include <chrono>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <tbb/task_arena.h>

#include "rotor_cfd_internal.hpp"
#include "rotorflow/core/output.hpp"
#include "rotorflow/flow/airfoil_case.hpp"
#include "rotorflow/flow/flow_outputs.hpp"
#include "rotorflow/flow/flow_params.hpp"
#include "rotorflow/rotor_cfd/blade_motion.hpp"
#include "rotorflow/rotor_cfd/blade_sections.hpp"
#include "rotorflow/sdk/errors.hpp"

namespace rotorflow::rotor_cfd {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The grid and loads of the session turned back by the shaft rotation psi
// (about -y): the blade frame the sections are resolved in.
void to_blade_frame(double psi, grid::Grid& g, std::vector<flow::WallFaceLoad>& loads) {
  // Inverse of the rotation by psi about -y = rotation by psi about +y.
  const motion::Mat3 r = motion::rotation_matrix({0.0, 1.0, 0.0}, psi);
  for (auto& b : g.blocks)
    for (std::size_t n = 0; n < b.node_count(); ++n) {
      const motion::Vec3 x = motion::mul(r, motion::Vec3{b.x[n], b.y[n], b.z[n]});
      b.x[n] = x[0];
      b.y[n] = x[1];
      b.z[n] = x[2];
    }
  for (auto& w : loads) {
    const motion::Vec3 x = motion::mul(r, motion::Vec3{w.x, w.y, w.z});
    const motion::Vec3 f = motion::mul(r, motion::Vec3{w.fx, w.fy, w.fz});
    w.x = x[0];
    w.y = x[1];
    w.z = x[2];
    w.fx = f[0];
    w.fy = f[1];
    w.fz = f[2];
  }
}

}  // namespace

// mean + c cos(Omega t) + s sin(Omega t) as PitchMotion's mean + A sin(Omega t + phase).
namespace {
motion::PitchMotion harmonic_rotation(double mean, double c, double s, double omega, const motion::Vec3& axis) {
  motion::PitchMotion m;
  m.mean = mean;
  m.amplitude = std::hypot(c, s);
  m.phase = std::atan2(c, s);
  m.omega = omega;
  m.pivot = {0.0, 0.0, 0.0};
  m.nose_up_axis = axis;
  return m;
}

}  // namespace

motion::GridMotion forward_flight_motion(const grid::Grid& blade, const BladeControls& c, double omega) {
  motion::GridMotion gm(blade);
  gm.add_rigid(harmonic_rotation(c.theta0, c.theta1c, c.theta1s, omega, {0.0, 0.0, -1.0}));
  gm.add_rigid(harmonic_rotation(c.beta0, c.beta1c, c.beta1s, omega, {-1.0, 0.0, 0.0}));
  motion::AxisRotation shaft;
  shaft.axis = {0.0, -1.0, 0.0};
  shaft.rate = omega;
  gm.add_rigid(shaft);
  return gm;
}

RunStatus run_forward_flight(RunContext& ctx, BladeGrid bg) {
  const Case& c = ctx.c;
  const Params& fp = c.params("flow");
  const Params& rp = c.params("rotor");
  const Params& sp = c.params("solver");
  const Params& op = c.params("output");
  const bool viscous = fp.has("reynolds");
  const int blades = static_cast<int>(rp.integer("blades"));
  const double tip_mach = fp.real("tip_mach"), mu = fp.real("mu");
  const double omega = tip_mach / bg.radius;

  BladeControls bc;
  bc.theta0 = rp.real("collective_deg") * kDeg;
  bc.theta1c = rp.real("theta1c_deg") * kDeg;
  bc.theta1s = rp.real("theta1s_deg") * kDeg;
  bc.beta0 = rp.real("beta0_deg") * kDeg;
  bc.beta1c = rp.real("beta1c_deg") * kDeg;
  bc.beta1s = rp.real("beta1s_deg") * kDeg;
  const motion::GridMotion gm = forward_flight_motion(bg.grid, bc, omega);
  const grid::Grid g0 = gm.grid_at(0.0);

  flow::FlowConditions fc = rotor_flow_conditions(fp);
  const double as = fp.real("alpha_s_deg") * kDeg;
  fc.mach = mu * tip_mach / std::cos(as);  // mu = V cos(alpha_s) / (Omega R), thesis Section 2.4
  fc.direction = std::array<double, 3>{0.0, -std::sin(as), std::cos(as)};
  if (viscous && !(fc.mach > 0.0))
    throw ConfigError(fmt::format("{}: flow.mu: a viscous forward-flight run needs mu > 0", c.file));
  const int threads = ctx.threads > 0 ? ctx.threads : tbb::this_task_arena::max_concurrency();
  flow::FlowSession session(g0, fc, flow::airfoil_case_models(c, ctx.registry, viscous), flow::session_options_from(sp, threads));
  session.set_motion(gm);
  flow::UnsteadySettings us = flow::unsteady_settings_from(sp, op, ctx.out_dir / "checkpoint.bin");
  const double dpsi = sp.real("dpsi_deg") * kDeg;
  us.dt = dpsi / omega;
  us.steps = static_cast<int>(std::lround(sp.real("revolutions") * 2.0 * std::numbers::pi / dpsi));
  if (us.steps < 1) throw ConfigError(fmt::format("{}: solver.revolutions: less than one step of dpsi_deg", c.file));
  session.start_unsteady(us);
  if (ctx.restart) {
    session.restart(*ctx.restart);
    ctx.progress.message(fmt::format("restarted from {} at step {}", ctx.restart->string(), session.step()));
  }
  ctx.progress.message(fmt::format("{}: {} cells, forward flight mu = {}, tip Mach {}, alpha_s {} deg, theta = {} + {} "
                                   "cos psi + {} sin psi deg, {} steps of {} deg ({} rev), {} subiterations",
                                   c.name, session.solver().cell_count(), mu, tip_mach, fp.real("alpha_s_deg"),
                                   rp.real("collective_deg"), rp.real("theta1c_deg"), rp.real("theta1s_deg"),
                                   us.steps, sp.real("dpsi_deg"), sp.real("revolutions"), us.subiterations));

  const std::vector<double> stations = op.reals("stations");
  std::vector<double> stations_r;
  for (double s : stations) stations_r.push_back(s * bg.radius);
  const std::string what = fmt::format("{}: output.stations", c.file);
  CsvWriter history(ctx.out_dir / "history.csv", {"step", "time", "psi_deg", "subiterations", "residual_first",
                                                  "residual_last", "converged", "ct", "cq"});
  CsvWriter air(ctx.out_dir / "airloads.csv", {"r_R", "psi_deg", "M2cn", "M2cm", "M2cc"});
  const auto t0 = std::chrono::steady_clock::now();
  const int first = session.step();
  double ct_sum = 0.0, cq_sum = 0.0;
  int rev_steps = 0;
  const int steps_per_rev = static_cast<int>(std::lround(2.0 * std::numbers::pi / dpsi));
  RotorTotals last{};
  while (session.step() < us.steps) {
    const flow::StepRecord rec = session.advance();
    const double psi = omega * rec.time;
    grid::Grid view = session.grid();
    std::vector<flow::WallFaceLoad> loads = session.solver().wall_loads();
    to_blade_frame(psi, view, loads);
    last = rotor_totals(loads, blades, bg.radius, bg.chord, tip_mach, {0.0, -1.0, 0.0}, {0.0, 0.0, 0.0});
    const double psi_deg = std::fmod(psi / kDeg, 360.0);
    const BladeSections sec(view, loads);
    for (const StationLoad& a : sec.at(stations_r, what))
      air.row({a.r / bg.radius, psi_deg, a.m2cn, a.m2cm, a.m2cc});
    history.row({static_cast<double>(rec.step), rec.time, psi_deg, static_cast<double>(rec.subiterations),
                 rec.residual_first, rec.residual_last, rec.converged ? 1.0 : 0.0, last.ct, last.cq});
    if (rec.step > us.steps - steps_per_rev) {  // the last revolution's mean
      ct_sum += last.ct;
      cq_sum += last.cq;
      ++rev_steps;
    }
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const int done = rec.step - first;
    ctx.progress.status(fmt::format("step {:5d}/{}  psi {:6.2f}  subit {:2d} ({})  res {:.2e} -> {:.2e}  CT {:.5f}  "
                                    "<= {:.0f} s left",
                                    rec.step, us.steps, psi_deg, rec.subiterations, rec.converged ? "met" : "not met",
                                    rec.residual_first, rec.residual_last, last.ct,
                                    done > 0 ? t / done * (us.steps - rec.step) : 0.0));
  }
  history.flush();
  air.flush();
  session.save_checkpoint(us.checkpoint);
  flow::write_fields(ctx.out_dir, session.grid(), session.solver(), op);
  nlohmann::json& s = ctx.summary;
  s["ct"] = rev_steps > 0 ? ct_sum / rev_steps : last.ct;
  s["cq"] = rev_steps > 0 ? cq_sum / rev_steps : last.cq;
  s["ct_sigma"] = s["ct"].get<double>() / (blades * bg.chord / (std::numbers::pi * bg.radius));
  s["ct_averaged_steps"] = rev_steps;
  s["steps_total"] = session.steps_taken();
  s["steps_converged"] = session.steps_converged();
  s["cells"] = session.solver().cell_count();
  s["mu"] = mu;
  ctx.progress.message(fmt::format("CT {:.5f} (mean of the last {} steps), {} of {} steps met the subiteration tolerance",
                                   s["ct"].get<double>(), rev_steps, session.steps_converged(), session.steps_taken()));
  return session.steps_converged() == session.steps_taken() ? RunStatus::Converged : RunStatus::MaxIterations;
}

}  // namespace rotorflow::rotor_cfd
