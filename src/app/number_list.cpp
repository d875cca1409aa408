#include "app/number_list.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace cdrheo::app {

std::vector<double> parse_number_list(const std::string& text, const std::string& what) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && item[used] == ' ') ++used;
    if (used == 0 || used != item.size() || !std::isfinite(v))
      throw Error(what + ": '" + item + "' is not a number (expected a comma-separated list such as 1e-3,1e-2)");
    out.push_back(v);
  }
  if (out.empty()) throw Error(what + ": empty list");
  return out;
}

}  // namespace cdrheo::app
