#pragma once
// Steady values with their errors as HDF5 attributes of one group:
// <name>, <name>_err (standard error), <name>_n (samples), <name>_block
// (block size). Shared by the shear and incline writers.
#include <map>
#include <string>
#include <vector>

#include "io/h5file.hpp"
#include "io/record.hpp"
#include "measure/block_average.hpp"

namespace cdrheo::app {

void write_mean_errors(io::H5Writer& h5, const std::string& group,
                       const std::map<std::string, measure::MeanError>& values);

// Reads back what write_mean_errors wrote for each name (bit-exact).
std::map<std::string, measure::MeanError> read_mean_errors(const io::H5Reader& h5, const std::string& group,
                                                           const std::vector<std::string>& names);

// The same four attributes as a schema (io/record.hpp).
template <class A, class M>
void mean_error_fields(A&& a, const std::string& name, M& me) {
  a.field(name, me.mean);
  a.field(name + "_err", me.error);
  a.field(name + "_n", me.n);
  a.field(name + "_block", me.block_size);
}

}  // namespace cdrheo::app
