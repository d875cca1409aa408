#include "figkit/lees_edwards_picture.hpp"

#include <algorithm>

namespace cdrheo::app {

namespace {

struct Point {
  double x, y;
};
// Where grain (x, y) appears in the image above (y + L, x + offset), for
// y < 0, or below (y - L, x - offset), for y > 0, x brought into the cell's range.
Point image_above(const LeesEdwardsCell& c, double x, double y) {
  const Separation s = c.separation(0.0, c.L() / 2, x, y);
  return {s.dx, c.L() / 2 + s.dy};
}
Point image_below(const LeesEdwardsCell& c, double x, double y) {
  const Separation s = c.separation(0.0, -c.L() / 2, x, y);
  return {s.dx, -c.L() / 2 + s.dy};
}
// The copy one period away in x (same y): the separation from the far edge at the same height.
Point x_copy(const LeesEdwardsCell& c, double x, double y) {
  const double ref = x > 0 ? -c.L() / 2 : c.L() / 2;
  const Separation s = c.separation(ref, y, x, y);
  return {ref + s.dx, y};
}

void add(CellDisks& d, Point p, double r, double value, double side, std::size_t source) {
  d.x.push_back(p.x);
  d.y.push_back(p.y);
  d.r.push_back(r);
  d.value.push_back(value);
  d.side.push_back(side);
  d.source.push_back(static_cast<double>(source));
}

}  // namespace

LeesEdwardsPicture lees_edwards_picture(const Grains& g, const LeesEdwardsCell& cell,
                                        const std::vector<double>& value, double band) {
  const double L = cell.L();
  double r_max = 0;
  for (double x : g.r) r_max = std::max(r_max, x);
  LeesEdwardsPicture pic;
  for (std::size_t k = 0; k < g.size(); ++k) {
    add(pic.primitive, {g.x[k], g.y[k]}, g.r[k], value[k], 0, k);
    if (g.x[k] + g.r[k] > L / 2 || g.x[k] - g.r[k] < -L / 2)
      add(pic.primitive, x_copy(cell, g.x[k], g.y[k]), g.r[k], value[k], 0, k);
  }
  const double reach = band * L + r_max;
  for (std::size_t k = 0; k < g.size(); ++k) {
    for (int side : {+1, -1}) {
      const bool in = side > 0 ? (g.y[k] < -L / 2 + reach && g.y[k] < 0) : (g.y[k] >= L / 2 - reach && g.y[k] > 0);
      if (!in) continue;
      const Point p = side > 0 ? image_above(cell, g.x[k], g.y[k]) : image_below(cell, g.x[k], g.y[k]);
      add(pic.images, p, g.r[k], value[k], side, k);
      if (p.x + g.r[k] > L / 2 || p.x - g.r[k] < -L / 2)
        add(pic.images, x_copy(cell, p.x, p.y), g.r[k], value[k], side, k);
    }
  }
  pic.edge_above = image_above(cell, -L / 2, -L / 4).x;
  pic.edge_below = image_below(cell, -L / 2, L / 4).x;
  return pic;
}

}  // namespace cdrheo::app
