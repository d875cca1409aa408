#pragma once
// The series a run's steady values are means of, by the names its record
// gives them: for a shear point the rows of its steady window of p/gd^2,
// sigma/gd^2, T/gd^2, sigma/p, gd/sqrt(T), T/p, N1 and alpha (the values
// run/shear_point.cpp block-averages; under pressure control also nu); for a steady incline flow the bulk
// averages block by block. Another error estimate is taken from these
// (analysis/error_estimates.hpp) without running the point again.
#include <map>
#include <string>
#include <vector>

#include "run/incline_point.hpp"
#include "run/shear_point.hpp"

namespace cdrheo::app {

// The quantities the calibration checks, in this order.
const std::vector<std::string>& calibrated_shear_quantities();
const std::vector<std::string>& calibrated_pressure_quantities();  // the shear ones and nu
const std::vector<std::string>& calibrated_incline_quantities();

std::map<std::string, std::vector<double>> shear_steady_series(const ShearPointResult& r);
std::map<std::string, std::vector<double>> incline_bulk_series(const InclineResult& r);

}  // namespace cdrheo::app
