// The standard pictures of a run, drawn from its CSV outputs, so every case kind
// gets them without plotting code of its own.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "rotorflow/core/plot_png.hpp"

namespace rotorflow {
namespace fs = std::filesystem;
namespace {

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::vector<std::vector<std::string>> text;  // the same cells as written
  int column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return static_cast<int>(i);
    return -1;
  }
  std::vector<double> values(int c) const {
    std::vector<double> v;
    for (const auto& r : rows) v.push_back(c >= 0 && c < static_cast<int>(r.size()) ? r[c] : NAN);
    return v;
  }
};

bool read_csv(const fs::path& p, Table& t) {
  // Only regular files of a sane size: an output replaced by /dev/full or a
  // FIFO would read forever.
  std::error_code ec;
  if (!fs::is_regular_file(p, ec) || fs::file_size(p, ec) > (std::uintmax_t(1) << 30)) return false;
  std::ifstream in(p);
  if (!in) return false;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (t.columns.empty()) {
      t.columns = cells;
      continue;
    }
    std::vector<double> r;
    t.text.push_back(cells);
    for (const auto& c : cells) {
      try {
        r.push_back(std::stod(c));
      } catch (...) {
        r.push_back(NAN);
      }
    }
    t.rows.push_back(std::move(r));
  }
  return !t.columns.empty() && !t.rows.empty();
}

PlotSpec titled(std::string title, std::string xlabel, std::string ylabel, bool log_y = false) {
  PlotSpec p;
  p.title = std::move(title);
  p.xlabel = std::move(xlabel);
  p.ylabel = std::move(ylabel);
  p.log_y = log_y;
  return p;
}

}  // namespace

std::vector<fs::path> write_standard_plots(const fs::path& out_dir) {
  std::vector<fs::path> written;
  const fs::path plots = out_dir / "plots";
  auto emit = [&](const std::string& name, const PlotSpec& spec) {
    std::error_code ec;
    fs::create_directories(plots, ec);
    write_plot_png(plots / name, spec);
    written.push_back(plots / name);
  };
  Table t;
  if (read_csv(out_dir / "history.csv", t) && t.column("residual") >= 0) {
    const int x = t.column("iteration") >= 0 ? t.column("iteration") : t.column("step");
    PlotSpec s = titled("Convergence", "iteration", "residual", true);
    s.series.push_back({t.values(x), t.values(t.column("residual")), "residual"});
    emit("convergence.png", s);
    if (t.column("cl") >= 0) {
      PlotSpec f = titled("Force history", "iteration", "coefficient");
      for (const char* c : {"cl", "cd", "cm"})
        if (t.column(c) >= 0) f.series.push_back({t.values(x), t.values(t.column(c)), c});
      emit("forces.png", f);
    }
  }
  Table s;
  if (read_csv(out_dir / "surface.csv", s) && s.column("cp") >= 0 && s.column("x") >= 0) {
    PlotSpec p = titled("Surface pressure", "x/c", "Cp");
    p.invert_y = true;
    p.series.push_back({s.values(s.column("x")), s.values(s.column("cp")), "Cp", true});
    emit("cp.png", p);
  }
  Table l;
  if (read_csv(out_dir / "loads.csv", l) && l.column("s") >= 0) {
    PlotSpec p = titled("Unsteady loads", "s (semichords)", "coefficient");
    for (const char* c : {"cl", "cn", "cm"})
      if (l.column(c) >= 0) p.series.push_back({l.values(l.column("s")), l.values(l.column(c)), c});
    if (!p.series.empty()) emit("loads.png", p);
  }
  Table a;
  if (read_csv(out_dir / "airloads.csv", a) && a.column("r_R") >= 0 && a.column("psi_deg") >= 0) {
    for (const char* q : {"M2cn", "M2cm"}) {
      if (a.column(q) < 0) continue;
      std::map<double, PlotSeries> by_station;
      for (const auto& r : a.rows) {
        auto& ser = by_station[r[a.column("r_R")]];
        ser.x.push_back(r[a.column("psi_deg")]);
        ser.y.push_back(r[a.column(q)]);
      }
      PlotSpec p = titled(std::string("Airloads ") + q, "azimuth (deg)", q);
      // At most six stations, spread over the span, so the picture stays readable.
      const std::size_t n = by_station.size(), keep = std::min<std::size_t>(6, n);
      std::size_t idx = 0;
      for (auto& [r, ser] : by_station) {
        if (keep < n && (idx * (keep - 1)) % (n - 1) >= keep - 1 && idx != n - 1) {
          ++idx;
          continue;
        }
        char label[32];
        std::snprintf(label, sizeof label, "r/R %.3g", r);
        ser.label = label;
        p.series.push_back(ser);
        ++idx;
      }
      emit(std::string("airloads_") + q + ".png", p);
    }
  }
  Table fan;
  if (read_csv(out_dir / "fan_plot.csv", fan) && fan.column("omega_rad_s") >= 0 && fan.column("frequency_hz") >= 0 &&
      fan.column("mode") >= 0) {
    // Frequencies against rotor speed with the n/rev lines a resonance is read from.
    std::map<int, PlotSeries> modes;
    const int cw = fan.column("omega_rad_s"), cf = fan.column("frequency_hz"), cm = fan.column("mode"),
              cl = fan.column("label");
    double wmax = 0.0;
    for (std::size_t i = 0; i < fan.rows.size(); ++i) {
      const auto& r = fan.rows[i];
      auto& ser = modes[static_cast<int>(r[cm])];
      ser.x.push_back(r[cw] / (2.0 * M_PI));
      ser.y.push_back(r[cf]);
      if (cl >= 0 && cl < static_cast<int>(fan.text[i].size())) ser.label = fan.text[i][cl];
      wmax = std::max(wmax, r[cw] / (2.0 * M_PI));
    }
    PlotSpec p = titled("Fan plot", "rotor speed (Hz)", "frequency (Hz)");
    for (auto& [m, ser] : modes) p.series.push_back(ser);
    for (int n = 1; n <= 6; ++n) p.series.push_back({{0.0, wmax}, {0.0, n * wmax}, "", false, true});
    emit("fan_plot.png", p);
  }
  Table sec;
  if (read_csv(out_dir / "sections.csv", sec) && sec.column("eta") >= 0 && sec.column("cl_over_CL") >= 0) {
    PlotSpec p = titled("Spanwise loading", "eta = 2y/b", "cl / CL");
    p.series.push_back({sec.values(sec.column("eta")), sec.values(sec.column("cl_over_CL")), "cl/CL"});
    emit("spanwise_loading.png", p);
  }
  return written;
}

}  // namespace rotorflow
