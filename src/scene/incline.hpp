#pragma once
// Flow down a rough incline (docs/conventions.md), integrated by Contact
// Dynamics. The frame is the incline's: x along the base (periodic, width
// Lx, PeriodicStrip), y normal to it; gravity g (sin theta, -cos theta).
// The base is a row of FIXED grains (inv_m = inv_I = 0, zero velocity)
// centred on y = 0: the solver needs no special case, an infinite mass takes
// no velocity change. No Lees-Edwards images and no SLLOD term: velocities
// are the plain lab-frame velocities of the incline frame.
//
// Units: lengths in the paper's units (<R> = 0.7, <D> = 1.4), g = 1 (|g| is
// a parameter, 1 by default), so time is in sqrt(length / g); the natural
// time sqrt(<D>/g) is 1.1832 of these units. The hard-disk dynamics has no
// other scale, so every dimensionless result is independent of g.
//
// The step is that of scene/contact_dynamics_step.hpp with
//   update_contacts  Verlet list rebuilt when its criterion or the look ahead
//                    asks (pairs of two fixed grains dropped, contacts from
//                    the top of the pile down), geometry, bias_n = gap/dt,
//                    bias_t = 0
//   free_flight      v += dt g for the mobile grains (exact: no other force)
//   integrate        x += dt v, wrap in x; the clock advances
// and the active contacts counted after the solve. The observer's `solved`
// sees the start-of-step positions, this step's impulses and the end-of-step
// velocities.
// mu = 0 takes the frictionless path: no tangential impulse, no rotation.
#include <cstdint>
#include <string>

#include "core/grains.hpp"
#include "core/material.hpp"
#include "core/periodic_strip.hpp"
#include "scene/contact_dynamics_step.hpp"

namespace cdrheo {

struct InclineParams {
  double theta_deg = 0.0;  // tilt of the base; gravity g (sin theta, -cos theta)
  double g = 1.0;          // |g|, length / time^2
  double dt = 2e-3;        // time step, sqrt(length/g)
  double mu = 0.0;         // Coulomb friction between grains (and with the base)
  double tol = 1e-4;       // NLGS relative tolerance
  int max_sweeps = 2000;
  double relax = 1.0;      // NLGS over-relaxation (1 = plain Gauss-Seidel)
  int anderson = 0;        // Anderson mixing depth of the NLGS impulses (0 = off; contact/nlgs.hpp)
  int anderson_period = 4; // sweeps between mixes
  double skin = 0.14;      // Verlet skin, length (0.1 <D>)
  int contact_order = 1;   // solver order: 1 top down, -1 bottom up, 0 pair keys
};

// Throws cdrheo::Error naming the first bad parameter.
void check_incline_params(const InclineParams& p);

// What one step did: StepReport, with the active contacts counted after the solve.
using InclineStepReport = StepReport;

class Incline : public ContactDynamicsStep<Incline> {
 public:
  // Grains with inv_m == 0 are fixed: they must also have inv_I == 0; their
  // velocities are set to zero. Positions are wrapped into the strip.
  Incline(const InclineParams& p, Grains grains, PeriodicStrip strip);

  // Tilts the base: gravity becomes g (sin theta, -cos theta).
  void set_angle_deg(double theta_deg);

  const InclineParams& params() const { return p_; }
  const PeriodicStrip& strip() const { return strip_; }
  bool fixed(std::size_t k) const { return g_.inv_m[k] == 0.0; }
  std::size_t n_fixed() const { return n_fixed_; }
  std::size_t n_mobile() const { return g_.size() - n_fixed_; }

  double dt() const { return p_.dt; }
  // Changes the time step from the next step on (the settling uses its own).
  void set_dt(double dt);
  void set_tol(double tol);
  double gx() const { return gx_; }
  double gy() const { return gy_; }
  double time() const { return time_; }  // sum of the steps' dt

  // Kinetic energy (translation, plus rotation when frictional) and flow
  // rate per unit width Q = sum_i pi r_i^2 v_x,i / Lx (area flux) of the
  // mobile grains.
  double kinetic_energy() const;
  double flow_rate() const;

 private:
  friend class ContactDynamicsStep<Incline>;
  // The stages (scene/contact_dynamics_step.hpp).
  bool needs_rebuild() const;
  void rebuild_contacts();
  void contact_geometry();
  void free_flight();
  void after_solve();
  void integrate();

  InclineParams p_;
  PeriodicStrip strip_;
  double gx_ = 0, gy_ = -1;
  std::size_t n_fixed_ = 0;
  double time_ = 0.0;
};

// ---- Building a pile ---------------------------------------------------------

struct PileOptions {
  double Lx_D = 20.0;          // strip width, mean diameters
  double H_D = 50.0;           // target height, mean diameters
  double nu_fill = 0.80;       // packing fraction that turns H into a grain count
  double insert_fraction = 0.30;  // packing fraction of the random insertion column
  double ke_rest = 1e-6;       // settled: KE per mobile grain < ke_rest * <m> g <D>
  double max_settle_time = 0;  // 0: automatic (50 free-fall times of the column)
  double settle_dt = 0;        // time step of the settling; 0: the run's dt
  // NLGS tolerance of the settling; 0: the run's. The rest test (KE below
  // ke_rest) needs a tighter solve than the flow: at tol 1e-3 a frictionless
  // 50 <D> pile keeps KE ~5e-6 per grain from solver noise and never rests.
  double settle_tol = 1e-4;
};

// A row of touching fixed grains centred on y = 0 spanning [0, Lx) exactly:
// n - 1 radii from the material's distribution, the last one closing the
// period (redrawn until it falls inside the distribution too). n = round(Lx / <D>).
Grains make_rough_base(double Lx, const Material& mat, Rng& rng);

struct PileInfo {
  std::size_t n_mobile = 0, n_fixed = 0;
  double Lx = 0;
  double column_height = 0;  // height of the insertion column, length
  double insert_mean_y = 0;  // mean centre height right after the insertion (from the seed alone)
  double settle_time = 0;    // time to rest under gravity normal to the base
  std::int64_t settle_steps = 0;
  double ke_final = 0;       // KE per mobile grain / (<m> g <D>) at rest
  double height = 0;         // top of the highest mobile grain after the settling, length
  double max_overlap = 0;    // largest overlap during the settling, length
};

// Base, random insertion of n mobile grains (seeded) in a dilute column above
// it, then Contact Dynamics at theta = 0 until the kinetic energy is tiny.
// Mobile grains are numbered from the top down (the NLGS sweep then carries
// the weight down the pile in one pass), the fixed grains last. Throws
// cdrheo::Error when the pile does not come to rest within the time limit.
Incline make_settled_pile(const PileOptions& opt, const InclineParams& params, const Material& mat,
                          std::uint64_t seed, PileInfo* info = nullptr);

// Number of mobile grains that make a layer of height H_D mean diameters at
// packing fraction nu_fill over a width Lx_D mean diameters.
std::size_t pile_grain_count(const PileOptions& opt, const Material& mat);

}  // namespace cdrheo
