#include "rotorflow/airfoil_table/table_spec.hpp"

#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "rotorflow/sdk/errors.hpp"

namespace rotorflow::airfoil_table {

ParamSchema table_schema() {
  ParamSchema s;
  s.add_real_list("machs").make_required().range(0, 5, false, true).with_unit("-")
      .with_doc("free-stream Mach numbers of the table, strictly increasing, comma separated (0.3,0.5,0.7)");
  s.add_real_list("alphas_deg").make_required().range(-90, 90).with_unit("deg")
      .with_doc("angles of attack, strictly increasing, comma separated (-4,0,4,8)");
  s.add_string("airfoil_name")
      .with_doc("C81 title, at most 30 characters (default: geometry.airfoil, else the case name)");
  s.add_string("c81_file", std::string("table.c81")).with_doc("C81 file name in the output folder");
  s.add_choice("unsteady_fallback", {"none", "oscillating", "unconverged"}, "oscillating")
      .with_doc("points that stop at solver.max_iterations: none = keep the last steady iterate; oscillating = "
                "rerun time-accurately and time-average those whose history does not settle (thesis 3.1.2); "
                "unconverged = rerun every one of them");
  s.add_real("average_fraction", 0.5).range(0, 1, false, true).with_unit("-")
      .with_doc("last part of the time-accurate history averaged (cut to whole CL periods when it holds any)");
  s.add_real("unsteady_chords", 30.0).range(0, 1e4, false, true).with_unit("c")
      .with_doc("length of the time-accurate rerun in chords travelled: steps = unsteady_chords / (M dt)");
  s.add_real("detect_fraction", 0.25).range(0, 1, false, true).with_unit("-")
      .with_doc("last part of the steady history examined for a steady state");
  s.add_real("residual_stall_rate", 0.5).at_least(0).with_unit("orders per 1000 iterations")
      .with_doc("a residual falling slower than this over the examined part counts as stalled");
  s.add_int("detect_min_iterations", 200).at_least(8)
      .with_doc("the examined part holds at least this many iterations (shorter windows see start transients)");
  s.add_int("detect_min_reversals", 4).at_least(2)
      .with_doc("sign changes of dCL/diteration in the examined part needed to call it an oscillation");
  s.add_real("cl_band", 1e-4).at_least(0).with_unit("-")
      .with_doc("CL varying less than this over the examined part counts as settled (steady)");
  s.add_int("point_threads", 1).at_least(1)
      .with_doc("solver threads of each point; the points run in parallel on the remaining threads");
  s.add_bool("plots", true).with_doc("make the plots at the end of the run (rotorflow plot: plots/cl_alpha.png, cd_alpha.png, cm_alpha.png, each averaged point's unsteady/cl_history.png)");
  return s;
}

std::string point_label(double mach, double alpha_deg) { return fmt::format("M{:.2f}_a{:.2f}", mach, alpha_deg); }

namespace {

void check_increasing(const Case& c, const std::string& key, const std::vector<double>& v, const char* what) {
  if (v.empty())
    throw ConfigError(fmt::format("{}: table.{}: expected at least one {}, got an empty list", c.file, key, what));
  if (v.size() > 99)
    throw ConfigError(fmt::format("{}: table.{}: expected at most 99 values (C81 counts are two digits), got {}",
                                  c.file, key, v.size()));
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (!(v[i] > v[i - 1]))
      throw ConfigError(fmt::format("{}: table.{}: expected strictly increasing values, got {} after {} in [{}]",
                                    c.file, key, v[i], v[i - 1], fmt::join(v, ", ")));
    // Point folders are labelled with two decimals; two values with one label
    // would share a folder.
    if (fmt::format("{:.2f}", v[i]) == fmt::format("{:.2f}", v[i - 1]))
      throw ConfigError(fmt::format("{}: table.{}: expected values that differ in the second decimal (point folders are labelled with two), got {} and {}", c.file, key,
                                    v[i - 1], v[i]));
  }
}

}  // namespace

TableSpec table_spec_from(const Case& c) {
  const Params& p = c.params("table");
  TableSpec t;
  t.machs = p.reals("machs");
  t.alphas_deg = p.reals("alphas_deg");
  check_increasing(c, "machs", t.machs, "Mach number");
  check_increasing(c, "alphas_deg", t.alphas_deg, "angle of attack");
  if (p.has("airfoil_name")) {
    t.airfoil_name = p.text("airfoil_name");
  } else if (c.has("geometry") && c.params("geometry").has("airfoil")) {
    t.airfoil_name = c.params("geometry").text("airfoil");
  } else {
    t.airfoil_name = c.name;
  }
  if (t.airfoil_name.size() > 30)
    throw ConfigError(fmt::format("{}: table.airfoil_name: expected at most 30 characters (the C81 title field), "
                                  "got '{}' ({})",
                                  c.file, t.airfoil_name, t.airfoil_name.size()));
  t.c81_file = p.text("c81_file");
  if (t.c81_file.empty() || t.c81_file.find('/') != std::string::npos)
    throw ConfigError(fmt::format("{}: table.c81_file: expected a file name without folders, got '{}'", c.file,
                                  t.c81_file));
  const std::string& fb = p.text("unsteady_fallback");
  t.fallback = fb == "none" ? Fallback::None : fb == "unconverged" ? Fallback::Unconverged : Fallback::Oscillating;
  t.average_fraction = p.real("average_fraction");
  t.unsteady_chords = p.real("unsteady_chords");
  t.steadiness.window_fraction = p.real("detect_fraction");
  t.steadiness.residual_stall_rate = p.real("residual_stall_rate");
  t.steadiness.min_window = static_cast<int>(p.integer("detect_min_iterations"));
  t.steadiness.min_reversals = static_cast<int>(p.integer("detect_min_reversals"));
  t.steadiness.cl_band = p.real("cl_band");
  t.point_threads = static_cast<int>(p.integer("point_threads"));
  t.plots = p.flag("plots");
  return t;
}

}  // namespace rotorflow::airfoil_table
