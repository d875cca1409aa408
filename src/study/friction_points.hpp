#pragma once
// The points a sweep runs at each friction coefficient of a study: the
// packing fractions of a shear density sweep or the angles of an incline
// sweep, one list per friction, in the study's order.
#include <string>
#include <vector>

namespace cdrheo::app {

struct FrictionPoints {
  double mu = 0;
  std::vector<double> values;  // packing fractions, or angles in degrees
};

// The entry of friction mu, or nullptr.
const FrictionPoints* find_friction(const std::vector<FrictionPoints>& list, double mu);
FrictionPoints* find_friction(std::vector<FrictionPoints>& list, double mu);

// "mu = 0", "mu = 0.2, 0.8": the frictions of a list, for messages.
std::string friction_list_text(const std::vector<FrictionPoints>& list);

// "10+7": the number of points per friction, for input summaries ("0": none).
std::string point_counts_text(const std::vector<FrictionPoints>& list);

}  // namespace cdrheo::app
