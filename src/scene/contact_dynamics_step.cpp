#include "scene/contact_dynamics_step.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "base/error.hpp"

namespace cdrheo {

void check_solver_params(double mu, double tol, int max_sweeps, double relax, double skin, int anderson,
                         int anderson_period) {
  if (!(mu >= 0) || !std::isfinite(mu)) throw Error("friction coefficient mu must be >= 0");
  if (!(tol > 0)) throw Error("solver tolerance must be positive");
  if (max_sweeps < 1) throw Error("sweep cap must be at least 1");
  if (!(relax > 0 && relax < 2)) {
    std::ostringstream s;
    s << "over-relaxation " << relax << " is outside (0, 2)";
    throw Error(s.str());
  }
  if (!(skin > 0) || !std::isfinite(skin)) throw Error("Verlet skin must be positive");
  if (anderson < 0 || anderson > kMaxAndersonDepth)
    throw Error("Anderson mixing depth " + std::to_string(anderson) + " is outside 0.." +
                std::to_string(kMaxAndersonDepth));
  if (anderson_period < 1) throw Error("Anderson mixing period must be at least 1 sweep");
}

}  // namespace cdrheo
