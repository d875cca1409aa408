#pragma once
// A sheared Lees-Edwards cell drawn to scale (figure 1): the disks of the
// primitive cell, plus the copy one period away in x of every disk crossing
// a side edge, so that the picture clipped to the cell's x-range is
// seamless; and bands of the images just above (shifted by +offset) and
// below (-offset), each filled to band + r_max so that clipping leaves no
// gaps. The image geometry is LeesEdwardsCell's: the separation from a
// reference point on the top (bottom) edge at x = 0 to a grain in the lower
// (upper) half goes through exactly that image, and its dx is reduced into
// [-L/2, L/2].
#include <cstddef>
#include <vector>

#include "core/grains.hpp"
#include "core/lees_edwards.hpp"

namespace cdrheo::app {

struct CellDisks {
  std::vector<double> x, y, r;
  std::vector<double> value;   // the grain's value (a colour)
  std::vector<double> side;    // 0 primitive cell, +1 image above, -1 image below
  std::vector<double> source;  // index of the grain
};

struct LeesEdwardsPicture {
  CellDisks primitive, images;
  // Where the side edge of the image cells lies in the bands above and
  // below: the image of the primitive cell's left edge x = -L/2.
  double edge_above = 0, edge_below = 0;
};

// value: one per grain, carried to all of its disks. band: height of the
// image bands, in units of L.
LeesEdwardsPicture lees_edwards_picture(const Grains& g, const LeesEdwardsCell& cell,
                                        const std::vector<double>& value, double band);

}  // namespace cdrheo::app
