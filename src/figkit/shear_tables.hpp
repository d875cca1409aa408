#pragma once
// A shear run's series as a gnuplot table.
#include <string>
#include <vector>

#include "run/shear_point.hpp"

namespace cdrheo::app {

// Series columns ready for gnuplot: strain, p/gd^2, sigma/gd^2, T/gd^2,
// sigma/p, gd/sqrt(T), T/p, N1, alpha, sweeps_mean.
void write_shear_table(const std::string& path, const ShearPointResult& r,
                       const std::vector<std::string>& header_lines);

}  // namespace cdrheo::app
