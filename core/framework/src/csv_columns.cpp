// The column dictionary of the CSV outputs (DESIGN.md §5 → summary.json columns).
#include "rotorflow/core/csv_columns.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <regex>
#include <utility>

namespace rotorflow {
namespace fs = std::filesystem;

namespace {

using Dict = std::map<std::pair<std::string, std::string>, std::string>;

// (file, column) -> meaning; file "*" for a column that means the same in every file.
const Dict& dictionary() {
  static const Dict d = {
      // Meanings shared by several files.
      {{"*", "psi_deg"}, "blade azimuth psi (deg; psi = 0 blade aft, counter-clockwise seen from above)"},
      {{"*", "r_R"}, "radial station r/R (-)"},
      {{"*", "cl"}, "lift coefficient, normal to the free stream (-)"},
      {{"*", "cd"}, "drag coefficient, along the free stream (-)"},
      {{"*", "cm"}, "pitching-moment coefficient about the moment reference point (quarter chord), nose-up positive (-)"},
      {{"*", "iteration"}, "iteration number (-)"},
      {{"*", "Fx_N"}, "hub force x, fixed frame (x aft, y starboard, z up), all blades (N)"},
      {{"*", "Fy_N"}, "hub force y, fixed frame (x aft, y starboard, z up), all blades (N)"},
      {{"*", "Fz_N"}, "hub force z (thrust up), fixed frame (x aft, y starboard, z up), all blades (N)"},
      {{"*", "Mx_Nm"}, "hub moment about x, fixed frame (x aft, y starboard, z up), about the hub centre (N m)"},
      {{"*", "My_Nm"}, "hub moment about y, fixed frame (x aft, y starboard, z up), about the hub centre (N m)"},
      {{"*", "Mz_Nm"}, "hub moment about z (shaft), fixed frame, about the hub centre (N m)"},
      {{"*", "radial_N"}, "radial (centrifugal) force, force summation of the outboard part, blade frame (N)"},
      {{"*", "lag_shear_N"}, "lag (lead-positive) shear force, force summation, blade frame (N)"},
      {{"*", "flap_shear_N"}, "flap (up) shear force, force summation, blade frame (N)"},
      {{"*", "torsion_Nm"}, "torsion moment, nose up, force summation (N m)"},
      {{"*", "flap_moment_Nm"}, "flap bending moment (= EI w''), force summation (N m)"},
      {{"*", "lag_moment_Nm"}, "lag bending moment (= EI v''), force summation (N m)"},

      // Steady flow (history.csv of airfoil / wing runs; unsteady ones below by their `step` column).
      {{"history.csv", "residual"}, "RMS density residual R/V (non-dimensional: rho_inf = a_inf = 1, chord 1)"},
      {{"history.csv", "res_rho"}, "RMS residual R/V of the continuity equation (non-dimensional)"},
      {{"history.csv", "res_rhou"}, "RMS residual R/V of the x-momentum equation (non-dimensional)"},
      {{"history.csv", "res_rhov"}, "RMS residual R/V of the y-momentum equation (non-dimensional)"},
      {{"history.csv", "res_rhow"}, "RMS residual R/V of the z-momentum equation (non-dimensional; 0 in 2-D)"},
      {{"history.csv", "res_e"}, "RMS residual R/V of the energy equation (non-dimensional)"},
      {{"history.csv", "max_res_rho"}, "largest density residual |R/V| of any cell (non-dimensional)"},
      {{"history.csv", "max_block"}, "block of the cell with the largest density residual (0-based)"},
      {{"history.csv", "max_i"}, "i index of the cell with the largest density residual (0-based)"},
      {{"history.csv", "max_j"}, "j index of the cell with the largest density residual (0-based)"},
      {{"history.csv", "max_k"}, "k index of the cell with the largest density residual (0-based)"},
      {{"history.csv", "cfl"}, "CFL number of the iteration (-)"},
      // rotor_cfd (hover in the rotating frame).
      {{"history.csv", "residual_drop"}, "orders of magnitude the RMS density residual fell since iteration 1 (-)"},
      {{"history.csv", "ct"}, "rotor thrust coefficient T / (rho pi R^2 (Omega R)^2), all blades (-)"},
      {{"history.csv", "cq"}, "rotor torque coefficient Q / (rho pi R^2 (Omega R)^2 R), all blades (-)"},
      {{"history.csv", "converged"}, "1 when the step's subiterations met their tolerance, else 0 (rotor_cfd forward flight)"},
      {{"strips.csv", "r_lo_R"}, "inboard edge of the spanwise strip (a k row of wall faces), r/R (-)"},
      {{"strips.csv", "r_hi_R"}, "outboard edge of the spanwise strip, r/R (-)"},
      {{"strips.csv", "chord"}, "chord of the strip's section (reference chords, the chord at 0.75 R)"},
      {{"strips.csv", "M2cn"}, "M^2 Cn = N' / (0.5 rho a^2 c), normal force per unit span, section frame (-)"},
      {{"strips.csv", "M2cm"}, "M^2 Cm about the quarter chord, nose-up positive, section frame (-)"},
      {{"strips.csv", "M2cc"}, "M^2 Cc, chord force per unit span, positive aft, section frame (-)"},
      {{"wake_updates.csv", "update"}, "wake update number (-)"},
      {{"inflow.csv", "lambda"}, "wake-induced velocity at the strip's quarter chord, downward (Omega R units)"},
      {{"inflow.csv", "radial"}, "wake-induced velocity, radially outward (Omega R units)"},
      {{"inflow.csv", "inplane"}, "wake-induced velocity in the rotor plane along the blade's motion (Omega R units)"},
      {{"wake_updates.csv", "ct_circulation"},
       "Kutta-Joukowski C_T of the (relaxed) bound circulation handed to the wake model (-)"},
      {{"wake_updates.csv", "ct_change"}, "|dC_T| / C_T against the previous update (-)"},
      {{"history.csv", "step"}, "physical time step (-)"},
      {{"history.csv", "subiterations"}, "Newton subiterations taken in the step (-)"},
      {{"history.csv", "residual_first"},
       "dual time stepping: RMS density residual R*/V at the first subiteration (non-dimensional)"},
      {{"history.csv", "residual_last"},
       "dual time stepping: RMS density residual R*/V after the last subiteration (non-dimensional)"},
      {{"history.csv", "gcl_defect"}, "discrete geometric conservation law defect of the step (non-dimensional)"},
      {{"history.csv", "wall_seconds"}, "wall-clock time since the start of the run (s)"},

      {{"subiterations.csv", "step"}, "physical time step (-)"},
      {{"subiterations.csv", "subiteration"}, "Newton subiteration within the step (-)"},
      {{"subiterations.csv", "res_rho"}, "RMS residual R*/V of the continuity equation before the update (non-dimensional)"},
      {{"subiterations.csv", "res_rhou"}, "RMS residual R*/V of the x-momentum equation (non-dimensional)"},
      {{"subiterations.csv", "res_rhov"}, "RMS residual R*/V of the y-momentum equation (non-dimensional)"},
      {{"subiterations.csv", "res_e"}, "RMS residual R*/V of the energy equation (non-dimensional)"},
      {{"subiterations.csv", "max_res_rho"}, "largest density residual |R*/V| of any cell (non-dimensional)"},
      {{"subiterations.csv", "max_i"}, "i index of the cell with the largest density residual (0-based)"},
      {{"subiterations.csv", "max_j"}, "j index of the cell with the largest density residual (0-based)"},
      {{"subiterations.csv", "res_turb"}, "RMS residual of the turbulence equation (non-dimensional; 0 without one)"},

      {{"surface.csv", "x"}, "wall face centre x (chords)"},
      {{"surface.csv", "y"}, "wall face centre y (chords)"},
      {{"surface.csv", "z"}, "wall face centre z (chords; 0 in 2-D)"},
      {{"surface.csv", "cp"}, "pressure coefficient (p - p_inf) / (0.5 rho_inf V_inf^2) (-)"},
      {{"surface.csv", "cf"},
       "skin friction |tau_wall| / (0.5 rho_inf V_inf^2), signed by the shear's component along the free stream; "
       "0 for inviscid runs (-)"},

      {{"loads.csv", "s"}, "semichords travelled, 2 M t (from the step / the gust front at the leading edge / t = 0) (-)"},
      {{"loads.csv", "time"}, "physical time t a_inf / c (-)"},
      {{"loads.csv", "cl"}, "lift coefficient normal to the free stream of flow.alpha_deg, raw (not divided by the step) (-)"},
      {{"loads.csv", "cd"}, "drag coefficient along the free stream of flow.alpha_deg, raw (-)"},
      {{"loads.csv", "cm"}, "pitching-moment coefficient about (x_ref, y_ref), nose-up positive (-)"},
      {{"loads.csv", "cn"}, "normal-force coefficient, normal to the (pitched) chord (-)"},
      {{"loads.csv", "alpha_deg"}, "geometric angle of attack, flow.alpha_deg + pitch (deg)"},

      {{"sections.csv", "eta"}, "spanwise station 2y/b at the strip control points (-)"},
      {{"sections.csv", "y"}, "spanwise coordinate (mean geometric chords)"},
      {{"sections.csv", "chord"}, "local chord (mean geometric chords)"},
      {{"sections.csv", "gamma"}, "bound circulation Gamma / (V c_mean) (-)"},
      {{"sections.csv", "cl"}, "sectional lift coefficient (-)"},
      {{"sections.csv", "cl_over_CL"}, "sectional lift coefficient over the wing's CL (-)"},
      {{"sections.csv", "x_c"}, "chordwise station x/c (-)"},
      {{"sections.csv", "surface"}, "surface: upper / lower"},
      {{"sections.csv", "cp"}, "pressure coefficient (-)"},

      {{"fit.csv", "s"}, "semichords travelled (-)"},
      {{"fit.csv", "data"}, "indicial response read from the input (per radian when input.step_deg > 0)"},
      {{"fit.csv", "fit"}, "fitted exponential series at s (same unit as data)"},
      {{"fit.csv", "error"}, "fit - data (same unit as data)"},
      {{"coefficients.csv", "T"}, "time constant T of the non-circulatory term (semichords)"},
      {{"coefficients.csv", "nc_amplitude"}, "amplitude of the non-circulatory term (unit of the response)"},
      {{"coefficients.csv", "steady_value"}, "steady value the series tends to (unit of the response)"},

      // Rotor (comprehensive analysis).
      {{"trim.csv", "iteration"}, "coupling / trim iteration (-)"},
      {{"trim.csv", "theta0_deg"}, "collective pitch theta0 (deg)"},
      {{"trim.csv", "theta1c_deg"}, "lateral cyclic theta1c (deg)"},
      {{"trim.csv", "theta1s_deg"}, "longitudinal cyclic theta1s (deg)"},
      {{"trim.csv", "alpha_s_deg"}, "shaft tilt alpha_s, positive forward (deg)"},
      {{"trim.csv", "phi_s_deg"}, "shaft roll phi_s (deg)"},
      {{"trim.csv", "trim_residual"}, "trim residual, Eq. 3.7 (-)"},
      {{"trim.csv", "response_residual"}, "blade response residual, Eq. 3.6 (-)"},
      {{"trim.csv", "inflow_residual"}, "inflow residual: momentum target minus the state after the inflow iteration (-)"},
      {{"trim.csv", "jacobian"}, "1 when the trim Jacobian was formed in this iteration, else 0"},
      {{"response.csv", "tip_flap_m"}, "blade tip flap displacement w, up (m)"},
      {{"response.csv", "tip_lag_m"}, "blade tip lag displacement v, lead (m)"},
      {{"response.csv", "tip_torsion_deg"}, "blade tip elastic torsion, nose up (deg)"},
      {{"response.csv", "r_m"}, "radial station (m)"},
      {{"response.csv", "u_m"}, "axial (radial) displacement u (m)"},
      {{"response.csv", "v_m"}, "lag displacement v, lead positive (m)"},
      {{"response.csv", "w_m"}, "flap displacement w, up (m)"},
      {{"response.csv", "phi_rad"}, "elastic torsion phi, nose up (rad)"},
      {{"response.csv", "dv_dr"}, "lag slope dv/dr (-)"},
      {{"response.csv", "dw_dr"}, "flap slope dw/dr (-)"},
      {{"airloads.csv", "M2cn"}, "M^2 Cn = N' / (0.5 rho a^2 c), normal force per unit span, section frame (-)"},
      {{"airloads.csv", "M2cm"},
       "M^2 Cm = M' / (0.5 rho a^2 c^2), pitching moment about the quarter chord, nose-up positive (-)"},
      {{"airloads.csv", "M2cc"}, "M^2 Cc, chord force per unit span, positive aft, section frame (-)"},
      {{"airloads.csv", "alpha_eff_deg"}, "effective angle of attack of the section (deg)"},
      {{"airloads.csv", "inflow"}, "total inflow ratio lambda (Omega R units)"},
      {{"airloads.csv", "gamma"}, "bound circulation (Omega R^2 units)"},
      {{"sectional_loads.csv", "r_m"}, "radial station (m)"},
      {{"sectional_loads.csv", "flap_moment_curvature_Nm"}, "flap bending moment by the curvature method, EI w'' (N m)"},
      {{"sectional_loads.csv", "lag_moment_curvature_Nm"}, "lag bending moment by the curvature method, EI v'' (N m)"},
      {{"sectional_loads.csv", "torsion_curvature_Nm"}, "torsion moment by the curvature method, GJ phi' (N m)"},
      {{"hub_harmonics.csv", "harmonic"}, "harmonic n per rev: f = a0 + sum(a_n cos n psi + b_n sin n psi) (-)"},

      // Structure.
      {{"mode_shapes.csv", "mode"}, "mode number (1-based)"},
      {{"mode_shapes.csv", "label"}, "mode label (e.g. flap 1, lag 1, torsion 1)"},
      {{"mode_shapes.csv", "r_m"}, "radial station (m)"},
      {{"mode_shapes.csv", "u"}, "axial displacement of the mass-normalised mode (phi^T M phi = 1, SI units)"},
      {{"mode_shapes.csv", "v"}, "lag displacement of the mass-normalised mode (SI units)"},
      {{"mode_shapes.csv", "w"}, "flap displacement of the mass-normalised mode (SI units)"},
      {{"mode_shapes.csv", "phi"}, "torsion of the mass-normalised mode (rad, SI normalisation)"},
      {{"mode_shapes.csv", "dv_dr"}, "lag slope of the mode (SI units)"},
      {{"mode_shapes.csv", "dw_dr"}, "flap slope of the mode (SI units)"},
      {{"fan_plot.csv", "omega_ratio"}, "rotor speed over the nominal rotor speed (-)"},
      {{"fan_plot.csv", "omega_rad_s"}, "rotor speed Omega (rad/s)"},
      {{"fan_plot.csv", "mode"}, "mode number at this rotor speed (1-based)"},
      {{"fan_plot.csv", "label"}, "mode label"},
      {{"fan_plot.csv", "frequency_hz"}, "natural frequency (Hz)"},
      {{"fan_plot.csv", "frequency_per_rev_nominal"}, "natural frequency over the nominal rotor speed (per rev)"},

      // Wake induction and rotor wake.
      {{"velocities.csv", "x"}, "target point x (case units)"},
      {{"velocities.csv", "y"}, "target point y (case units)"},
      {{"velocities.csv", "z"}, "target point z (case units)"},
      {{"velocities.csv", "u"}, "induced velocity x (case units)"},
      {{"velocities.csv", "v"}, "induced velocity y (case units)"},
      {{"velocities.csv", "w"}, "induced velocity z (case units)"},
      {{"wake.csv", "blade"}, "blade (0-based; blade 0 at psi = 0, i.e. at x = -R)"},
      {{"wake.csv", "filament"}, "filament (0 tip vortex, 1 root vortex)"},
      {{"wake.csv", "age_deg"}, "wake age (deg)"},
      {{"wake.csv", "x"}, "x, hub frame: forward along the flight path (m)"},
      {{"wake.csv", "y"}, "y, hub frame: to the advancing side (m)"},
      {{"wake.csv", "z"}, "z, hub frame: up (m)"},
      {{"wake.csv", "gamma"}, "filament circulation (m^2/s)"},
      {{"wake.csv", "core_radius"}, "vortex core radius (m)"},
      {{"tip_vortex.csv", "age_deg"}, "wake age (deg)"},
      {{"tip_vortex.csv", "r_R"}, "tip vortex radius / R (-)"},
      {{"tip_vortex.csv", "z_R_below"}, "tip vortex depth below the release point / R, positive down (-)"},
      {{"wake_history.csv", "coupling_iteration"}, "coupling iteration of the wake solve (-)"},
      {{"wake_history.csv", "iteration"}, "wake (PIPC) iteration within the solve (-)"},
      {{"wake_history.csv", "rms_change_R"}, "RMS change of the free nodes between PIPC iterations / R (-)"},
      {{"coupling.csv", "iteration"}, "coupling iteration (-)"},
      {{"coupling.csv", "ct"}, "thrust coefficient C_T (-)"},
      {{"coupling.csv", "wake_iterations"}, "wake iterations of this coupling iteration (-)"},
      {{"coupling.csv", "wake_rms_change_R"}, "last RMS change of the wake nodes / R (-)"},
      {{"coupling.csv", "wake_converged"}, "1 when the wake solve converged, else 0"},
      {{"tip_vortex_vs_data.csv", "quantity"}, "0: r/R, 1: z/R below the rotor"},
      {{"tip_vortex_vs_data.csv", "age_deg"}, "wake age (deg)"},
      {{"tip_vortex_vs_data.csv", "measured"}, "measured value (-)"},
      {{"tip_vortex_vs_data.csv", "computed"}, "computed value (-)"},
      {{"tip_vortex_vs_data.csv", "error"}, "computed - measured (-)"},

      // Airfoil tables.
      {{"table.csv", "mach"}, "free-stream Mach number (-)"},
      {{"table.csv", "alpha_deg"}, "angle of attack (deg)"},
      {{"table.csv", "cl"}, "lift coefficient (-)"},
      {{"table.csv", "cd"}, "drag coefficient (-)"},
      {{"table.csv", "cm"}, "pitching-moment coefficient about the quarter chord, nose-up (-)"},
      {{"table.csv", "status"},
       "converged | max_iterations (last steady iterate) | averaged (time-accurate rerun, thesis 3.1.2) | diverged | failed"},
      {{"table.csv", "iterations"}, "steady iterations (-)"},
      {{"table.csv", "residual_drop"}, "orders of magnitude the residual fell (-)"},
      {{"table.csv", "steady_check"},
       "verdict on a max_iterations steady history: settled, residual_falling, cl_shrinking, oscillating, drifting; - when "
       "not checked"},
      {{"table.csv", "rerun"}, "time-accurate rerun: - none, averaged, refused / diverged / failed (steady iterate kept)"},
      {{"table.csv", "averaged"}, "1 when the coefficients are time averages, else 0"},
      {{"table.csv", "unsteady_steps"}, "time steps of the rerun (-)"},
      {{"table.csv", "dt"}, "time step of the rerun (c / a_inf)"},
      {{"table.csv", "average_t_start"}, "start of the averaging interval (c / a_inf)"},
      {{"table.csv", "average_time"}, "length of the averaging interval (c / a_inf)"},
      {{"table.csv", "average_chords"}, "chords travelled in the averaging interval, M * average_time (-)"},
      {{"table.csv", "average_periods"}, "whole CL periods in the interval (0: plain window)"},
      {{"table.csv", "cl_std"}, "standard deviation of CL over the averaging interval (-)"},
      {{"table.csv", "wall_seconds"}, "wall-clock time of the point (s)"},
      {{"table.csv", "folder"}, "folder of the point under points/"},
  };
  return d;
}

bool has(const std::vector<std::string>& header, const std::string& c) {
  return std::find(header.begin(), header.end(), c) != header.end();
}

}  // namespace

std::string describe_csv_column(const std::string& file, const std::string& column,
                                const std::vector<std::string>& header) {
  // Names that depend on the header of the file.
  if (file == "history.csv" && column == "time")
    return has(header, "step") ? "physical time t a_inf / c (-)" : "wall-clock time since the start of the run (s)";
  if ((file == "history.csv" || file == "subiterations.csv") && (column == "cl" || column == "cd" || column == "cm"))
    return dictionary().at({"*", column});
  static const std::regex residual_f("F([0-9]+)"), harmonic("(.+)_(cos|sin|amplitude)"), coef("(A|b)_([0-9]+)");
  std::smatch m;
  if (file == "trim.csv" && std::regex_match(column, m, residual_f))
    return "trim residual F_" + m[1].str() +
           " (non-dimensional: wind tunnel (C_T - C_T*)/sigma, beta1c, beta1s (rad) or hub moments / "
           "(rho pi R^3 (Omega R)^2 sigma); propulsive forces / W, moments / (W R))";
  if (file == "hub_harmonics.csv" && std::regex_match(column, m, harmonic)) {
    const std::string base = describe_csv_column("hub_loads.csv", m[1].str(), header);
    const std::string part = m[2] == "cos" ? "a_n (cosine)" : m[2] == "sin" ? "b_n (sine)" : "amplitude sqrt(a_n^2 + b_n^2)";
    return part + " of " + (base.empty() ? m[1].str() : base);
  }
  if (file == "coefficients.csv" && std::regex_match(column, m, coef))
    return m[1] == "A" ? "amplitude A_" + m[2].str() + " of the exponential series (Eq. 4.1 / 4.2)"
                       : "exponent b_" + m[2].str() + " of the exponential series (per semichord)";
  const Dict& d = dictionary();
  if (auto it = d.find({file, column}); it != d.end()) return it->second;
  if (auto it = d.find({"*", column}); it != d.end()) return it->second;
  return "";
}

std::vector<std::string> read_csv_header(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::vector<std::string> cells;
  if (!in || !std::getline(in, line)) return cells;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::size_t start = 0;
  while (start <= line.size()) {
    const std::size_t end = std::min(line.find(',', start), line.size());
    cells.push_back(line.substr(start, end - start));
    start = end + 1;
  }
  return cells;
}

nlohmann::json csv_columns(const fs::path& dir) {
  nlohmann::json out = nlohmann::json::object();
  std::error_code ec;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".csv") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    const std::string name = f.filename().string();
    const auto header = read_csv_header(f);
    nlohmann::json cols = nlohmann::json::object();
    for (const auto& c : header) {
      const std::string d = describe_csv_column(name, c, header);
      cols[c] = d.empty() ? "(undocumented)" : d;
    }
    out[name] = std::move(cols);
  }
  return out;
}

void add_csv_columns(nlohmann::json& summary, const fs::path& dir) {
  nlohmann::json cols = csv_columns(dir);
  if (summary.contains("columns") && summary["columns"].is_object())
    for (const auto& [file, entry] : summary["columns"].items()) cols[file] = entry;
  summary["columns"] = std::move(cols);
}

}  // namespace rotorflow
