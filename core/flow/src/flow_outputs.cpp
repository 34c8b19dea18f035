#include "rotorflow/flow/flow_outputs.hpp"

#include <cmath>

#include "rotorflow/core/output.hpp"
#include "rotorflow/grid/plot3d.hpp"
#include "rotorflow/grid/vtk_writer.hpp"

namespace rotorflow::flow {

namespace {

// Node values as the average of the cells around each node (PLOT3D, VTK).
std::vector<double> node_average(const grid::Block& g, const BlockData& b, int var) {
  const BlockLayout& L = b.m.layout;
  std::vector<double> sum(g.node_count(), 0.0), cnt(g.node_count(), 0.0);
  for (int k = 0; k < L.ck; ++k)
    for (int j = 0; j < L.cj; ++j)
      for (int i = 0; i < L.ci; ++i) {
        const double v = b.q[var][L.idx(i, j, k)];
        for (int dk = 0; dk < 2; ++dk)
          for (int dj = 0; dj < 2; ++dj)
            for (int di = 0; di < 2; ++di) {
              const std::size_t n = g.node(i + di, j + dj, k + dk);
              sum[n] += v;
              cnt[n] += 1;
            }
      }
  for (std::size_t n = 0; n < sum.size(); ++n) sum[n] /= cnt[n];
  return sum;
}

}  // namespace

namespace {
const std::vector<std::string> kHistoryColumns{"iteration", "time",     "residual", "res_rho", "res_rhou", "res_rhov",
                                               "res_rhow",  "res_e",    "max_res_rho", "max_block", "max_i",
                                               "max_j",     "max_k",    "cfl",      "cl",      "cd",       "cm"};
}  // namespace

SteadyHistory::SteadyHistory(const std::filesystem::path& file, std::optional<int> resume_after)
    : csv_(resume_after ? CsvWriter::resume(file, kHistoryColumns, *resume_after) : CsvWriter(file, kHistoryColumns)) {}

void SteadyHistory::row(const IterationRecord& rec, double t) {
  const auto& n = rec.norms;
  csv_.row({static_cast<double>(rec.iteration), t, n.l2[0], n.l2[0], n.l2[1], n.l2[2], n.l2[3], n.l2[4], n.max[0],
            static_cast<double>(n.max_block), static_cast<double>(n.max_i), static_cast<double>(n.max_j),
            static_cast<double>(n.max_k), rec.cfl, rec.forces.cl, rec.forces.cd, rec.forces.cm});
  csv_.flush();
}

void write_fields(const std::filesystem::path& out, const grid::Grid& g, const FlowSolver& s,
                  const Params& output) {
  const FlowConditions& fc = s.flow();
  if (output.flag("plot3d")) {
    grid::write_plot3d_grid(out / "grid.xyz", g);
    grid::Plot3dSolution sol;
    sol.mach = fc.mach;
    sol.alpha_deg = fc.alpha_deg;
    for (std::size_t b = 0; b < g.blocks.size(); ++b) {
      std::vector<double> q;
      for (int v = 0; v < 5; ++v) {
        const auto nv = node_average(g.blocks[b], s.blocks()[b], v);
        q.insert(q.end(), nv.begin(), nv.end());
      }
      sol.q.push_back(std::move(q));
    }
    grid::write_plot3d_solution(out / "solution.q", g, sol);
  }
  if (output.flag("vtk")) {
    std::vector<std::vector<grid::VtkArray>> cells(g.blocks.size());
    const double qinf = 0.5 * fc.coefficient_mach() * fc.coefficient_mach();
    for (std::size_t b = 0; b < g.blocks.size(); ++b) {
      const BlockData& d = s.blocks()[b];
      const BlockLayout& L = d.m.layout;
      grid::VtkArray rho{"density", 1, {}}, vel{"velocity", 3, {}}, p{"pressure", 1, {}}, mach{"mach", 1, {}},
          cp{"cp", 1, {}};
      for (int k = 0; k < L.ck; ++k)
        for (int j = 0; j < L.cj; ++j)
          for (int i = 0; i < L.ci; ++i) {
            const std::size_t c = L.idx(i, j, k);
            const double r = d.w[0][c], u = d.w[1][c], v = d.w[2][c], w = d.w[3][c], pr = d.w[4][c];
            rho.values.push_back(r);
            vel.values.insert(vel.values.end(), {u, v, w});
            p.values.push_back(pr);
            mach.values.push_back(std::sqrt((u * u + v * v + w * w) / (fc.gamma * pr / r)));
            cp.values.push_back((pr - 1.0 / fc.gamma) / qinf);
          }
      cells[b] = {rho, vel, p, mach, cp};
    }
    grid::write_vts_grid(out / "flow.vts", g, {}, cells);
  }
  CsvWriter surf(out / "surface.csv", {"x", "y", "z", "cp", "cf"});
  for (const auto& pt : s.surface()) surf.row({pt.x, pt.y, pt.z, pt.cp, pt.cf});
}

}  // namespace rotorflow::flow
