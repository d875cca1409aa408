#pragma once
// An incline run's profiles and series as gnuplot tables.
#include <string>
#include <vector>

#include "run/incline_point.hpp"

namespace cdrheo::app {

// One row per slab: height, every profile with its error, derived ratios, in_bulk.
void write_incline_profiles_table(const std::string& path, const InclineResult& r,
                                  const std::vector<std::string>& header_lines);
// One row per series row: time (also in sqrt(<D>/g)), flow rate, KE, sweeps, overlap, averaging flag.
void write_incline_series_table(const std::string& path, const InclineResult& r,
                                const std::vector<std::string>& header_lines);

}  // namespace cdrheo::app
