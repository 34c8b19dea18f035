#pragma once
// The `indicial_fit` case kind: fits Eq. 4.1 / 4.2 (exponential_fit.hpp) to a
// response column of a CSV file and writes the coefficients in the shape of
// thesis Tables 4.1-4.6.
//
//   case   { name fit_m05; kind indicial_fit }
//   input  { file loads.csv; column cn; time_column s; step_deg 1 }
//   model  { form lift; mach 0.5; terms 5 }    ; initial_value/initial_slope default to Eqs. D.1/D.2
//   output { fit_curve true }
//
// Outputs (out dir): coefficients.csv (A_1,b_1,...,A_N,b_N,T,nc_amplitude,
// steady_value), fit.csv (s,data,fit,error) and summary.json keys
// coefficients {form, terms, A, b, T, nc_amplitude, steady_value,
// steady_value_fitted, initial_value, initial_slope}, rms_error, max_error,
// max_relative_error (max error / max |data|), samples.
#include <nlohmann/json.hpp>

#include "rotorflow/core/case_kind.hpp"
#include "rotorflow/indicial/exponential_fit.hpp"

namespace rotorflow {
void register_indicial_case_kinds(CaseKindTable& table);
}  // namespace rotorflow

namespace rotorflow::indicial {

CaseKind indicial_fit_case_kind();
// The coefficients of a fit as summary.json writes them.
nlohmann::json coefficients_json(const FitResult& fit);
// "A_1,b_1,...,A_N,b_N,T,nc_amplitude,steady_value" header and row (what was fitted: summary.json → fitted).
std::string coefficients_csv(const FitResult& fit);

}  // namespace rotorflow::indicial
