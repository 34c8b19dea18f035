#pragma once
// Outputs of an airfoil table (in the run's output folder):
//  - table.csv: one row per point (Mach-major, alpha ascending) with the
//    coefficients, the point status, the steady iterations and, for averaged
//    points, the averaging interval, its length in c/a_inf and in chords, the
//    whole CL periods in it and the CL standard deviation;
//  - the C81 file (lifting-line writer, liftingline::write_c81), written only
//    when every point has coefficients;
//  - the plots (cl_alpha.png, cd_alpha.png, cm_alpha.png, each averaged
//    point's cl_history.png) are drawn from table.csv and the points' loads.csv
//    by python/rotorflow/plot.py (`rotorflow plot`).
#include <filesystem>
#include <vector>

#include "rotorflow/airfoil_table/point_runner.hpp"
#include "rotorflow/airfoil_table/table_spec.hpp"
#include "rotorflow/liftingline/c81_table.hpp"

namespace rotorflow::airfoil_table {

// `points` in Mach-major order: points[j * alphas.size() + i] is (machs[j], alphas[i]).
void write_table_csv(const std::filesystem::path& file, const TableSpec& spec, const std::vector<PointResult>& points);

// The C81 table of the points (all must have coefficients).
liftingline::C81Table make_c81(const TableSpec& spec, const std::vector<PointResult>& points);

}  // namespace rotorflow::airfoil_table
