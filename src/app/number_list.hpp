#pragma once
// "1e-4,1e-3,1e-2" -> {1e-4, 1e-3, 1e-2}: list-valued options of the
// benchmark tools (grids of time steps and tolerances).
#include <string>
#include <vector>

namespace cdrheo::app {

// Comma-separated finite numbers; throws cdrheo::Error naming the option
// (`what`) and the bad entry; an empty list is an error.
std::vector<double> parse_number_list(const std::string& text, const std::string& what);

}  // namespace cdrheo::app
