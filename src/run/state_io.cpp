#include "run/state_io.hpp"

#include "base/error.hpp"

namespace cdrheo::app {

void finish_read_grains(Grains& g, const std::string& file, const std::string& group) {
  const std::size_t n = g.r.size();
  if (g.x.size() != n || g.y.size() != n || g.vx.size() != n || g.vy.size() != n || g.w.size() != n ||
      g.id.size() != n)
    throw Error("'" + file + "': grain arrays under " + group + " differ in length");
  for (auto* v : {&g.m, &g.inv_m, &g.inv_I}) v->assign(n, 0.0);
  set_mass_and_inertia(g);
}

}  // namespace cdrheo::app
