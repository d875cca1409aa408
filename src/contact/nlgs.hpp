#pragma once
// Nonlinear Gauss-Seidel for hard disks (Moreau-Jean Contact Dynamics).
//
// For each contact the local problem is solved exactly: for disks the 2x2
// Delassus block is diagonal (W_nt = 0), so Signorini with gap anticipation
// fixes P_n, then Coulomb clamps P_t to [-mu P_n, mu P_n] (u = H v plus the
// bias, H v as defined in contact/contact_velocity.hpp):
//   u_n = (v_j - v_i).n + bias_n,        P_n <- max(0, P_n - u_n / W_nn)
//   u_t = (v_j - v_i).t - w_i r_i - w_j r_j + bias_t,
//                                        P_t <- clamp(P_t - u_t / W_tt, +-mu P_n)
// Convergence is relative, so the solver is invariant under a rescaling of
// all velocities and impulses (the hard-sphere invariance): it stops when
// sum |dP| <= tol * sum |P| over one sweep, and it reports the sweeps used and
// whether it hit the cap. mu = 0 is a separate instantiation with no
// tangential impulse and no rotation.
#include <vector>

#include "contact/anderson.hpp"
#include "contact/contact_set.hpp"
#include "core/grains.hpp"
#include "core/worker_pool.hpp"

namespace cdrheo {

struct SolverParams {
  double tol = 1e-4;     // relative impulse change per sweep
  int max_sweeps = 2000;
  double mu = 0.0;       // Coulomb friction coefficient
  double relax = 1.0;    // over-relaxation of the local update (1 = plain Gauss-Seidel)
  int anderson = 0;      // depth of Anderson mixing of the impulses between sweeps (0 = off)
  int anderson_period = 4;  // sweeps between mixes (the history takes one entry per mix)
};

// The deepest Anderson history accepted (the least squares grow as depth^2).
inline constexpr int kMaxAndersonDepth = 50;

struct SolveResult {
  int sweeps = 0;
  bool converged = true;
  double residual = 0.0;  // sum|dP| / sum|P| of the last sweep
};

// What the Anderson mixing keeps between solves, so that a step neither
// allocates nor page-faults its buffers anew (the history itself is
// cleared at the start of every solve).
struct SolverWorkspace {
  AndersonMixer mixer;
  std::vector<double> x_prev, x, f;
};

// Sets 1/W_nn (and 1/W_tt when friction is on) from the grains' masses.
void prepare_delassus(ContactSet& c, const Grains& g, bool friction);

// Applies the stored impulses to the velocities (warm start).
void apply_impulses(const ContactSet& c, Grains& g, bool friction);

// Runs sweeps until converged or the cap; velocities and impulses updated in
// place. With a pool and a stripe schedule in `c` (contact/stripes.hpp) the
// classes of each phase are swept by several threads; the result is the
// same bit for bit for any number of threads. With p.anderson > 0 the
// workspace (one of the call's own when none is given) holds the mixing.
SolveResult nlgs_solve(ContactSet& c, Grains& g, const SolverParams& p, WorkerPool* pool = nullptr,
                       SolverWorkspace* ws = nullptr);

}  // namespace cdrheo
