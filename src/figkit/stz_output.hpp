#pragma once
// Figure 14's STZ analysis as files: tables, the incline prediction's HDF5
// group and tables, and golden entries.
#include <string>

#include "analysis/stz_analysis.hpp"
#include "figkit/figure_output.hpp"
#include "io/h5file.hpp"

namespace cdrheo::app {

// HDF5 under `group` (attributes and per-point datasets) and the tables
// stz_incline_<tag>.dat (per steady point) and incline_summary_<tag>.dat (one row).
void write_incline_prediction(const FigureOutput& out, io::H5Writer& h5, const std::string& group,
                              const std::string& tag, const StzInclinePrediction& p);

// Tables fit_<tag>.dat (one row), stz_shear_<tag>.dat (per point) and
// curve_<tag>.dat (the fitted branch from s* to beyond the data).
void write_stz_tables(const FigureOutput& out, const std::string& tag, const StzShearAnalysis& a);

// Golden entries: the boundary flag (exact); A, kappa, sigma/p at the
// reference rate and, inside the region, zeta and theta* (on the boundary the
// upper limit on 1/zeta) with tolerance 12 x their standard error (see the .cpp).
void golden_stz(FigureOutput& out, const std::string& tag, const StzShearAnalysis& a);

}  // namespace cdrheo::app
