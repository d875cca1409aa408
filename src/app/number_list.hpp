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

}  // namespace cdrheo::app
