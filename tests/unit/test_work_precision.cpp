#include <gtest/gtest.h>

#include <cmath>

#include "base/error.hpp"
#include "measure/work_precision.hpp"

using namespace cdrheo;

TEST(WorkPrecision, DeviationWeighsBothErrorBars) {
  const measure::MeanError ref{2.0, 0.03, 100, 1}, a{2.1, 0.04, 100, 1};
  const auto d = measure::deviation(a, ref);
  EXPECT_NEAR(d.rel, 0.05, 1e-12);
  EXPECT_NEAR(d.rel_err, 0.025, 1e-12);  // hypot(0.03, 0.04) / 2
  EXPECT_NEAR(d.z, 2.0, 1e-12);
  EXPECT_THROW(measure::deviation(a, {0.0, 0.1, 10, 1}), Error);
}

TEST(WorkPrecision, WindowMeanTakesHalfOpenWindow) {
  const std::vector<double> s{0.01, 0.02, 0.03, 0.04}, v{1, 2, 3, 10};
  EXPECT_DOUBLE_EQ(measure::window_mean(s, v, 0.0, 0.03), 2.0);
  EXPECT_DOUBLE_EQ(measure::window_mean(s, v, 0.01, 0.04), 5.0);
  EXPECT_TRUE(std::isnan(measure::window_mean(s, v, 0.05, 0.06)));
}

TEST(WorkPrecision, ParetoFrontKeepsOnlyUndominatedPoints) {
  // (cost, error): (1, 5) (2, 3) (3, 3) (4, 1) (2.5, 4) (5, NaN)
  const std::vector<double> cost{1, 2, 3, 4, 2.5, 5}, err{5, 3, 3, 1, 4, NAN};
  const auto on = measure::pareto_front(cost, err);
  EXPECT_EQ(on, (std::vector<bool>{true, true, false, true, false, false}));
}

#include "cli/number_list.hpp"

TEST(NumberList, ParsesCommaSeparatedNumbersAndNamesBadEntries) {
  auto parse = [](const std::string& t) { return app::parse_number_list(t, "--x", 0, 10, "a number in (0, 10)"); };
  EXPECT_EQ(parse("1e-4,0.5,2"), (std::vector<double>{1e-4, 0.5, 2}));
  EXPECT_THROW(parse("1e-4,abc"), Error);
  EXPECT_THROW(parse("1e-4,,2"), Error);
  EXPECT_THROW(parse(""), Error);
  EXPECT_THROW(parse("1,"), Error);
  EXPECT_THROW(parse("1,10"), Error);  // the interval is open
  EXPECT_THROW(parse("nan"), Error);
  try {
    parse("1,abc");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--x: 'abc'"), std::string::npos) << e.what();
  }
}

TEST(WorkPrecision, WorstOfTakesLargestErrorWithItsBarAndLargestZ) {
  const std::vector<measure::Deviation> d{{0.01, 0.02, 0.5}, {-0.03, 0.01, -3.0}, {0.02, 0.001, NAN}};
  const auto w = measure::worst_of(d);
  EXPECT_DOUBLE_EQ(w.err, 0.03);
  EXPECT_DOUBLE_EQ(w.err_se, 0.01);
  EXPECT_DOUBLE_EQ(w.max_abs_z, 3.0);
}

TEST(NumberList, GridOrdersStepsUpAndTolerancesDown) {
  const auto g = app::parse_grid("1e-2,1e-4,1e-3", "--s", "1e-4,1e-2,1e-7", "--t");
  EXPECT_EQ(g.steps, (std::vector<double>{1e-4, 1e-3, 1e-2}));
  EXPECT_EQ(g.tols, (std::vector<double>{1e-2, 1e-4, 1e-7}));
  EXPECT_THROW(app::parse_grid("1e-3,-1e-3", "--s", "1e-4", "--t"), Error);  // a time step must be positive
}
