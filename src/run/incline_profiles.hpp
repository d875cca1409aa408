#pragma once
// The averaging window of a steady incline run reduced to what is stored:
// profiles of the summed blocks with block-averaging errors per slab, the
// derived ratios, the free surface, the bulk slabs and their means, and the
// linear fit of T(y) in the bulk.
#include <string>
#include <vector>

#include "measure/profiles.hpp"
#include "run/incline_point.hpp"

namespace cdrheo::app {

// Fills r.profiles, y_surface, bulk_lo/hi, bulk_slabs, bulk, T_slope,
// T_intercept, T_fit_rms and max_shear_step from the window's blocks (gx, gy:
// gravity in the incline frame). Throws cdrheo::Error (naming `where`) when
// the layer is too thin for a bulk between the margins.
void reduce_profiles(const std::vector<measure::ProfileSums>& blocks, double gx, double gy, const InclinePoint& pt,
                     const std::string& where, InclineResult& r);

}  // namespace cdrheo::app
