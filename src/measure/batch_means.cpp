#include "measure/batch_means.hpp"

#include <cmath>
#include <string>

#include "base/error.hpp"
#include "measure/statistics.hpp"

namespace cdrheo::measure {

MeanError batch_means(const std::vector<double>& x, std::size_t batches) {
  if (batches < 2) throw Error("batch_means: needs at least 2 batches, got " + std::to_string(batches));
  const std::size_t n = x.size();
  if (n < 2 * batches) return block_average(x);
  // Deviations from x[0], as block_average forms them: better conditioned,
  // a constant series gives exactly zero error, and the mean (one sum left
  // to right) is block_average's to the bit.
  double total = 0.0;
  for (double v : x) total += v - x[0];
  std::vector<double> m(batches);
  for (std::size_t b = 0; b < batches; ++b) {
    const std::size_t lo = b * n / batches, hi = (b + 1) * n / batches;
    double s = 0.0;
    for (std::size_t i = lo; i < hi; ++i) s += x[i] - x[0];
    m[b] = s / static_cast<double>(hi - lo);
  }
  return {x[0] + total / static_cast<double>(n), sd(m) / std::sqrt(static_cast<double>(batches)), n, n / batches};
}

}  // namespace cdrheo::measure
