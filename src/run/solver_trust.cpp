#include "run/solver_trust.hpp"

#include <cstdio>

namespace cdrheo::app {

std::string solver_distrust_reason(double capped_fraction, double max_overlap_over_D) {
  char buf[160];
  if (capped_fraction >= kMaxCappedFraction) {
    std::snprintf(buf, sizeof buf, "%.2g%% of steps hit the sweep cap", 100 * capped_fraction);
    return buf;
  }
  if (max_overlap_over_D >= kMaxOverlapOverD) {
    std::snprintf(buf, sizeof buf, "overlaps reached %.2g <D>", max_overlap_over_D);
    return buf;
  }
  return "";
}

}  // namespace cdrheo::app
