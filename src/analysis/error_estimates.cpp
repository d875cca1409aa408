#include "analysis/error_estimates.hpp"

#include <cmath>
#include <limits>

#include "measure/block_average.hpp"
#include "measure/statistics.hpp"

namespace cdrheo::app {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kMinSamples = 16;

double batch_means_error(const std::vector<double>& x, std::size_t batches) {
  const std::size_t len = x.size() / batches;  // the last x.size() % batches samples are left out
  std::vector<double> m;
  for (std::size_t b = 0; b < batches; ++b)
    m.push_back(measure::mean(std::vector<double>(x.begin() + b * len, x.begin() + (b + 1) * len)));
  return measure::sd(m) / std::sqrt(static_cast<double>(batches));
}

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
    case ErrorMethod::batches8: return batch_means_error(x, 8);
    case ErrorMethod::autocorr: {
      const double tau = integrated_autocorrelation_time(x);
      return measure::sd(x) * std::sqrt(2.0 * tau / static_cast<double>(x.size()));
    }
  }
  return kNaN;
}

}  // namespace cdrheo::app
