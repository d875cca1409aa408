#include "measure/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "base/error.hpp"

namespace cdrheo::measure {

double mean(const std::vector<double>& v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double sd(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

double upper_median(std::vector<double> v) {
  if (v.empty()) throw Error("the median of no values");
  const auto mid = v.begin() + static_cast<long>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<std::size_t> idx(v.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t k0 = 0; k0 < idx.size();) {
    std::size_t k1 = k0 + 1;
    while (k1 < idx.size() && v[idx[k1]] == v[idx[k0]]) ++k1;
    const double shared = 0.5 * static_cast<double>(k0 + k1 - 1);  // k0 itself for a value met once
    for (std::size_t k = k0; k < k1; ++k) r[idx[k]] = shared;
    k0 = k1;
  }
  return r;
}

double spearman(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size())
    throw Error("spearman: lists of " + std::to_string(a.size()) + " and " + std::to_string(b.size()) + " values");
  const auto ra = ranks(a), rb = ranks(b);
  const double n = static_cast<double>(a.size()), m = (n - 1) / 2;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    sab += (ra[k] - m) * (rb[k] - m);
    saa += (ra[k] - m) * (ra[k] - m);
    sbb += (rb[k] - m) * (rb[k] - m);
  }
  if (!(saa > 0 && sbb > 0)) return std::numeric_limits<double>::quiet_NaN();
  return sab / std::sqrt(saa * sbb);
}

}  // namespace cdrheo::measure
