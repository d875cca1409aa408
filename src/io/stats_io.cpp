#include "io/stats_io.hpp"

#include <cstdint>

namespace cdrheo::io {

void write_mean_errors(H5Writer& h5, const std::string& group,
                       const std::map<std::string, measure::MeanError>& values) {
  for (const auto& [name, me] : values) {
    h5.attr(group, name, me.mean);
    h5.attr(group, name + "_err", me.error);
    h5.attr(group, name + "_n", static_cast<std::int64_t>(me.n));
    h5.attr(group, name + "_block", static_cast<std::int64_t>(me.block_size));
  }
}

}  // namespace cdrheo::io
