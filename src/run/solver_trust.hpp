#pragma once
// When a run's solves are trusted, for simple shear and the incline alike:
// fewer than 1% of the steps at the NLGS sweep cap and no overlap beyond
// 1e-3 <D> (the stability study, README "Stability": past these the steady
// values move with the cap and the time step). Untrusted points are kept in
// the tables, marked, and left out of every comparison and fit.
#include <string>

namespace cdrheo::app {

inline constexpr double kMaxCappedFraction = 0.01;
inline constexpr double kMaxOverlapOverD = 1e-3;

// "" when trusted, else the reason in a few words.
std::string solver_distrust_reason(double capped_fraction, double max_overlap_over_D);

}  // namespace cdrheo::app
