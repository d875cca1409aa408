#pragma once
// Writers for a finished sweep: every point's steady values with errors (the
// table the incline and STZ figures reuse) in HDF5 and as a gnuplot table.
#include <string>
#include <vector>

#include "store/shear_sweep.hpp"
#include "io/h5file.hpp"

namespace cdrheo::app {

// The steady quantities written for every point, in this order: those a
// shear point stores (shear_steady_names(), store/shear_record.hpp).
const std::vector<std::string>& sweep_quantities();

// Whether the sweep's points are pressure-controlled (study/pressure_sweeps.hpp):
// its tables then start with the prescribed I and the start density.
bool is_pressure_sweep(const SweepOutcome& o);

// Table: nu mu N trusted, then <q> <q>_err for every quantity, capped_fraction,
// max_overlap_over_D, relaxation_strain, run_strain. Failed points are left
// out (listed in the header). A pressure-controlled sweep: I start_nu mu N
// trusted, then nu nu_err and the rest as above, and last continues_I (the
// I of the point it continued, its start_nu NaN; 0: from a packing).
void write_sweep_table(const std::string& path, const SweepOutcome& o, const std::vector<std::string>& header);

// HDF5 under `group`: datasets nu, mu, trusted, <q>, <q>_err, capped_fraction,
// max_overlap_over_D (one entry per point that ran) and an attribute per
// failed point with its reason.
void write_sweep_h5(io::H5Writer& h5, const std::string& group, const SweepOutcome& o);

}  // namespace cdrheo::app
