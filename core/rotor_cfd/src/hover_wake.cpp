#include "rotorflow/rotor_cfd/hover_wake.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "rotorflow/sdk/errors.hpp"

namespace rotorflow::rotor_cfd {

HoverWakeInflow::HoverWakeInflow(std::shared_ptr<WakeModel> model, std::shared_ptr<WakeInducer> inducer,
                                 RotorWakeInput base, double radius, double tip_mach, HoverWakeSettings settings)
    : model_(std::move(model)),
      inducer_(std::move(inducer)),
      input_(std::move(base)),
      radius_(radius),
      tip_mach_(tip_mach),
      settings_(settings) {
  if (!model_ || !inducer_) throw ConfigError("hover wake inflow: a wake model and an inducer are needed");
  if (!(radius_ > 0.0) || !(tip_mach_ > 0.0)) throw ConfigError("hover wake inflow: radius and tip Mach must be > 0");
}

BladeCirculation HoverWakeInflow::circulation(const std::vector<StripLoad>& strips) const {
  BladeCirculation c;
  c.n_psi = 1;  // hover: the same at every azimuth
  const double omega = tip_mach_ / radius_;
  for (const StripLoad& s : strips) {
    if (s.r_hi > radius_ * (1.0 + 1e-9)) continue;  // the tip cap and beyond
    const double r = s.r();
    // Kutta-Joukowski on the rotational speed: thrust per span = rho (Omega r) Gamma.
    const double gamma = s.force[1] / (omega * r);
    c.r.push_back(r / radius_);
    c.dr.push_back((s.r_hi - s.r_lo) / radius_);
    c.gamma.push_back(gamma / (tip_mach_ * radius_));  // by Omega R^2 = tip_mach R (a_inf = 1)
  }
  if (c.r.empty()) throw GridError("hover wake inflow: no spanwise strip inside the blade radius");
  return c;
}

double HoverWakeInflow::update(const std::vector<StripLoad>& strips) {
  BladeCirculation c = circulation(strips);
  const BladeCirculation& old = input_.circulation;
  if (has_wake_ && old.gamma.size() == c.gamma.size())
    for (std::size_t i = 0; i < c.gamma.size(); ++i)
      c.gamma[i] = old.gamma[i] + settings_.relaxation * (c.gamma[i] - old.gamma[i]);
  input_.circulation = c;
  wake_ = model_->solve(input_, *inducer_, has_wake_ ? &wake_.geometry : nullptr);
  has_wake_ = true;
  ++updates_;
  return c.hover_thrust_coefficient(input_.blades);
}

motion::FieldVelocity HoverWakeInflow::field() const {
  if (!has_wake_) throw ConfigError("hover wake inflow: no wake yet (update first)");
  const double skip = settings_.skip_age_deg * std::numbers::pi / 180.0;
  return [this, skip](motion::FieldVelocitySamples& f) {
    std::vector<double> xh(f.n), yh(f.n), zh(f.n), u(f.n), v(f.n), w(f.n);
    const double inv = 1.0 / radius_;
    for (std::size_t n = 0; n < f.n; ++n) {
      xh[n] = f.z[n] * inv;
      yh[n] = -f.x[n] * inv;
      zh[n] = f.y[n] * inv;
    }
    TargetPoints t{f.n, xh.data(), yh.data(), zh.data()};
    InducedVelocity out{u.data(), v.data(), w.data(), nullptr};
    induce_wake(wake_.geometry, 0, t, out, *inducer_, 0, skip);
    for (std::size_t n = 0; n < f.n; ++n) {
      f.u[n] = -v[n] * tip_mach_;
      f.v[n] = w[n] * tip_mach_;
      f.w[n] = u[n] * tip_mach_;
    }
  };
}

}  // namespace rotorflow::rotor_cfd
