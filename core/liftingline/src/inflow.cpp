// Inflow models: uniform momentum (hover, Glauert), Drees, external table.
#include "rotorflow/liftingline/inflow.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/sdk/input_file.hpp"

namespace rotorflow::liftingline {

double uniform_momentum_inflow(double ct, double mu, double alpha_s) {
  const double lc = mu * std::tan(alpha_s);
  if (mu == 0 && lc == 0) return std::sqrt(std::max(ct, 0.0) / 2);
  // Newton on f(li) = li - ct / (2 sqrt(mu^2 + (lc + li)^2)).
  double li = std::sqrt(std::max(std::abs(ct), 1e-12) / 2);
  for (int it = 0; it < 50; ++it) {
    const double l = lc + li, root = std::sqrt(mu * mu + l * l);
    const double f = li - ct / (2 * root);
    const double df = 1 + ct * l / (2 * root * root * root);
    const double step = f / df;
    li -= step;
    if (std::abs(step) < 1e-14) break;
  }
  return li;
}

double DreesInflow::at(double r, double psi) const {
  return lambda0 * (1 + kx * r * std::cos(psi) + ky * r * std::sin(psi));
}

DreesInflow drees_inflow(double lambda0, double mu, double lambda_total) {
  DreesInflow d;
  d.lambda0 = lambda0;
  d.ky = -2 * mu;
  const double chi = std::atan2(mu, lambda_total);
  // kx -> 0 as chi -> 0 (hover): numerator and denominator both vanish.
  d.kx = std::abs(std::sin(chi)) < 1e-9 ? 0.0 : 4.0 / 3.0 * (1 - std::cos(chi) - 1.8 * mu * mu) / std::sin(chi);
  return d;
}

ExternalInflow::ExternalInflow(std::vector<double> r, std::vector<double> psi, std::vector<double> v)
    : r_(std::move(r)), psi_(std::move(psi)), values_(std::move(v)) {
  if (r_.size() < 2 || psi_.empty() || values_.size() != r_.size() * psi_.size())
    throw ConfigError(fmt::format("external inflow: need >= 2 radii and >= 1 azimuth with a full grid; got {} x {} "
                                  "and {} values", r_.size(), psi_.size(), values_.size()));
}

ExternalInflow ExternalInflow::read_csv(const std::filesystem::path& file) {
  // Not a regular file (a FIFO, a directory, /dev/zero): refused before opening.
  require_regular_file(file, "external inflow table");
  std::ifstream in(file);
  if (!in) throw IoError(fmt::format("{}: cannot open external inflow table", file.string()));
  std::map<std::pair<double, double>, double> grid;
  std::string line;
  int n = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      if (line != "r_R,psi_deg,lambda_i")
        throw IoError(fmt::format("{}:{}: expected the header 'r_R,psi_deg,lambda_i', found '{}'", file.string(), n, line));
      header = true;
      continue;
    }
    std::stringstream ss(line);
    double v[3];
    char comma;
    if (!(ss >> v[0] >> comma >> v[1] >> comma >> v[2]))
      throw IoError(fmt::format("{}:{}: expected three numbers r_R,psi_deg,lambda_i, found '{}'", file.string(), n, line));
    grid[{v[0], std::fmod(std::fmod(v[1], 360.0) + 360.0, 360.0)}] = v[2];
  }
  std::vector<double> rs, ps;
  for (const auto& [k, val] : grid) {
    if (std::find(rs.begin(), rs.end(), k.first) == rs.end()) rs.push_back(k.first);
    if (std::find(ps.begin(), ps.end(), k.second) == ps.end()) ps.push_back(k.second);
  }
  std::sort(rs.begin(), rs.end());
  std::sort(ps.begin(), ps.end());
  std::vector<double> vals;
  for (double r : rs)
    for (double p : ps) {
      auto it = grid.find({r, p});
      if (it == grid.end())
        throw IoError(fmt::format("{}: incomplete grid: no value at r_R = {}, psi_deg = {}", file.string(), r, p));
      vals.push_back(it->second);
    }
  return ExternalInflow(rs, ps, vals);
}

double ExternalInflow::at(double r, double psi) const {
  const double pd = std::fmod(std::fmod(psi * 180 / std::numbers::pi, 360.0) + 360.0, 360.0);
  // Radius: clamp to the table, bilinear inside.
  const double rc = std::clamp(r, r_.front(), r_.back());
  std::size_t i = std::min<std::size_t>(std::upper_bound(r_.begin(), r_.end(), rc) - r_.begin(), r_.size() - 1) - 1;
  const double wr = (rc - r_[i]) / (r_[i + 1] - r_[i]);
  // Azimuth: periodic.
  const std::size_t np = psi_.size();
  std::size_t j = 0;
  double wp = 0;
  if (np > 1) {
    auto it = std::upper_bound(psi_.begin(), psi_.end(), pd);
    const std::size_t hi = (it == psi_.end() ? 0 : it - psi_.begin());
    j = (hi + np - 1) % np;
    double span = psi_[hi] - psi_[j];
    if (span <= 0) span += 360;
    double off = pd - psi_[j];
    if (off < 0) off += 360;
    wp = off / span;
    const auto val = [&](std::size_t a, std::size_t b) { return values_[a * np + b]; };
    const double lo = (1 - wp) * val(i, j) + wp * val(i, hi);
    const double up = (1 - wp) * val(i + 1, j) + wp * val(i + 1, hi);
    return (1 - wr) * lo + wr * up;
  }
  return (1 - wr) * values_[i] + wr * values_[i + 1];
}

}  // namespace rotorflow::liftingline
