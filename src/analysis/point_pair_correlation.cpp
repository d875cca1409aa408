#include "analysis/point_pair_correlation.hpp"

#include <algorithm>
#include <cmath>

namespace cdrheo::app {

namespace {

// Sums groups of `factor` bins: counts and ideal-gas expectations add.
measure::PairCorrelationFeatures coarse_beyond(const measure::PairCorrelation& pc, std::size_t factor, double beyond,
                                               std::vector<double>& d, std::vector<double>& g) {
  d.clear();
  g.clear();
  measure::PairCorrelationFeatures f;
  for (std::size_t k0 = 0; k0 + factor <= pc.bins(); k0 += factor) {
    double c = 0, e = 0;
    for (std::size_t k = k0; k < k0 + factor; ++k) {
      c += pc.counts()[k];
      e += pc.expected()[k];
    }
    const double centre = (static_cast<double>(k0) + 0.5 * static_cast<double>(factor)) * pc.bin();
    d.push_back(centre);
    g.push_back(c / e);
    if (centre > beyond) {
      ++f.bins_beyond;
      if (std::abs(c / e - 1) > f.max_dev_beyond) {
        f.max_dev_beyond = std::abs(c / e - 1);
        f.max_dev_beyond_d = centre;
      }
      f.max_err_beyond = std::max(f.max_err_beyond, std::sqrt(std::max(c, 1.0)) / e);
    }
  }
  return f;
}

}  // namespace

PointPairCorrelation point_pair_correlation(const ShearPointResult& r, double d_max, double bin, std::size_t coarse,
                                            double beyond) {
  PointPairCorrelation out;
  out.pooled = measure::PairCorrelation(d_max, bin);
  std::vector<measure::PairCorrelation> per;
  for (const auto& sn : r.snapshots) {
    out.pooled.add(sn.grains, sn.cell);
    per.emplace_back(d_max, bin).add(sn.grains, sn.cell);
  }
  const auto d = out.pooled.d(), g = out.pooled.g();
  out.features = measure::pair_correlation_features(out.pooled, 0.95, 1.05, beyond);
  const std::size_t ns = per.size();
  out.snapshots = ns;
  double chi = 0;
  std::size_t nchi = 0;
  std::vector<double> peaks;
  for (const auto& p : per) {
    const auto gs = p.g(), es = p.g_error();
    for (std::size_t k = 0; k < gs.size(); ++k)
      if (d[k] > beyond) {
        chi += (gs[k] - g[k]) * (gs[k] - g[k]) / (es[k] * es[k]);
        ++nchi;
      }
    peaks.push_back(measure::pair_correlation_features(p, 0.95, 1.05, beyond).contact_peak);
  }
  out.noise_ratio = ns > 1 ? std::sqrt(chi / static_cast<double>(nchi) * ns / (ns - 1.0)) : 1.0;
  // The mean of the peaks summed as peak / ns term by term.
  double pm = 0, psd = 0;
  for (double v : peaks) pm += v / static_cast<double>(ns);
  for (double v : peaks) psd += (v - pm) * (v - pm);
  out.peak_sd = ns > 1 ? std::sqrt(psd / (ns - 1.0)) : 0.0;
  out.peak_se = out.peak_sd / std::sqrt(static_cast<double>(ns));
  out.coarse = coarse_beyond(out.pooled, coarse, beyond, out.coarse_d, out.coarse_g);
  return out;
}

}  // namespace cdrheo::app
