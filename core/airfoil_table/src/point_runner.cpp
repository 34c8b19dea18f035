#include "rotorflow/airfoil_table/point_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>

#include <boost/property_tree/info_parser.hpp>
#include <fmt/format.h>

#include "rotorflow/core/csv_columns.hpp"
#include "rotorflow/core/output.hpp"
#include "rotorflow/flow/airfoil_case.hpp"
#include "rotorflow/flow/flow_outputs.hpp"
#include "rotorflow/flow/flow_params.hpp"
#include "rotorflow/flow/flow_session.hpp"
#include "rotorflow/sdk/errors.hpp"

namespace rotorflow::airfoil_table {
namespace fs = std::filesystem;
namespace pt = boost::property_tree;

namespace {

std::string shortest(double x) { return fmt::format("{}", x); }

// The case of one point as the airfoil kind would read it, kept in the point's
// folder as a record (case.info: it reruns the point alone with `rotorflow
// run`); the table itself runs the point in memory and never reads it back.
void write_point_record(const Case& table_case, const pt::ptree& tree, const fs::path& dir) {
  fs::create_directories(dir);
  std::ostringstream os;
  os << "; airfoil run of a point of the airfoil_table case " << table_case.file
     << "\n; (a record of the point: paths are relative to that case file's folder)\n";
  pt::write_info(os, tree);
  write_file_atomic(dir / "case.info", os.str());
}

void write_point_summary(const fs::path& dir, const std::string& name, const RunOutcome& o, nlohmann::json s,
                         double wall_seconds) {
  s["case"] = name;
  s["status"] = to_string(o.status);
  s["wall_seconds"] = wall_seconds;
  if (!o.message.empty()) s["error"] = o.message;
  add_csv_columns(s, dir);
  write_file_atomic(dir / "summary.json", s.dump(2) + "\n");
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

pt::ptree point_tree(const Case& table_case, double mach, double alpha_deg,
                     const std::vector<std::pair<std::string, std::string>>& solver_overrides) {
  pt::ptree t;
  for (const auto& [key, node] : table_case.tree)
    if (key != "table") t.add_child(key, node);
  t.put("case.kind", "airfoil");
  t.put("case.name", table_case.name + "_" + point_label(mach, alpha_deg));
  t.put("flow.mach", shortest(mach));
  t.put("flow.alpha_deg", shortest(alpha_deg));
  t.put("solver.mode", "steady");
  for (const auto& [k, v] : solver_overrides) t.put("solver." + k, v);
  return t;
}

PointResult run_point(const Case& table_case, const Registry& registry, const TableSpec& spec, double mach,
                      double alpha_deg, const fs::path& out_root) {
  PointResult p;
  p.mach = mach;
  p.alpha_deg = alpha_deg;
  p.folder = out_root / "points" / point_label(mach, alpha_deg);
  const std::string name = table_case.name + "_" + point_label(mach, alpha_deg);
  write_point_record(table_case, point_tree(table_case, mach, alpha_deg, {}), p.folder);

  // The airfoil kind's blocks, through the flow module's own translations.
  const Params& fp = table_case.params("flow");
  const Params& sp = table_case.params("solver");
  const Params& op = table_case.params("output");
  const bool viscous_run = fp.has("reynolds");
  Progress quiet(true, false);
  flow::FlowModels models = flow::airfoil_case_models(table_case, registry, viscous_run);
  const grid::Grid g = flow::airfoil_case_grid(table_case, viscous_run, quiet);
  flow::FlowConditions fc = flow::flow_conditions_from(fp);
  fc.mach = mach;
  fc.alpha_deg = alpha_deg;
  flow::FlowSession session(g, fc, std::move(models), flow::session_options_from(sp, spec.point_threads));

  // Steady run, its history kept in memory for the steadiness verdict.
  std::vector<double> residual, cl;
  flow::SteadyResult steady;
  nlohmann::json summary = nlohmann::json::object();
  const auto t0 = std::chrono::steady_clock::now();
  const RunOutcome o = run_guarded([&] {
    const flow::SteadySettings st = flow::steady_settings_from(sp, op, p.folder / "checkpoint.bin");
    session.set_steady_settings(st);
    flow::SteadyHistory history(p.folder / "history.csv");
    steady = session.run_steady([&](const flow::IterationRecord& rec) {
      history.row(rec, seconds_since(t0));
      residual.push_back(rec.norms.l2[0]);
      cl.push_back(rec.forces.cl);
    });
    history.flush();
    if (steady.status != flow::SteadyStatus::Diverged) session.save_checkpoint(st.checkpoint);
    flow::write_fields(p.folder, g, session.solver(), op);
    summary["iterations"] = steady.iterations;
    summary["residual_drop"] = steady.residual_drop;
    summary["cl"] = steady.forces.cl;
    summary["cd"] = steady.forces.cd;
    summary["cm"] = steady.forces.cm;
    summary["cd_pressure"] = steady.forces.cd - steady.forces.cd_friction;
    summary["cd_friction"] = steady.forces.cd_friction;
    summary["cells"] = session.solver().cell_count();
    if (steady.status == flow::SteadyStatus::Diverged)
      throw NumericalError(fmt::format("diverged at {}; last good state in {}", steady.message, st.checkpoint.string()));
    return steady.status == flow::SteadyStatus::Converged ? RunStatus::Converged : RunStatus::MaxIterations;
  });
  p.wall_seconds = seconds_since(t0);
  write_point_summary(p.folder, name, o, summary, p.wall_seconds);
  // Bad input is the same at every point and stops the table.
  if (o.bad_input) std::rethrow_exception(o.error);
  p.status = to_string(o.status);
  p.error = o.message;
  p.iterations = steady.iterations;
  p.residual_drop = steady.residual_drop;
  if (o.status == RunStatus::Converged || o.status == RunStatus::MaxIterations) {
    p.cl = steady.forces.cl;
    p.cd = steady.forces.cd;
    p.cm = steady.forces.cm;
  }
  if (o.status != RunStatus::MaxIterations) return p;

  // The verdict is recorded also when no rerun is asked for (table.csv steady_check).
  p.steadiness = classify_steady_history(residual, cl, spec.steadiness);
  p.steadiness_checked = true;
  if (spec.fallback == Fallback::None) return p;
  if (spec.fallback == Fallback::Oscillating && !p.steadiness.oscillating) return p;

  // Time-accurate rerun from the last steady iterate, in memory (thesis
  // Section 3.1.2): dual time on the fixed grid, the loads of every step.
  const fs::path udir = p.folder / "unsteady";
  fs::create_directories(udir);
  p.dt = sp.real("dt");
  p.unsteady_steps = static_cast<int>(std::ceil(spec.unsteady_chords / (mach * p.dt)));
  std::vector<double> time, ucl, ucd, ucm;
  nlohmann::json usummary = nlohmann::json::object();
  const auto t1 = std::chrono::steady_clock::now();
  const RunOutcome u = run_guarded([&] {
    flow::UnsteadySettings us = flow::unsteady_settings_from(sp, op, udir / "checkpoint.bin");
    us.steps = p.unsteady_steps;
    session.start_unsteady(us);
    // The columns of the airfoil kind's loads.csv (a fixed grid: cn = cy).
    CsvWriter loads(udir / "loads.csv", {"s", "time", "cl", "cd", "cm", "cn", "alpha_deg"});
    while (session.step() < us.steps) {
      const flow::StepRecord rec = session.advance();
      time.push_back(rec.time);
      ucl.push_back(rec.forces.cl);
      ucd.push_back(rec.forces.cd);
      ucm.push_back(rec.forces.cm);
      loads.row({2.0 * mach * rec.time / fc.chord, rec.time, rec.forces.cl, rec.forces.cd, rec.forces.cm,
                 rec.forces.cy, alpha_deg});
    }
    loads.flush();
    usummary["steps_total"] = session.steps_taken();
    usummary["steps_converged"] = session.steps_converged();
    return session.steps_converged() == session.steps_taken() ? RunStatus::Converged : RunStatus::MaxIterations;
  });
  p.wall_seconds += seconds_since(t1);
  write_point_summary(udir, name + "_unsteady", u, usummary, seconds_since(t1));
  if (u.bad_input && u.error) {
    try {
      std::rethrow_exception(u.error);
    } catch (const ConfigError& e) {
      // The flow module refuses the time-accurate run of this configuration:
      // the point keeps its last steady iterate, flagged, and the table goes on.
      p.rerun = "refused";
      p.error = std::string("time-accurate rerun refused: ") + e.what();
      return p;
    }
  }
  // A rerun that diverges or fails leaves the point as the steady run left it
  // (status max_iterations, flagged in the rerun column): the table keeps a
  // value there rather than losing the C81 file to one point.
  if (u.status != RunStatus::Converged && u.status != RunStatus::MaxIterations) {
    p.rerun = to_string(u.status);
    p.error = "time-accurate rerun: " + u.message;
    return p;
  }
  try {
    p.average = time_average(time, ucl, ucd, ucm, spec.average_fraction);
  } catch (const NumericalError& e) {
    p.rerun = "failed";
    p.error = std::string("time average: ") + e.what();
    return p;
  }
  // The lift time history with the averaging interval (thesis Fig. 3.4, right):
  // unsteady/cl_history.png by python/rotorflow/plot.py, from loads.csv and table.csv.
  if (u.status == RunStatus::MaxIterations)
    p.error = fmt::format("time-accurate rerun: {} of {} steps reached the subiteration tolerance",
                          usummary["steps_converged"].get<int>(), usummary["steps_total"].get<int>());
  p.rerun = "averaged";
  p.averaged = true;
  p.status = "averaged";
  p.cl = p.average.cl;
  p.cd = p.average.cd;
  p.cm = p.average.cm;
  return p;
}

}  // namespace rotorflow::airfoil_table
