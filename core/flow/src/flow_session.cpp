#include "rotorflow/flow/flow_session.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "rotorflow/sdk/errors.hpp"

namespace rotorflow::flow {

FlowSession::FlowSession(grid::Grid grid, const FlowConditions& conditions, FlowModels models,
                         SessionOptions options)
    : grid_(std::move(grid)) {
  solver_ = std::make_unique<FlowSolver>(grid_, conditions, std::move(models.flux), options.threads);
  solver_->set_implicit_scheme(options.implicit);
  solver_->set_line_refresh(options.line_refresh);
  if (conditions.viscous.active()) solver_->set_turbulence_model(std::move(models.turbulence));
  else if (models.turbulence)
    throw ConfigError("turbulence model: needs a viscous run (flow.reynolds)");
}

SteadyDriver& FlowSession::steady_driver() {
  if (!steady_) steady_ = std::make_unique<SteadyDriver>(*solver_, SteadySettings{});
  return *steady_;
}

void FlowSession::set_steady_settings(const SteadySettings& settings) {
  steady_ = std::make_unique<SteadyDriver>(*solver_, settings);
}

SteadyResult FlowSession::run_steady(const std::function<void(const IterationRecord&)>& on_iteration) {
  return steady_driver().run(on_iteration);
}

int FlowSession::iteration() const { return steady_ ? steady_->iteration() : 0; }

void FlowSession::set_motion(motion::GridMotion motion) {
  if (motion.reference().blocks.size() != grid_.blocks.size())
    throw GridError(fmt::format("set_motion: the motion's grid has {} blocks, the session's {}",
                                motion.reference().blocks.size(), grid_.blocks.size()));
  // Assigned in place: a running UnsteadyDriver keeps referring to motion_.
  if (motion_) *motion_ = std::move(motion);
  else motion_.emplace(std::move(motion));
}

void FlowSession::set_deformation(motion::Deformation deformation) {
  if (!motion_) motion_.emplace(grid_);
  motion_->set_deformation(std::move(deformation));
}

void FlowSession::set_field_velocity(motion::FieldVelocity field) {
  // The running driver holds its own copy: a later field would be silently unused.
  if (unsteady_) throw ConfigError("set_field_velocity: call before start_unsteady");
  field_ = std::move(field);
}

void FlowSession::start_unsteady(const UnsteadySettings& settings) {
  if (!motion_) motion_.emplace(grid_);  // a fixed grid
  unsteady_ = std::make_unique<UnsteadyDriver>(*solver_, *motion_, settings, field_);
  steps_converged_ = steps_taken_ = 0;
}

StepRecord FlowSession::advance() {
  if (!unsteady_) throw ConfigError("advance: call start_unsteady first");
  return advance(unsteady_->settings().dt);
}

StepRecord FlowSession::advance(double dt) {
  if (!unsteady_) throw ConfigError("advance: call start_unsteady first");
  StepRecord rec = unsteady_->advance(dt);
  ++steps_taken_;
  if (rec.converged) ++steps_converged_;
  return rec;
}

int FlowSession::step() const { return unsteady_ ? unsteady_->step() : 0; }

double FlowSession::time() const { return unsteady_ ? unsteady_->time() : 0.0; }

FlowState FlowSession::state() const {
  if (unsteady_) return {true, unsteady_->state_bytes()};
  if (steady_) return {false, steady_->state_bytes()};
  return {false, solver_->checkpoint_bytes({0.0, 0.0, 0.0})};  // a steady record at iteration 0
}

void FlowSession::restore(const FlowState& s) {
  if (s.unsteady) {
    if (!unsteady_) throw ConfigError("restore: a time-accurate state needs start_unsteady first");
    unsteady_->restore_state(s.bytes, "flow state");
  } else {
    steady_driver().restore_state(s.bytes, "flow state");
  }
}

void FlowSession::save_checkpoint(const std::filesystem::path& path) const {
  if (unsteady_) return unsteady_->save_checkpoint(path);
  if (steady_) return steady_->save_checkpoint(path);
  solver_->save_checkpoint(path, {0.0, 0.0, 0.0});
}

void FlowSession::restart(const std::filesystem::path& path) {
  if (unsteady_) return unsteady_->restart_from(path);
  steady_driver().restart_from(path);
}

namespace {
double dot(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
}  // namespace

std::vector<SectionLoads> FlowSession::sectional_loads(const SectionalLoadSpec& spec) const {
  const std::vector<double>& st = spec.stations;
  if (st.empty()) throw ConfigError("sectional loads: no stations");
  for (std::size_t n = 1; n < st.size(); ++n)
    if (!(st[n] > st[n - 1])) throw ConfigError("sectional loads: stations must increase");
  const double len = std::sqrt(dot(spec.span_axis, spec.span_axis));
  if (!(len > 0.0)) throw ConfigError("sectional loads: span axis of zero length");
  const std::array<double, 3> e = {spec.span_axis[0] / len, spec.span_axis[1] / len, spec.span_axis[2] / len};
  const FlowConditions& fc = solver_->flow();
  std::vector<SectionLoads> out(st.size());
  // The outer strips end where the body does: the extreme wall nodes along the axis.
  double r_min = std::numeric_limits<double>::max(), r_max = -r_min;
  for_each_wall_node(grid(), [&](const grid::Block& b, std::size_t id) {
    const double r = b.x[id] * e[0] + b.y[id] * e[1] + b.z[id] * e[2];
    r_min = std::min(r_min, r);
    r_max = std::max(r_max, r);
  });
  for (std::size_t n = 0; n < st.size(); ++n) {
    out[n].r = st[n];
    out[n].r_lo = n == 0 ? r_min : 0.5 * (st[n - 1] + st[n]);
    out[n].r_hi = n + 1 == st.size() ? r_max : 0.5 * (st[n] + st[n + 1]);
  }
  const auto reference = [&](double r) {
    if (spec.reference) return spec.reference(r);
    return std::array<double, 3>{fc.x_ref + r * e[0], fc.y_ref + r * e[1], r * e[2]};
  };
  for (const WallFaceLoad& f : solver_->wall_loads()) {
    const double r = f.x * e[0] + f.y * e[1] + f.z * e[2];
    const std::size_t n = std::min<std::size_t>(
        st.size() - 1, static_cast<std::size_t>(std::lower_bound(st.begin(), st.end(), r) - st.begin()));
    // Nearest station: lower_bound gives the first station >= r.
    const std::size_t m = n > 0 && (n == st.size() || r - st[n - 1] < st[n] - r) ? n - 1 : n;
    SectionLoads& s = out[m];
    ++s.faces;
    s.force[0] += f.fx;
    s.force[1] += f.fy;
    s.force[2] += f.fz;
    // Moment about span_axis through the reference point: e . ((x - x_ref) x F).
    const auto x0 = reference(st[m]);
    const double dx = f.x - x0[0], dy = f.y - x0[1], dz = f.z - x0[2];
    const double mx = dy * f.fz - dz * f.fy, my = dz * f.fx - dx * f.fz, mz = dx * f.fy - dy * f.fx;
    s.moment += mx * e[0] + my * e[1] + mz * e[2];
  }
  for (SectionLoads& s : out) {
    const double width = s.faces > 0 ? s.r_hi - s.r_lo : 0.0;
    if (!(width > 0.0)) {
      s = SectionLoads{s.r, s.r_lo, s.r_hi, s.faces};
      continue;
    }
    for (double& v : s.force) v /= width;
    s.moment /= width;
    s.normal = dot(s.force, spec.normal_axis);
    s.chordwise = dot(s.force, spec.chord_axis);
    const double c = spec.chord ? spec.chord(s.r) : fc.chord;
    const double q = spec.dynamic_pressure ? spec.dynamic_pressure(s.r) : 0.5 * fc.coefficient_mach() * fc.coefficient_mach();
    s.cn = s.normal / (q * c);
    s.cc = s.chordwise / (q * c);
    s.cm = s.moment / (q * c * c);
  }
  return out;
}

}  // namespace rotorflow::flow
