#pragma once
// A steady value with its error as four attributes of one group, the schema
// (io/record.hpp) of a measure::MeanError: <name>, <name>_err (standard
// error), <name>_n (samples), <name>_block (block size). Shared by the shear
// and incline records.
#include <string>

#include "io/record.hpp"
#include "measure/block_average.hpp"

namespace cdrheo::app {

template <class A, class M>
void mean_error_fields(A&& a, const std::string& name, M& me) {
  a.field(name, me.mean);
  a.field(name + "_err", me.error);
  a.field(name + "_n", me.n);
  a.field(name + "_block", me.block_size);
}

}  // namespace cdrheo::app
