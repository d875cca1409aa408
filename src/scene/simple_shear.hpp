#pragma once
// Simple shear in a Lees-Edwards cell with SLLOD dynamics, integrated by
// Contact Dynamics: the step of scene/contact_dynamics_step.hpp with
//   update_contacts   Verlet list rebuilt when its own criterion asks
//                     (grains put in spatial order, contacts in the parallel
//                     solver's stripe order), contact geometry, local
//                     Delassus blocks, biases (gap/dt + affine flow); the
//                     active contacts and mean overlap counted here, before
//                     the solve, with the warm-start impulses
//   free_flight       SLLOD term dv~_x = -gamma_dot v~_y dt, exact for a
//                     free flight (no gravity in the shear cell)
//   integrate         x += dt (v~ + gamma_dot y x_hat), wrap, offset
// and the energy ledger, if asked for, on both sides of the impulses. The
// observer's `start` sees the velocities the SLLOD work used.
//
// Under pressure control (ShearParams::pressure > 0) the cell also dilates
// affinely, u = gamma_dot y x_hat + eps_dot (x, y), at a rate set from the
// previous step's pressure: SLLOD with the dilation term (the free flight
// scales v~ by exp(-eps_dot dt), exactly), the affine approach eps_dot * d
// in every normal bias, positions and cell scaled by exp(eps_dot dt), and
// the impulses' work against the dilation (the p dA work) in affine_work.
// The time step is given as a strain increment h = dt * gamma_dot, so that
// changing gamma_dot changes nothing dimensionless; for gamma_dot a power of
// two the run is bit-identical after scaling (tests/unit/test_shear_physics.cpp).
#include <cstdint>
#include <vector>

#include "contact/contact_set.hpp"
#include "contact/verlet_list.hpp"
#include "core/grain_order.hpp"
#include "core/grains.hpp"
#include "core/lees_edwards.hpp"
#include "scene/contact_dynamics_step.hpp"

namespace cdrheo {

struct ShearParams {
  double gamma_dot = 1.0;
  double dstrain = 1e-3;     // h = dt * gamma_dot
  double mu = 0.0;
  double tol = 1e-4;         // NLGS relative tolerance
  int max_sweeps = 2000;
  double relax = 1.5;        // NLGS over-relaxation (bench/nlgs_bench: 2.7x fewer sweeps, 4x smaller error than 1.0)
  int anderson = 0;          // Anderson mixing depth of the NLGS impulses (0 = off; contact/nlgs.hpp)
  int anderson_period = 4;   // sweeps between mixes
  double skin = 0.14;        // Verlet skin, length units (0.1 <D>)
  unsigned threads = 1;      // NLGS threads; results are the same for any number
  // Pressure control, off at 0 (fixed volume). The cell dilates at the rate
  //   eps_dot = gamma_dot clamp(e(x) / pressure_strain, -b, b),  x = p_f / pressure,
  //   e(x) = x - 1 on [0.1, 4], 3 above, ln(10x) / sqrt(10x) - 0.9 below,
  // with p_f the step pressure averaged (exponentially) over the last
  // pressure_filter_strain and b = kPressureRateBound (docs/pressure_shear.md).
  // Linear where a steady run lives, so that its mean pressure is the
  // target (<eps_dot> = 0 sets <e(x)> = 0); the run layer counts window steps
  // off the linear part or at the bound, and distrusts a point whose mean
  // pressure they leave off the target. A
  // logarithmic error held N = 400 points at I = 0.001, whose pressures come
  // in bursts, at 0.7 and 2.8 times their targets; a linear part of [1/2, 2]
  // was left in the bursts of most quick points. Flat above, so that a burst
  // does not throw the cell open. Steep below: near jamming dln p / dln nu
  // grows like 1/I, the strain constant has to follow it (the study's
  // max(pressure_strain, pressure_strain_I / I)), and then a start only
  // 0.005 looser than the steady density, far below the target pressure,
  // would approach at under 1e-4 per strain in nu. Below 0.1 the error is
  // logarithmic with the gain of the inertial number p_f stands for,
  // sqrt(1/x) times the target's.
  // The filter matters: the feedback's work, -2 <p eps_dot> A, is a heat
  // sink in proportion to the covariance of p and eps_dot, and with a filter
  // of 0.01 strain it took T/p 16% low (N = 400, nu = 0.78, mu = 0;
  // tests/unit/test_pressure_shear.cpp); with 0.25-0.5 the steady values
  // agree.
  // The volume is held for the first pressure_hold_strain of a run, while
  // the flow develops out of the start: the first steps' collisions read as
  // a pressure many times the target and, fed back, had every run dilate at
  // the bound for its first 1.5 strains, far from a start near the steady
  // density (N = 400, I = 0.5 to 0.02). The filter starts with the feedback,
  // as a running mean until it has seen one filter strain.
  double pressure = 0.0;
  double pressure_strain = 20.0;
  double pressure_filter_strain = 0.5;
  double pressure_hold_strain = 1.0;
};

// The bound on the dilation rate, in units of gamma_dot: a start far looser
// than its target compresses by at most 10% in area per unit strain.
inline constexpr double kPressureRateBound = 0.05;

// Throws cdrheo::Error naming the first bad parameter.
void check_shear_params(const ShearParams& p);

// Whether the cell follows a target pressure (else its volume is fixed).
inline bool pressure_controlled(const ShearParams& p) { return p.pressure > 0; }

// What one step did, for diagnostics and the energy ledger: StepReport
// (active: P_n > 0 with the warm-start impulses, before the solve) and
struct ShearStepReport : StepReport {
  double mean_overlap = 0.0;     // mean of max(0, -gap) over the active contacts
  // Energy ledger (only when enabled): kinetic energy change
  //   dKE = sllod_work + affine_work - dissipated   (exact up to round-off)
  double sllod_work = 0.0;       // work of the SLLOD term over the step
  double affine_work = 0.0;      // work of impulses against the affine flow
  double dissipated = 0.0;       // -sum P.(u_free + u_end)/2
  bool feedback_clamped = false; // pressure control: the next step's feedback is off its linear part or at its bound
};

// The complete dynamical state between two steps (the run draws no random
// numbers after the packing), for checkpoints: continuing from it is
// bit-identical to never having stopped.
struct ShearState {
  std::int64_t steps = 0;
  double L = 0, offset = 0;
  double eps_dot = 0, p_filtered = 0;  // pressure control: next step's dilation rate, filtered pressure
  Grains grains;
  std::vector<std::uint32_t> ci, cj;  // contacts, for their warm-start impulses
  std::vector<double> pn, pt;
  std::vector<std::size_t> class_begin, phase_begin;  // the solver's schedule
  VerletList::State verlet;
};

class SimpleShear : public ContactDynamicsStep<SimpleShear, ShearStepReport> {
 public:
  SimpleShear(const ShearParams& p, Grains grains, LeesEdwardsCell cell);

