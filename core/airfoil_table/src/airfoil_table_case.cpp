#include "rotorflow/airfoil_table/airfoil_table_case.hpp"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <set>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "rotorflow/airfoil_table/point_runner.hpp"
#include "rotorflow/airfoil_table/table_outputs.hpp"
#include "rotorflow/airfoil_table/table_spec.hpp"
#include "rotorflow/flow/airfoil_case.hpp"
#include "rotorflow/grid/airfoil_grid.hpp"
#include "rotorflow/liftingline/c81_table.hpp"
#include "rotorflow/sdk/errors.hpp"

namespace rotorflow {
namespace airfoil_table {
namespace {

// `schema` without the keys in `drop` (the table sets them per point).
ParamSchema without(const ParamSchema& schema, const std::set<std::string>& drop) {
  ParamSchema out;
  for (const ParamSpec& spec : schema.specs()) {
    if (drop.count(spec.name)) continue;
    // add_* stores a spec of the right name and type; then copy every field.
    ParamSpec& copy = out.add_string(spec.name);
    copy = spec;
  }
  return out;
}

}  // namespace

CaseKind airfoil_table_case_kind() {
  CaseKind k;
  k.name = "airfoil_table";
  k.doc = "C81 airfoil table from 2-D CFD (thesis 3.1, Table 3.3): the airfoil case run at every Mach x alpha "
          "point in parallel; points without a steady state rerun time-accurately and time-averaged (3.1.2); "
          "table.csv, a C81 file, plots";
  const std::set<std::string> unsteady_only{"motion", "indicial", "gust", "vortex"};
  for (BlockSpec b : flow::airfoil_case_kind().blocks) {
    if (unsteady_only.count(b.name)) continue;
    if (b.name == "flow") {
      b.schema = without(b.schema, {"mach", "alpha_deg"});
      b.required = false;
      b.doc += "; mach and alpha_deg come from table.machs and table.alphas_deg";
    } else if (b.name == "solver") {
      b.schema = without(b.schema, {"mode", "steps", "steady_start"});
      b.doc += "; steady at every point; dt, order, subiterations, subiteration_tolerance are used by the "
               "time-accurate fallback (steps from table.unsteady_chords)";
    }
    k.blocks.push_back(std::move(b));
  }
  BlockSpec table;
  table.name = "table";
  table.doc = "Mach x alpha matrix of the C81 table and the treatment of points without a steady state";
  table.required = true;
  table.schema = table_schema();
  k.blocks.push_back(table);
  k.run = run_airfoil_table;
  // The list checks (sorted, distinct, C81 limits) also run for `rotorflow check`.
  k.validate = [](const Case& c) { (void)table_spec_from(c); };
  // Points run in parallel, each with a grid of its own.
  k.estimate_memory = [](const Case& c) {
    MemoryItem m = grid::mesh_memory_estimate(c, flow::kFlowBytesPerNode);
    const long long threads = c.params("table").has("point_threads") ? c.params("table").integer("point_threads") : 1;
    if (threads > 1) {
      m.bytes *= static_cast<double>(threads);
      m.keys += " x table.point_threads " + std::to_string(threads);
    }
    return std::vector<MemoryItem>{m};
  };
  return k;
}

RunStatus run_airfoil_table(RunContext& ctx) {
  const Case& c = ctx.c;
  if (ctx.restart)
    throw ConfigError(fmt::format("{}: --restart: an airfoil_table run has no checkpoint of its own; rerun single "
                                  "points with rotorflow run points/<label>/case.info --restart ...",
                                  c.file));
  const TableSpec spec = table_spec_from(c);
  const std::size_t na = spec.alphas_deg.size(), nm = spec.machs.size(), n = na * nm;
  const int threads = ctx.threads > 0 ? ctx.threads : tbb::this_task_arena::max_concurrency();
  const int parallel_points = std::max(1, threads / spec.point_threads);
  ctx.progress.message(fmt::format("{}: {} points ({} Mach x {} alpha), {} in parallel with {} solver thread(s) "
                                   "each",
                                   c.name, n, nm, na, std::min<std::size_t>(parallel_points, n), spec.point_threads));
  std::vector<PointResult> points(n);
  std::mutex report;
  std::atomic<int> done{0};
  tbb::task_arena arena(parallel_points);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t k = r.begin(); k != r.end(); ++k) {
        const std::size_t j = k / na, i = k % na;  // Mach-major
        PointResult p = run_point(c, ctx.registry, spec, spec.machs[j], spec.alphas_deg[i], ctx.out_dir);
        const int d = ++done;
        {
          std::lock_guard<std::mutex> lock(report);
          ctx.progress.message(fmt::format(
              "[{}/{}] M {} alpha {}: {}{}  CL {:.5f} CD {:.5f} CM {:.5f}  ({} it, {:.1f} s){}", d, n, p.mach,
              p.alpha_deg, p.status,
              p.averaged ? fmt::format(" over {} periods, {:.3g} chords", p.average.periods,
                                       p.mach * (p.average.t_end - p.average.t_start))
                         : "",
              p.cl, p.cd, p.cm, p.iterations, p.wall_seconds, p.error.empty() ? "" : "  " + p.error));
          if (p.steadiness_checked) ctx.progress.message("    steady history: " + p.steadiness.reason);
        }
        points[k] = std::move(p);
      }
    });
  });

  int converged = 0, max_it = 0, averaged = 0, failed = 0, refused = 0, rerun_failed = 0;
  double point_seconds = 0;
  std::vector<std::string> missing;
  for (const auto& p : points) {
    point_seconds += p.wall_seconds;
    if (p.rerun == "refused") ++refused;
    if (p.rerun == "diverged" || p.rerun == "failed") ++rerun_failed;
    if (p.status == "converged") ++converged;
    else if (p.status == "max_iterations") ++max_it;
    else if (p.status == "averaged") ++averaged;
    else {
      ++failed;
      missing.push_back(fmt::format("{} ({})", p.folder.filename().string(), p.status));
    }
  }
  write_table_csv(ctx.out_dir / "table.csv", spec, points);
  nlohmann::json& s = ctx.summary;
  s["points"] = n;
  s["converged"] = converged;
  s["max_iterations"] = max_it;
  s["averaged"] = averaged;
  s["failed"] = failed;
  s["rerun_refused"] = refused;
  s["rerun_failed"] = rerun_failed;
  s["table_csv"] = "table.csv";
  s["airfoil_name"] = spec.airfoil_name;
  s["machs"] = spec.machs;
  s["alphas_deg"] = spec.alphas_deg;
  s["threads"] = threads;
  s["parallel_points"] = std::min<std::size_t>(parallel_points, n);
  s["point_seconds"] = point_seconds;
  // plots false: the CLI makes no plots at the end of the run (python/rotorflow/plot.py).
  if (!spec.plots) s["plots"] = false;
  if (failed > 0) {
    // A C81 table has a value at every (alpha, Mach); a hole is not filled in.
    s["c81_file"] = nullptr;
    std::string list;
    for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
    s["error"] = fmt::format("{} of {} points have no coefficients: {}; table.csv written, no C81 file", failed, n,
                             list);
    ctx.progress.message(s["error"].get<std::string>());
    return RunStatus::Failed;
  }
  liftingline::write_c81(ctx.out_dir / spec.c81_file, make_c81(spec, points));
  s["c81_file"] = spec.c81_file;
  return max_it > 0 ? RunStatus::MaxIterations : RunStatus::Converged;
}

}  // namespace airfoil_table

void register_airfoil_table_case_kinds(CaseKindTable& table) { table.add(airfoil_table::airfoil_table_case_kind()); }

}  // namespace rotorflow
