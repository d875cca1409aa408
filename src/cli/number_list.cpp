#include "cli/number_list.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

#include "base/error.hpp"
#include "base/format.hpp"

namespace cdrheo::app {

std::vector<double> parse_number_list(const std::string& text, const std::string& option, double lo, double hi,
                                      const std::string& what) {
  std::vector<double> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && item[used] == ' ') ++used;
    if (used == 0 || used != item.size() || !std::isfinite(v) || !(v > lo && v < hi))
      throw Error(option + ": '" + item + "' is not " + what + " (give a list like 8,12,16)");
    out.push_back(v);
  }
  if (out.empty() || text.back() == ',')
    throw Error(option + ": '" + text + "' is not a list of " + what + "s (give a list like 8,12,16)");
  return out;
}

StepTolGrid parse_grid(const std::string& steps, const std::string& steps_option, const std::string& tols,
                       const std::string& tols_option) {
  const double inf = std::numeric_limits<double>::infinity();
  StepTolGrid g{parse_number_list(steps, steps_option, 0, inf, "a positive time step"),
                parse_number_list(tols, tols_option, 0, inf, "a positive tolerance")};
  std::sort(g.steps.begin(), g.steps.end());
  std::sort(g.tols.begin(), g.tols.end(), std::greater<>());
  return g;
}

std::string number_list_text(const std::vector<double>& values) {
  std::string s;
  for (double v : values) s += (s.empty() ? "" : ",") + fmt(v);
  return s;
}

}  // namespace cdrheo::app
