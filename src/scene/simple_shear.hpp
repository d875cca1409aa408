#pragma once
// Simple shear in a Lees-Edwards cell with SLLOD dynamics, integrated by
// Contact Dynamics. One step, as named stages (Box2D style):
//   1. update_contacts   Verlet list (rebuilt when needed), contact geometry,
//                        local Delassus blocks, biases (gap/dt + affine flow)
//   2. free_flight       SLLOD term dv~_x = -gamma_dot v~_y dt, exact for a
//                        free flight (no gravity in the shear cell)
//   3. warm_start        apply last step's impulses of persisting contacts
//   4. solve             NLGS to the relative tolerance, sweeps counted
//   5. integrate         x += dt (v~ + gamma_dot y x_hat), wrap, offset
//   6. observe           the energy ledger if asked for; the observer
//                        (scene/step_observer.hpp) at the start and after the solve
// The time step is given as a strain increment h = dt * gamma_dot, so that
// changing gamma_dot changes nothing dimensionless; for gamma_dot a power of
// two the run is bit-identical after scaling (tests/unit/test_shear_physics.cpp).
#include <cstdint>
#include <memory>

#include "contact/contact_set.hpp"
#include "contact/nlgs.hpp"
#include "contact/verlet_list.hpp"
#include "core/grain_order.hpp"
#include "core/grains.hpp"
#include "core/lees_edwards.hpp"
#include "core/worker_pool.hpp"
#include "scene/step_observer.hpp"

namespace cdrheo {

struct ShearParams {
  double gamma_dot = 1.0;
  double dstrain = 1e-3;     // h = dt * gamma_dot
  double mu = 0.0;
  double tol = 1e-4;         // NLGS relative tolerance
  int max_sweeps = 2000;
  double relax = 1.5;        // NLGS over-relaxation (bench/nlgs_bench: 2.7x fewer sweeps, 4x smaller error than 1.0)
  double skin = 0.14;        // Verlet skin, length units (0.1 <D>)
  unsigned threads = 1;      // NLGS threads; results are the same for any number
};

// What one step did, for diagnostics and the energy ledger.
struct StepReport {
  int sweeps = 0;
  bool converged = true;
  double residual = 0.0;
  double min_gap = 0.0;          // most negative gap at the start of the step
  double mean_overlap = 0.0;     // mean of max(0, -gap) over contacts carrying an impulse
  std::size_t contacts = 0;      // pairs in the solver
  std::size_t active = 0;        // with P_n > 0
  // Energy ledger (only when enabled): kinetic energy change
  //   dKE = sllod_work + affine_work - dissipated   (exact up to round-off)
  double sllod_work = 0.0;       // work of the SLLOD term over the step
  double affine_work = 0.0;      // work of impulses against the affine flow
  double dissipated = 0.0;       // -sum P.(u_free + u_end)/2
};

// The complete dynamical state between two steps (the run draws no random
// numbers after the packing), for checkpoints: continuing from it is
// bit-identical to never having stopped.
struct ShearState {
  std::int64_t steps = 0;
  double L = 0, offset = 0;
  Grains grains;
  std::vector<std::uint32_t> ci, cj;  // contacts, for their warm-start impulses
  std::vector<double> pn, pt;
  std::vector<std::size_t> class_begin, phase_begin;  // the solver's schedule
  VerletList::State verlet;
};

class SimpleShear {
 public:
  SimpleShear(const ShearParams& p, Grains grains, LeesEdwardsCell cell);

  void step();

  ShearState save_state() const;
  // Replaces the dynamical state; the parameters stay those of the constructor.
  void load_state(const ShearState& s);

  // The energy ledger of StepReport: a cheap switch, off by default.
  void enable_energy(bool on) { want_energy_ = on; }
  // Called at the start of every step and after its solve (empty: none).
  void set_observer(StepObserver<SimpleShear> obs) { observer_ = std::move(obs); }

  const ShearParams& params() const { return p_; }
  // The grains in the solver's spatial order, which changes at list rebuilds
  // (core/grain_order.hpp): follow a grain by its id, or take grains_by_id().
  const Grains& grains() const { return g_; }
  Grains grains_by_id() const { return in_id_order(g_); }
  Grains& grains_mut() { return g_; }
  const ContactSet& contacts() const { return c_; }
  const LeesEdwardsCell& cell() const { return cell_; }
  const VerletList& verlet() const { return verlet_; }
  const StepReport& last() const { return last_; }
  bool frictional() const { return p_.mu > 0; }

  double dt() const { return dt_; }
  std::int64_t steps() const { return steps_; }
  double strain() const { return static_cast<double>(steps_) * p_.dstrain; }
  double packing_fraction() const;

 private:
  void update_contacts();
  void rebuild_contacts();
  std::vector<std::uint64_t> sort_grains();
  void contact_geometry();
  void free_flight();
  void solve();
  void integrate();
  void contact_velocities(std::vector<double>& un, std::vector<double>& ut) const;
  void energy_ledger();

  ShearParams p_;
  std::shared_ptr<WorkerPool> pool_;  // shared by copies of a scene
  Grains g_;
  LeesEdwardsCell cell_;
  VerletList verlet_;
  ContactSet c_;
  SolverParams solver_;
  double dt_;
  std::int64_t steps_ = 0;
  bool want_energy_ = false;
  StepObserver<SimpleShear> observer_;
  StepReport last_;
  std::vector<double> un_free_, ut_free_, un_end_, ut_end_;
};

}  // namespace cdrheo
