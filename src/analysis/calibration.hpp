#pragma once
// Calibration of the error bars against replicas: for one quantity at one
// state point, R independent runs (other seeds, same inputs) give R means
// and R within-run errors. Two ratios say whether the errors are what they
// claim (1 when they are):
//   single   SD of the R means / rms of the R within-run errors: the error
//            of one run against the scatter of independent single runs;
//   grouped  the same for the means of G consecutive replicas combined as
//            the figures combine them (measure/replica_mean.hpp): the error
//            a figure reports for a point of G replicas against the scatter
//            of independent G-replica means.
// Each ratio's uncertainty is a bootstrap over the runs (single) or the
// groups (grouped), 2000 resamples with a fixed seed. Pooled over the points
// of a quantity, ratio^2 is the mean of the points' ratio^2 (variance ratios
// of equal weight), its uncertainty the bootstrap of the same resamples.
#include <map>
#include <string>
#include <vector>

#include "analysis/error_estimates.hpp"

namespace cdrheo::app {

// One quantity at one point: every replica's mean and, per method, its error.
struct ReplicaSample {
  std::string point;     // e.g. "shear:N=400:nu=0.77:mu=0"
  std::string quantity;  // e.g. "shear:T_over_gd2"
  std::vector<double> means;
  std::map<ErrorMethod, std::vector<double>> errors;
};

struct Ratio {
  double value = 0, uncertainty = 0;
};

struct CalibrationEntry {
  std::string point, quantity;
  ErrorMethod method = ErrorMethod::blocking;
  int runs = 0, groups = 0;
  Ratio single, grouped;
};

struct PooledRatio {
  std::string quantity;
  ErrorMethod method = ErrorMethod::blocking;
  int points = 0;
  Ratio single, grouped;
};

struct Calibration {
  int group = 3;
  std::vector<CalibrationEntry> entries;  // per sample and method
  std::vector<PooledRatio> pooled;        // per quantity and method, in the order first seen
};

// Needs at least two groups of `group` replicas per sample.
Calibration calibrate(const std::vector<ReplicaSample>& samples, int group);

// The calibration as a text table (bench/results' format: "# " comments,
// the last naming the columns): the pooled ratios, or every point's.
// Names hold no blank (e.g. "shear:N=400:nu=0.77:mu=0", "shear:T_over_gd2").
std::string calibration_table(const Calibration& c, const std::vector<std::string>& header, bool per_point);

// Every replica of every sample: point, quantity, replica, mean and the
// error of each method (%.17g), in the same text-table format.
std::string samples_table(const std::vector<ReplicaSample>& samples, const std::vector<std::string>& header);

}  // namespace cdrheo::app
