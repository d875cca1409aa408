#pragma once
// The canonical key of a state point: the text of every input that changes
// its result, plus the simulation version (the hash of the simulation
// layers' sources, src/layers.txt). It names the point's cache file and
// tells a checkpoint which run it belongs to.
#include <string>

#include "run/incline_point.hpp"
#include "run/shear_point.hpp"

namespace cdrheo::app {

std::string point_key(const ShearPoint& pt);
std::string incline_point_key(const InclinePoint& pt);

}  // namespace cdrheo::app
