#include "measure/pair_correlation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "base/error.hpp"

namespace cdrheo::measure {

PairCorrelation::PairCorrelation(double d_max, double bin) : d_max_(d_max), h_(bin) {
  if (!(d_max > 0) || !std::isfinite(d_max)) throw Error("pair correlation: d_max must be positive and finite");
  if (!(bin > 0) || !(bin <= d_max)) throw Error("pair correlation: the bin width must lie in (0, d_max]");
  const double nb = d_max / bin;
  const double rounded = std::round(nb);
  if (std::abs(nb - rounded) > 1e-9 * rounded || rounded > 1e8) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "pair correlation: d_max = %g is not a whole number of bins of width %g", d_max, bin);
    throw Error(buf);
  }
  counts_.assign(static_cast<std::size_t>(rounded), 0.0);
  expected_.assign(counts_.size(), 0.0);
}

void PairCorrelation::add(const Grains& g, const LeesEdwardsCell& cell) {
  const std::size_t n = g.size();
  if (n < 2) throw Error("pair correlation: a configuration needs at least two grains");
  if (g.x.size() != n || g.y.size() != n) throw Error("pair correlation: positions and radii differ in length");
  double r_max = 0, sum_r = 0, sum_r2 = 0;
  for (double r : g.r) {
    r_max = std::max(r_max, r);
    sum_r += r;
    sum_r2 += r * r;
  }
  if (!(2.0 * r_max * d_max_ < cell.L() / 2)) {
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "pair correlation: d_max * 2 r_max = %g * %g = %g must be below L/2 = %g for minimum-image pairs to be "
                  "unique; use a larger cell (more grains) or a smaller d_max",
                  d_max_, 2 * r_max, 2 * r_max * d_max_, cell.L() / 2);
    throw Error(buf);
  }

  const double inv_h = 1.0 / h_;
  const std::size_t nb = counts_.size();
  const double* x = g.x.data();
  const double* y = g.y.data();
  const double* r = g.r.data();
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double xi = x[i], yi = y[i], ri = r[i];
    for (std::size_t j = i + 1; j < n; ++j) {
      const Separation s = cell.separation(xi, yi, x[j], y[j]);
      const double sum = ri + r[j];
      const double lim = d_max_ * sum;
      const double d2 = s.dx * s.dx + s.dy * s.dy;
      if (d2 >= lim * lim) continue;
      const auto k = static_cast<std::size_t>(std::sqrt(d2) / sum * inv_h);
      if (k < nb) counts_[k] += 1.0;
    }
  }

  // Ideal gas: pair (i, j) lands in bin k with probability
  // pi (R_i + R_j)^2 ((k+1)^2 - k^2) h^2 / A.
  const double nd = static_cast<double>(n);
  const double S = (nd - 2.0) * sum_r2 + sum_r * sum_r;  // sum_{i<j} (R_i + R_j)^2
  const double pref = std::numbers::pi * S * h_ * h_ / cell.area();
  for (std::size_t k = 0; k < nb; ++k) expected_[k] += pref * (2.0 * static_cast<double>(k) + 1.0);
  ++configs_;
}

std::vector<double> PairCorrelation::d() const {
  std::vector<double> c(counts_.size());
  for (std::size_t k = 0; k < c.size(); ++k) c[k] = (static_cast<double>(k) + 0.5) * h_;
  return c;
}

std::vector<double> PairCorrelation::g() const {
  std::vector<double> v(counts_.size(), std::numeric_limits<double>::quiet_NaN());
  if (configs_ == 0) return v;
  for (std::size_t k = 0; k < v.size(); ++k) v[k] = counts_[k] / expected_[k];
  return v;
}

std::vector<double> PairCorrelation::g_error() const {
  std::vector<double> v(counts_.size(), std::numeric_limits<double>::quiet_NaN());
  if (configs_ == 0) return v;
  for (std::size_t k = 0; k < v.size(); ++k) v[k] = std::sqrt(std::max(counts_[k], 1.0)) / expected_[k];
  return v;
}

PairCorrelationFeatures pair_correlation_features(const PairCorrelation& pc, double contact_lo, double contact_hi,
                                                  double beyond) {
  if (pc.configurations() == 0) throw Error("pair correlation: no configuration was added");
  const auto d = pc.d(), g = pc.g(), e = pc.g_error();
  PairCorrelationFeatures f;
  bool peak = false;
  for (std::size_t k = 0; k < d.size(); ++k) {
    if (d[k] >= contact_lo && d[k] <= contact_hi && (!peak || g[k] > f.contact_peak)) {
      peak = true;
      f.contact_peak = g[k];
      f.contact_peak_d = d[k];
      f.contact_peak_err = e[k];
      f.contact_peak_count = pc.counts()[k];
    }
    if (d[k] > beyond) {
      ++f.bins_beyond;
      const double dev = std::abs(g[k] - 1.0);
      if (f.bins_beyond == 1 || dev > f.max_dev_beyond) {
        f.max_dev_beyond = dev;
        f.max_dev_beyond_d = d[k];
      }
      f.max_err_beyond = std::max(f.max_err_beyond, e[k]);
    }
  }
  if (!peak) throw Error("pair correlation: no bin centre in the contact window");
  if (f.bins_beyond == 0) throw Error("pair correlation: no bin beyond the requested distance (raise d_max)");
  return f;
}

}  // namespace cdrheo::measure
