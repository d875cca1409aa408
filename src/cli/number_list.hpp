#pragma once
// Comma-separated lists of numbers given as one option ("8,12,16").
#include <string>
#include <vector>

namespace cdrheo::app {

// Every entry a finite number in the open interval (lo, hi); throws
// cdrheo::Error naming `option`, the bad entry and `what` (e.g. "an angle
// in (0, 90) degrees"), or for an empty list or a trailing comma.
std::vector<double> parse_number_list(const std::string& text, const std::string& option, double lo, double hi,
                                      const std::string& what);

// The inverse, as an option shows it: "8,12,16" (each value as %g).
std::string number_list_text(const std::vector<double>& values);

// A work-precision grid of the benchmark tools: time steps ascending,
// tolerances descending, so the reference (smallest step, tightest
// tolerance) is steps.front(), tols.back(). Every entry positive.
struct StepTolGrid {
  std::vector<double> steps, tols;
};
StepTolGrid parse_grid(const std::string& steps, const std::string& steps_option, const std::string& tols,
                       const std::string& tols_option);

}  // namespace cdrheo::app
