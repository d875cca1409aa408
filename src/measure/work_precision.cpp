#include "measure/work_precision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "base/error.hpp"

namespace cdrheo::measure {

Deviation deviation(const MeanError& a, const MeanError& ref) {
  if (!(ref.mean != 0) || !std::isfinite(ref.mean)) throw Error("reference value must be finite and non-zero");
  Deviation d;
  const double diff = a.mean - ref.mean, se = std::hypot(a.error, ref.error);
  d.rel = diff / ref.mean;
  d.rel_err = se / std::abs(ref.mean);
  d.z = se > 0 ? diff / se : std::numeric_limits<double>::quiet_NaN();
  return d;
}

Worst worst_of(const std::vector<Deviation>& devs) {
  Worst w;
  for (const Deviation& d : devs) {
    if (std::abs(d.rel) >= w.err) {
      w.err = std::abs(d.rel);
      w.err_se = d.rel_err;
    }
    if (std::isfinite(d.z)) w.max_abs_z = std::max(w.max_abs_z, std::abs(d.z));
  }
  return w;
}

double window_mean(const std::vector<double>& key, const std::vector<double>& values, double lo, double hi) {
  if (key.size() != values.size()) throw Error("window mean: key and values differ in length");
  double s = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < key.size(); ++i)
    if (key[i] > lo && key[i] <= hi) {
      s += values[i];
      ++n;
    }
  return n ? s / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
}

std::vector<bool> pareto_front(const std::vector<double>& cost, const std::vector<double>& error) {
  if (cost.size() != error.size()) throw Error("Pareto front: cost and error differ in length");
  const std::size_t n = cost.size();
  std::vector<bool> on(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(cost[i]) || !std::isfinite(error[i])) continue;
    bool dominated = false;
    for (std::size_t j = 0; j < n && !dominated; ++j) {
      if (j == i || !std::isfinite(cost[j]) || !std::isfinite(error[j])) continue;
      dominated = cost[j] <= cost[i] && error[j] <= error[i] && (cost[j] < cost[i] || error[j] < error[i]);
    }
    on[i] = !dominated;
  }
  return on;
}

}  // namespace cdrheo::measure