  ShearState save_state() const;
  // Replaces the dynamical state; the parameters stay those of the constructor.
  void load_state(const ShearState& s);

  // The energy ledger of ShearStepReport: a cheap switch, off by default.
  void enable_energy(bool on) { want_energy_ = on; }

  const ShearParams& params() const { return p_; }
  // grains() holds them in the solver's spatial order, which changes at list
  // rebuilds (core/grain_order.hpp): follow a grain by its id, or take these.
  Grains grains_by_id() const { return in_id_order(g_); }
  const LeesEdwardsCell& cell() const { return cell_; }

  bool pressure_controlled() const { return cdrheo::pressure_controlled(p_); }
  // The dilation rate of the coming step, the pressure of the last one and
  // its filtered value (pressure control; all 0 at fixed volume; the step
  // pressure is measured only once the feedback reads it, after the hold).
  double dilation_rate() const { return eps_dot_; }
  double step_pressure() const { return p_step_; }
  double filtered_pressure() const { return p_filtered_; }

  double dt() const { return dt_; }
  double strain() const { return static_cast<double>(steps_) * p_.dstrain; }
  double packing_fraction() const;

 private:
  friend class ContactDynamicsStep<SimpleShear, ShearStepReport>;
  // The stages (scene/contact_dynamics_step.hpp).
  bool needs_rebuild() const { return verlet_.needs_rebuild(); }
  void rebuild_contacts();
  void contact_geometry();
  void free_flight();
  void before_warm_start();
  void after_solve();
  void integrate();

  std::vector<std::uint64_t> sort_grains();
  void contact_velocities(std::vector<double>& un, std::vector<double>& ut) const;
  void energy_ledger();
  void measure_step_pressure();
  void update_feedback();
  // Whether this step's pressure feeds the dilation (pressure control, past the hold).
  bool feedback_reads_pressure() const { return pressure_controlled() && steps_ >= hold_steps_; }
  // The affine part of a contact's normal velocity: shear, and dilation.
  double affine_normal_velocity(std::size_t k) const {
    const double shear = p_.gamma_dot * c_.dy[k] * c_.nx[k];
    return pressure_controlled() ? shear + eps_dot_ * c_.dist[k] : shear;
  }

  ShearParams p_;
  LeesEdwardsCell cell_;
  double dt_;
  bool want_energy_ = false;
  double eps_dot_ = 0.0, p_step_ = 0.0, p_filtered_ = 0.0;  // pressure control
  std::int64_t hold_steps_ = 0;  // steps of the hold (pressure control)
  double disk_area_ = 0.0;  // of all grains: the radii never change
  std::vector<double> un_free_, ut_free_, un_end_, ut_end_;
};

}  // namespace cdrheo
