#pragma once
// Writers for a finished angle sweep: every point's status, message and
// steady bulk values with errors, in HDF5 and as a gnuplot table.
#include <string>
#include <vector>

#include "io/h5file.hpp"
#include "store/incline_sweep.hpp"

namespace cdrheo::app {

// Table: theta mu H status(0 steady, 1 stopped, ...) steady tan_theta, then
// <q> <q>_err for every quantity (NaN unless steady), t_steady, accel_fraction,
// capped_fraction, max_overlap_over_D; each point's message in the header.
void write_incline_sweep_table(const std::string& path, const InclineSweepOutcome& o,
                               const std::vector<std::string>& header);

// HDF5 under `group`: datasets theta_deg, mu, H_D, status (code), steady,
// tan_theta, <q>, <q>_err, t_steady, accel_fraction, ...; string attributes
// status_<k> and message_<k> per point; steady_range_lo/hi_deg.
void write_incline_sweep_h5(io::H5Writer& h5, const std::string& group, const InclineSweepOutcome& o);

}  // namespace cdrheo::app
