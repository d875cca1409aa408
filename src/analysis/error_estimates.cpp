#include "analysis/error_estimates.hpp"

#include <cmath>
#include <limits>

#include "measure/batch_means.hpp"
#include "measure/block_average.hpp"
#include "measure/statistics.hpp"

namespace cdrheo::app {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kMinSamples = 16;

}  // namespace

const std::vector<ErrorMethod>& error_methods() {
  static const std::vector<ErrorMethod> m = {ErrorMethod::blocking, ErrorMethod::batches8, ErrorMethod::autocorr};
  return m;
}

std::string to_string(ErrorMethod m) {
  switch (m) {
    case ErrorMethod::blocking: return "blocking";
    case ErrorMethod::batches8: return "batches8";
    case ErrorMethod::autocorr: return "autocorr";
  }
  return "?";
}

double integrated_autocorrelation_time(const std::vector<double>& x) {
  const std::size_t n = x.size();
  if (n < kMinSamples) return kNaN;
  const double mu = measure::mean(x);
  auto c = [&](std::size_t t) {
    double s = 0;
    for (std::size_t i = 0; i + t < n; ++i) s += (x[i] - mu) * (x[i + t] - mu);
    return s / static_cast<double>(n - t);
  };
  const double c0 = c(0);
  if (!(c0 > 0)) return kNaN;
  double tau = 0.5;
  for (std::size_t w = 1; w < n / 2; ++w) {
    tau += c(w) / c0;
    if (static_cast<double>(w) >= 5.0 * tau) return tau;
  }
  return tau;  // no window found within half the series: the correlations span the window
}

double error_estimate(ErrorMethod m, const std::vector<double>& x) {
  if (x.size() < kMinSamples) return kNaN;
  switch (m) {
    case ErrorMethod::blocking: return measure::block_average(x).error;
    case ErrorMethod::batches8: return measure::batch_means(x, 8).error;
    case ErrorMethod::autocorr: {
      const double tau = integrated_autocorrelation_time(x);
      return measure::sd(x) * std::sqrt(2.0 * tau / static_cast<double>(x.size()));
    }
  }
  return kNaN;
}

}  // namespace cdrheo::app
