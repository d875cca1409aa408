// The calibration's pieces: the error estimates on series whose answer is
// known (white noise, an AR(1) process, constant batches), the ratios on
// replicas whose errors are right or known to be halved, and the steady
// series of a run, which must give back its stored steady values bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/calibration.hpp"
#include "analysis/error_estimates.hpp"
#include "analysis/steady_series.hpp"
#include "core/rng.hpp"
#include "measure/batch_means.hpp"
#include "measure/block_average.hpp"

using namespace cdrheo;

namespace {

double gaussian(Rng& rng) {
  const double u = 1.0 - rng.uniform(), v = rng.uniform();
  return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * std::numbers::pi * v);
}

std::vector<double> ar1(std::size_t n, double phi, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<double> x(n);
  double y = 0;
  for (auto& v : x) v = y = phi * y + gaussian(rng);
  return x;
}

}  // namespace

TEST(ErrorEstimates, AutocorrelationTimeOfWhiteNoiseAndAR1) {
  EXPECT_NEAR(app::integrated_autocorrelation_time(ar1(20000, 0.0, 1)), 0.5, 0.05);
  // AR(1): tau_int = (1 + phi) / (2 (1 - phi)) = 9.5 at phi = 0.9.
  EXPECT_NEAR(app::integrated_autocorrelation_time(ar1(20000, 0.9, 2)), 9.5, 9.5 * 0.25);
  EXPECT_TRUE(std::isnan(app::integrated_autocorrelation_time(std::vector<double>(10, 1.0))));
}

TEST(ErrorEstimates, MethodsAgreeOnALongCorrelatedSeries) {
  // Var of the mean of AR(1) with unit innovations: sigma_x^2 2 tau / n, sigma_x^2 = 1 / (1 - phi^2).
  const std::size_t n = 40000;
  const double phi = 0.8, tau = (1 + phi) / (2 * (1 - phi));
  const double exact = std::sqrt(1.0 / (1 - phi * phi) * 2 * tau / static_cast<double>(n));
  const auto x = ar1(n, phi, 3);
  for (app::ErrorMethod m : app::error_methods())
    EXPECT_NEAR(app::error_estimate(m, x), exact, exact * (m == app::ErrorMethod::batches8 ? 0.6 : 0.3))
        << app::to_string(m);
}

TEST(ErrorEstimates, BatchMeansOfConstantBatches) {
  // Eight batches of 4 samples, batch b holding b: SD of 0..7 is sqrt(6), error sqrt(6 / 8).
  std::vector<double> x;
  for (int b = 0; b < 8; ++b)
    for (int k = 0; k < 4; ++k) x.push_back(b);
  EXPECT_DOUBLE_EQ(app::error_estimate(app::ErrorMethod::batches8, x), std::sqrt(6.0 / 8.0));
  EXPECT_TRUE(std::isnan(app::error_estimate(app::ErrorMethod::blocking, std::vector<double>(8, 1.0))));
}

namespace {

// n replicas of a value with SD sigma, each reporting `reported` as its error.
app::ReplicaSample sample(std::size_t n, double sigma, double reported, std::uint64_t seed) {
  Rng rng(seed);
  app::ReplicaSample s;
  s.point = "p";
  s.quantity = "q";
  for (std::size_t k = 0; k < n; ++k) {
    s.means.push_back(5.0 + sigma * gaussian(rng));
    for (app::ErrorMethod m : app::error_methods()) s.errors[m].push_back(reported);
  }
  return s;
}

}  // namespace

TEST(Calibration, HonestErrorsGiveOneAndHalvedErrorsTwo) {
  const app::Calibration honest = app::calibrate({sample(240, 0.1, 0.1, 4)}, 3);
  ASSERT_EQ(honest.pooled.size(), app::error_methods().size());
  const app::PooledRatio& p = honest.pooled.front();
  EXPECT_NEAR(p.single.value, 1.0, 3 * p.single.uncertainty);
  EXPECT_LT(p.single.uncertainty, 0.1);
  // Grouped: the combination takes the larger of the within-run and scatter
  // estimates, so honest errors come out a little large (ratio below 1).
  EXPECT_GT(p.grouped.value, 0.7);
  EXPECT_LT(p.grouped.value, 1.0 + 3 * p.grouped.uncertainty);

  const app::Calibration halved = app::calibrate({sample(240, 0.1, 0.05, 5)}, 3);
  EXPECT_NEAR(halved.pooled.front().single.value, 2.0, 3 * halved.pooled.front().single.uncertainty);
  // The scatter of 3 replicas rescues much of it.
  EXPECT_LT(halved.pooled.front().grouped.value, 1.6);

  // Pooled over two points: between them.
  const app::Calibration both = app::calibrate({sample(240, 0.1, 0.1, 6), sample(240, 0.1, 0.05, 7)}, 3);
  EXPECT_NEAR(both.pooled.front().single.value, std::sqrt((1.0 + 4.0) / 2.0), 0.2);
  EXPECT_THROW(app::calibrate({sample(5, 0.1, 0.1, 8)}, 3), Error);
}

TEST(Calibration, SteadySeriesGiveTheStoredSteadyValues) {
  app::ShearPoint pt;
  pt.n = 64;
  pt.nu = 0.75;
  pt.strain = 0.3;
  pt.avg_from = 0.05;
  pt.sample_every = 2;
  const app::ShearPointResult r = app::run_shear_point(pt, "test", true);
  const auto series = app::shear_steady_series(r);
  EXPECT_EQ(series.count("nu"), 0u);  // the volume is held
  for (const auto& q : app::calibrated_shear_quantities()) {
    const measure::MeanError me = measure::batch_means(series.at(q));
    EXPECT_EQ(me.mean, r.steady.at(q).mean) << q;
    EXPECT_EQ(me.error, r.steady.at(q).error) << q;
  }
  // Under pressure control the packing fraction is a steady value too.
  pt.shear.pressure = 40;
  pt.shear.pressure_hold_strain = 0.02;
  const app::ShearPointResult c = app::run_shear_point(pt, "test", true);
  const auto controlled = app::shear_steady_series(c);
  for (const auto& q : app::calibrated_pressure_quantities()) {
    const measure::MeanError me = measure::batch_means(controlled.at(q));
    EXPECT_EQ(me.mean, c.steady.at(q).mean) << q;
    EXPECT_EQ(me.error, c.steady.at(q).error) << q;
  }
}
