#pragma once
// A shear point's pair correlation (analysis/point_pair_correlation.hpp) as
// files: gnuplot tables and an HDF5 group.
#include <string>

#include "analysis/point_pair_correlation.hpp"
#include "figkit/figure_output.hpp"
#include "io/h5file.hpp"

namespace cdrheo::app {

// g.dat (d g g_err counts expected), g_coarse.dat (d g) and features.dat
// (one row: the point, the contact peak, the deviations beyond d = 3).
void write_pair_correlation_tables(const FigureOutput& out, const ShearPointResult& r, const PointPairCorrelation& a);

// Under `group`: d, g, g_err, counts, expected and the features as
// attributes; under <group>_coarse the wide bins.
void write_pair_correlation_h5(io::H5Writer& h5, const std::string& group, const ShearPointResult& r,
                               const PointPairCorrelation& a);

}  // namespace cdrheo::app
