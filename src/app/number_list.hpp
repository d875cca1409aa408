#pragma once
// "1e-4,1e-3,1e-2" -> {1e-4, 1e-3, 1e-2}: list-valued options of the
// benchmark tools (grids of time steps and tolerances).
#include <string>
#include <vector>

namespace cdrheo::app {

// Comma-separated finite numbers; throws cdrheo::Error naming the option
// (`what`) and the bad entry; an empty list is an error.
std::vector<double> parse_number_list(const std::string& text, const std::string& what);

// A work-precision grid: time steps ascending, tolerances descending, so the
// reference (smallest step, tightest tolerance) is steps.front(), tols.back().
struct StepTolGrid {
  std::vector<double> steps, tols;
};
StepTolGrid parse_grid(const std::string& steps, const std::string& steps_option, const std::string& tols,
                       const std::string& tols_option);

}  // namespace cdrheo::app
