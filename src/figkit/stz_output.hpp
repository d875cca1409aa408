#pragma once
// The STZ analyses of figures 14 and 17 as files: tables, the incline
// prediction's HDF5 group and tables, figure 17's edge fit, golden entries.
#include <string>

#include "analysis/stz_analysis.hpp"
#include "analysis/stz_controlled.hpp"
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

// Figure 17's edge of the STZ family where the STZ fit finds no minimum:
// HDF5 under `group` (/fit attributes, per-point datasets) and the tables
// edge_fit_<tag>.dat (one row), stz_shear_<tag>.dat (per point; its first
// five columns as write_stz_tables') and curve_<tag>.dat.
void write_stz_edge(const FigureOutput& out, io::H5Writer& h5, const std::string& group, const std::string& tag,
                    const StzEdgeAnalysis& e);

// Golden entries: the boundary flag (exact); A, kappa, sigma/p at the
// reference rate and, inside the region, zeta and theta* (on the boundary the
// upper limit on 1/zeta) with tolerance 12 x their standard error (see the .cpp).
void golden_stz(FigureOutput& out, const std::string& tag, const StzShearAnalysis& a);

}  // namespace cdrheo::app
