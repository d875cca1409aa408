#include "app/number_list.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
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

StepTolGrid parse_grid(const std::string& steps, const std::string& steps_option, const std::string& tols,
                       const std::string& tols_option) {
  StepTolGrid g{parse_number_list(steps, steps_option), parse_number_list(tols, tols_option)};
  std::sort(g.steps.begin(), g.steps.end());
  std::sort(g.tols.begin(), g.tols.end(), std::greater<>());
  return g;
}

}  // namespace cdrheo::app
