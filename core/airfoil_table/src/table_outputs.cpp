#include "rotorflow/airfoil_table/table_outputs.hpp"

#include <fmt/format.h>

#include "rotorflow/core/output.hpp"
#include "rotorflow/sdk/errors.hpp"

namespace rotorflow::airfoil_table {

void write_table_csv(const std::filesystem::path& file, const TableSpec& spec, const std::vector<PointResult>& points) {
  // Column meanings: summary.json → columns (DESIGN.md §5, csv_columns.cpp).
  std::string text =
      "mach,alpha_deg,cl,cd,cm,status,iterations,residual_drop,steady_check,rerun,averaged,unsteady_steps,dt,average_t_start,"
      "average_time,average_chords,average_periods,cl_std,wall_seconds,folder\n";
  for (const auto& p : points) {
    const double len = p.averaged ? p.average.t_end - p.average.t_start : 0.0;
    text += fmt::format("{},{},{:.10g},{:.10g},{:.10g},{},{},{:.4f},{},{},{},{},{},{:.6g},{:.6g},{:.6g},{},{:.4g},{:.3f},{}\n",
                        p.mach, p.alpha_deg, p.cl, p.cd, p.cm, p.status, p.iterations, p.residual_drop,
                        p.steadiness_checked ? p.steadiness.kind : std::string("-"), p.rerun,
                        p.averaged ? 1 : 0, p.unsteady_steps, p.dt, p.averaged ? p.average.t_start : 0.0, len,
                        p.mach * len, p.averaged ? p.average.periods : 0, p.averaged ? p.average.cl_std : 0.0,
                        p.wall_seconds, p.folder.filename().string());
  }
  write_file_atomic(file, text);
}

liftingline::C81Table make_c81(const TableSpec& spec, const std::vector<PointResult>& points) {
  const std::size_t na = spec.alphas_deg.size(), nm = spec.machs.size();
  if (points.size() != na * nm) throw NumericalError("make_c81: point count does not match the table");
  liftingline::C81Table t;
  t.title = spec.airfoil_name;
  for (auto* c : {&t.cl, &t.cd, &t.cm}) {
    c->mach = spec.machs;
    c->alpha_deg = spec.alphas_deg;
    c->values.assign(na * nm, 0.0);
  }
  for (std::size_t j = 0; j < nm; ++j)
    for (std::size_t i = 0; i < na; ++i) {
      const PointResult& p = points[j * na + i];
      if (!p.has_coefficients())
        throw NumericalError(fmt::format("no coefficients at M {} alpha {} deg (status {})", p.mach, p.alpha_deg,
                                         p.status));
      t.cl.values[i * nm + j] = p.cl;
      t.cd.values[i * nm + j] = p.cd;
      t.cm.values[i * nm + j] = p.cm;
    }
  return t;
}

}  // namespace rotorflow::airfoil_table
