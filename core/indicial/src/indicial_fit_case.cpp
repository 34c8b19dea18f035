#include "rotorflow/indicial/indicial_fit_case.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "rotorflow/core/output.hpp"
#include "rotorflow/indicial/response_csv.hpp"
#include "rotorflow/sdk/errors.hpp"

namespace rotorflow::indicial {
namespace {

BlockSpec input_block() {
  BlockSpec b;
  b.name = "input";
  b.required = true;
  b.doc = "the response history to fit";
  // Not declared with unit "file" (which `check` opens): it is usually the
  // loads.csv of a run made after this case file is written.
  b.schema.add_string("file").make_required().with_doc("CSV file with a header line (e.g. loads.csv of an unsteady "
                                                      "run); relative to the case file");
  b.schema.add_string("column", std::string("cn")).with_doc("response column");
  b.schema.add_string("time_column", std::string("s")).with_doc("time column, semichords travelled since the step");
  b.schema.add_real("step_deg", 0.0)
      .at_least(0.0)
      .with_unit("deg")
      .with_doc("step size; the column is divided by it in radians (Eqs. 4.1-4.2 are per radian). 0: the column "
                "is already per radian");
  b.schema.add_real("s_min", 0.0).with_unit("-").with_doc("rows with s < s_min are ignored");
  b.schema.add_real("s_max").with_unit("-").with_doc("rows with s > s_max are ignored (default: none)");
  return b;
}

BlockSpec model_block() {
  BlockSpec b;
  b.name = "model";
  b.doc = "the exponential series (Eq. 4.1 lift, Eq. 4.2 moment)";
  b.schema.add_choice("form", {"lift", "moment", "series"}, std::string("lift"))
      .with_doc("lift: 4/M exp(-s/T) + Y(1 - sum A exp(-b s)) (Eq. 4.1); moment: -1/M ... (Eq. 4.2); series: "
                "Y(1 - sum A exp(-b s))");
  b.schema.add_int("terms", 5).range(1, 10).with_doc("number N of exponential terms");
  b.schema.add_real("mach").range(0.0, 1.0, false, false).with_doc(
      "free-stream Mach number: the non-circulatory amplitude and the exact initial value and slope (Eqs. D.1-D.2)");
  b.schema.add_real("initial_value").with_doc("exact y(0), an equality constraint (default from Eqs. D.1-D.2)");
  b.schema.add_real("initial_slope").with_doc("exact y'(0), an equality constraint (default from Eqs. D.1-D.2)");
  b.schema.add_real("steady_value").with_doc("steady value Y (C_l_alpha, C_m_alpha); fitted when absent");
  b.schema.add_real("nc_amplitude").with_doc("non-circulatory amplitude P; default 4/M (lift), -1/M (moment)");
  b.schema.add_int("starts", 4).range(1, 50).with_doc("Levenberg-Marquardt runs from the best grid starts");
  return b;
}

BlockSpec output_block() {
  BlockSpec b;
  b.name = "output";
  b.doc = "outputs";
  b.schema.add_bool("fit_curve", true).with_doc("write fit.csv (s, data, fit, error)");
  return b;
}

std::optional<double> optional_real(const Params& p, const std::string& k) {
  if (p.has(k)) return p.real(k);
  return std::nullopt;
}

RunStatus run(RunContext& ctx) {
  const Case& c = ctx.c;
  const Params& in = c.params("input");
  const Params& md = c.params("model");
  const std::filesystem::path file = c.resolve_path(in.text("file"));
  ResponseColumns data = read_response_csv(file, in.text("time_column"), in.text("column"));
  const double step = in.real("step_deg") * std::numbers::pi / 180.0;
  std::vector<double> s, y;
  const double s_min = in.real("s_min");
  const std::optional<double> s_max = optional_real(in, "s_max");
  for (std::size_t k = 0; k < data.time.size(); ++k) {
    if (data.time[k] < s_min || (s_max && data.time[k] > *s_max)) continue;
    s.push_back(data.time[k]);
    y.push_back(step > 0.0 ? data.value[k] / step : data.value[k]);
  }
  if (s.size() < 8)
    throw IoError(fmt::format("{}: {} rows with {} <= {} <= {}, the fit needs at least 8", file.string(), s.size(),
                              s_min, in.text("time_column"), s_max ? fmt::format("{}", *s_max) : "inf"));
  FitSpec spec;
  const std::string form = md.text("form");
  spec.form = form == "lift" ? SeriesForm::Lift : form == "moment" ? SeriesForm::Moment : SeriesForm::Series;
  spec.terms = static_cast<int>(md.integer("terms"));
  spec.mach = optional_real(md, "mach");
  spec.initial_value = optional_real(md, "initial_value");
  spec.initial_slope = optional_real(md, "initial_slope");
  spec.steady_value = optional_real(md, "steady_value");
  spec.nc_amplitude = optional_real(md, "nc_amplitude");
  spec.starts = static_cast<int>(md.integer("starts"));
  try {
    ctx.progress.message(fmt::format("fitting {} samples of '{}' from {} with {} terms ({} form)", s.size(),
                                     in.text("column"), file.string(), spec.terms, form));
    const FitResult fit = fit_indicial_response(s, y, spec);
    double ymax = 0.0;
    for (double v : y) ymax = std::max(ymax, std::abs(v));
    const std::string what = spec.form == SeriesForm::Lift     ? "Eq. 4.1 (thesis)"
                             : spec.form == SeriesForm::Moment ? "Eq. 4.2 (thesis)"
                                                               : "Y(1 - sum A_i exp(-b_i s))";
    write_file_atomic(ctx.out_dir / "coefficients.csv", coefficients_csv(fit));
    // What was fitted to what (the CSV itself carries no comment line, DESIGN.md §5).
    ctx.summary["fitted"] = fmt::format("{} fitted to '{}' of {}{}", what, in.text("column"), file.string(),
                                        step > 0 ? ", per radian of the step" : "");
    if (c.params("output").flag("fit_curve")) {
      CsvWriter w(ctx.out_dir / "fit.csv", {"s", "data", "fit", "error"});
      for (std::size_t k = 0; k < s.size(); ++k) {
        const double f = fit.evaluate(s[k]);
        w.row({s[k], y[k], f, f - y[k]});
      }
    }
    ctx.summary["coefficients"] = coefficients_json(fit);
    ctx.summary["rms_error"] = fit.rms_error;
    ctx.summary["max_error"] = fit.max_error;
    ctx.summary["max_relative_error"] = ymax > 0 ? fit.max_error / ymax : 0.0;
    ctx.summary["samples"] = s.size();
    ctx.progress.message(fmt::format("rms error {:.3e}, max error {:.3e} ({:.3f} % of max |data|)", fit.rms_error,
                                     fit.max_error, ymax > 0 ? 100 * fit.max_error / ymax : 0.0));
  } catch (const ConfigError& e) {
    // Spec problems found only with the data (too few samples for the unknowns, ...).
    throw ConfigError(fmt::format("{}: model: {}", c.file, e.what()));
  }
  return RunStatus::Converged;
}

}  // namespace

nlohmann::json coefficients_json(const FitResult& f) {
  nlohmann::json j;
  j["form"] = to_string(f.form);
  j["terms"] = f.a.size();
  j["A"] = f.a;
  j["b"] = f.b;
  j["T"] = f.t_nc;
  j["nc_amplitude"] = f.nc_amplitude;
  j["steady_value"] = f.steady_value;
  j["steady_value_fitted"] = f.steady_fitted;
  if (f.has_initial_value) j["initial_value"] = f.initial_value;
  if (f.has_initial_slope) j["initial_slope"] = f.initial_slope;
  return j;
}

std::string coefficients_csv(const FitResult& f) {
  std::string head, row;
  for (std::size_t i = 0; i < f.a.size(); ++i) {
    head += fmt::format("{}A_{},b_{}", i ? "," : "", i + 1, i + 1);
    row += fmt::format("{}{:.10g},{:.10g}", i ? "," : "", f.a[i], f.b[i]);
  }
  head += ",T,nc_amplitude,steady_value";
  row += fmt::format(",{:.10g},{:.10g},{:.10g}", f.t_nc, f.nc_amplitude, f.steady_value);
  return head + "\n" + row + "\n";
}

CaseKind indicial_fit_case_kind() {
  CaseKind k;
  k.name = "indicial_fit";
  k.doc = "fit the exponential series of Eq. 4.1 (lift) or 4.2 (moment) to an indicial response by least squares "
          "with the exact initial value and slope as constraints (thesis Section 4.1.2, Tables 4.1-4.6)";
  k.blocks = {input_block(), model_block(), output_block()};
  k.run = run;
  return k;
}

}  // namespace rotorflow::indicial

namespace rotorflow {
void register_indicial_case_kinds(CaseKindTable& table) { table.add(indicial::indicial_fit_case_kind()); }
}  // namespace rotorflow
