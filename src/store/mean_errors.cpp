#include "store/mean_errors.hpp"

#include <cstdint>

namespace cdrheo::app {

void write_mean_errors(io::H5Writer& h5, const std::string& group,
                       const std::map<std::string, measure::MeanError>& values) {
  for (const auto& [name, me] : values) {
    h5.attr(group, name, me.mean);
    h5.attr(group, name + "_err", me.error);
    h5.attr(group, name + "_n", static_cast<std::int64_t>(me.n));
    h5.attr(group, name + "_block", static_cast<std::int64_t>(me.block_size));
  }
}

std::map<std::string, measure::MeanError> read_mean_errors(const io::H5Reader& h5, const std::string& group,
                                                           const std::vector<std::string>& names) {
  std::map<std::string, measure::MeanError> out;
  for (const auto& name : names) {
    measure::MeanError me{};
    me.mean = h5.attr_double(group, name);
    me.error = h5.attr_double(group, name + "_err");
    me.n = static_cast<std::size_t>(h5.attr_int(group, name + "_n"));
    me.block_size = static_cast<std::size_t>(h5.attr_int(group, name + "_block"));
    out[name] = me;
  }
  return out;
}

}  // namespace cdrheo::app
