#pragma once
// Field and surface outputs of a flow solution (DESIGN.md §5): grid.xyz and
// solution.q (PLOT3D, node averages of the cells), flow.vts (VTK, cell data),
// surface.csv (wall face centres, Cp, Cf), as the `output` block asks.
#include <filesystem>
#include <optional>

#include "rotorflow/core/output.hpp"
#include "rotorflow/flow/flow_solver.hpp"
#include "rotorflow/flow/steady_driver.hpp"
#include "rotorflow/grid/structured_grid.hpp"
#include "rotorflow/sdk/params.hpp"

namespace rotorflow::flow {

// history.csv of a steady run (DESIGN.md §5): one row per iteration, each
// flushed as it is written so the file never lags a checkpoint. A restart
// (`resume_after` = the checkpoint's iteration) keeps the rows up to it and
// appends, so a run restarted into its own folder has one continuous history.
class SteadyHistory {
 public:
  explicit SteadyHistory(const std::filesystem::path& file, std::optional<int> resume_after = std::nullopt);
  void row(const IterationRecord& rec, double wall_seconds);
  void flush() { csv_.flush(); }

 private:
  CsvWriter csv_;
};

void write_fields(const std::filesystem::path& out, const grid::Grid& g, const FlowSolver& s, const Params& output);

}  // namespace rotorflow::flow
