#include "scene/simple_shear.hpp"

#include <algorithm>
#include <cmath>

#include "base/error.hpp"
#include "contact/contact_velocity.hpp"
#include "contact/nlgs.hpp"
#include "contact/stripes.hpp"
#include "core/grain_order.hpp"
#include "core/material.hpp"

namespace cdrheo {

void check_shear_params(const ShearParams& p) {
  if (!(p.gamma_dot >= 1e-100 && p.gamma_dot <= 1e100))
    throw Error("gamma_dot = " + std::to_string(p.gamma_dot) +
                " is outside [1e-100, 1e100]: stresses scale as gamma_dot^2 and would overflow or underflow");
  if (!(p.dstrain > 0) || !std::isfinite(p.dstrain)) throw Error("strain step dt*gamma_dot must be positive");
  check_solver_params(p.mu, p.tol, p.max_sweeps, p.relax, p.skin, p.anderson, p.anderson_period);
  if (!(p.pressure >= 0) || !std::isfinite(p.pressure))
    throw Error("pressure must be >= 0 (0: fixed volume) and finite");
  if (!(p.pressure_strain > 0) || !std::isfinite(p.pressure_strain))
    throw Error("pressure feedback strain must be positive and finite");
  if (!(p.pressure_filter_strain > 0) || !std::isfinite(p.pressure_filter_strain))
    throw Error("pressure filter strain must be positive and finite");
  if (!(p.pressure_hold_strain >= 0) || !std::isfinite(p.pressure_hold_strain))
    throw Error("pressure hold strain must be >= 0 and finite");
}

namespace {

const ShearParams& checked(const ShearParams& p) {
  check_shear_params(p);
  return p;
}

}  // namespace

SimpleShear::SimpleShear(const ShearParams& p, Grains grains, LeesEdwardsCell cell)
    : ContactDynamicsStep(checked(p), std::move(grains), p.threads), p_(p), cell_(cell),
      dt_(p.dstrain / p.gamma_dot), disk_area_(total_disk_area(g_)) {
  if (!frictional()) std::fill(g_.w.begin(), g_.w.end(), 0.0);
  if (pressure_controlled()) hold_steps_ = std::llround(p.pressure_hold_strain / p.dstrain);
}

double SimpleShear::packing_fraction() const { return disk_area_ / cell_.area(); }

ShearState SimpleShear::save_state() const {
  return {steps_, cell_.L(), cell_.offset(), eps_dot_, p_filtered_, g_, c_.i, c_.j, c_.pn, c_.pt, c_.class_begin, c_.phase_begin,
          verlet_.state()};
}

void SimpleShear::load_state(const ShearState& s) {
  // Under pressure control the cell's side is part of the state.
  if (s.grains.size() != g_.size() || (!pressure_controlled() && s.L != cell_.L()) || !(s.L > 0))
    throw Error("checkpoint holds " + std::to_string(s.grains.size()) + " grains in a cell of side " +
                std::to_string(s.L) + ", not this run's");
  steps_ = s.steps;
  cell_ = LeesEdwardsCell(s.L);
  cell_.set_offset(s.offset);
  eps_dot_ = s.eps_dot;
  p_filtered_ = s.p_filtered;
  g_ = s.grains;
  set_mass_and_inertia(g_);
  disk_area_ = total_disk_area(g_);
  c_ = ContactSet{};
  c_.resize(s.ci.size());
  c_.i = s.ci;
  c_.j = s.cj;
  c_.pn = s.pn;
  c_.pt = s.pt;
  c_.class_begin = s.class_begin;
  c_.phase_begin = s.phase_begin;
  prepare_delassus(c_, g_, frictional());
  verlet_.restore(s.verlet);
}

// Grains in spatial order first (rows nested in the solver's stripes, see
// core/grain_order.hpp), then the new pair list; impulses of pairs that
// persist carry over (warm start); then the contacts are put in the parallel
// solver's stripe order. Inside a stripe class the contacts go by the ids of
// their grains, which are random in space (the packing's insertion order):
// at mu = 0.4 this Gauss-Seidel order needed about 30% fewer sweeps than the
// row-by-row order of the sorted grains (bench, N = 2500, nu = 0.8), and a
// class's grains still sit together in memory.
void SimpleShear::rebuild_contacts() {
  std::vector<std::uint64_t> old_keys = sort_grains();
  verlet_.build(g_, cell_);
  std::vector<std::pair<std::uint64_t, std::size_t>> old(c_.size());
  for (std::size_t k = 0; k < c_.size(); ++k) old[k] = {old_keys[k], k};
  std::sort(old.begin(), old.end());
  std::vector<std::pair<std::uint64_t, std::uint64_t>> by_id;  // (id pair, index pair)
  by_id.reserve(verlet_.pairs().size());
  for (const std::uint64_t key : verlet_.pairs()) {
    const std::uint64_t a = g_.id[key >> 32], b = g_.id[key & 0xffffffffu];
    by_id.push_back({a < b ? (a << 32) | b : (b << 32) | a, key});
  }
  std::sort(by_id.begin(), by_id.end());
  ContactSet fresh;
  fresh.resize(by_id.size());
  for (std::size_t k = 0; k < by_id.size(); ++k) {
    const std::uint64_t key = by_id[k].second;
    fresh.i[k] = static_cast<std::uint32_t>(key >> 32);
    fresh.j[k] = static_cast<std::uint32_t>(key & 0xffffffffu);
    fresh.pn[k] = fresh.pt[k] = 0.0;
    const auto o = std::lower_bound(old.begin(), old.end(), std::pair<std::uint64_t, std::size_t>{key, 0});
    if (o != old.end() && o->first == key) {
      fresh.pn[k] = c_.pn[o->second];
      fresh.pt[k] = c_.pt[o->second];
    }
  }
  c_ = std::move(fresh);
  prepare_delassus(c_, g_, frictional());
  schedule_by_stripes(c_, g_, cell_.L(), verlet_.cutoff());
}

// Puts the grains in spatial order and returns the pair key (lower index
// first, in the new order) of every current contact. Swapping i and j
// flips n and t together, which leaves P_n and P_t as they are.
std::vector<std::uint64_t> SimpleShear::sort_grains() {
  const double L = cell_.L(), cutoff = verlet_.cutoff_for(g_);
  const int cols = std::max(1, static_cast<int>(std::floor(L / cutoff)));
  const int S = stripe_count(L, cutoff);
  const int rows = S > 0 ? S * std::max(1, static_cast<int>(std::floor(L / S / cutoff))) : cols;
  const std::vector<std::uint32_t> order = spatial_order(g_, {-L / 2, -L / 2, L, L, rows, cols});
  std::vector<std::uint32_t> place(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) place[order[k]] = static_cast<std::uint32_t>(k);
  permute_grains(g_, order);
  std::vector<std::uint64_t> keys(c_.size());
  for (std::size_t k = 0; k < c_.size(); ++k) {
    const std::uint64_t a = place[c_.i[k]], b = place[c_.j[k]];
    keys[k] = a < b ? (a << 32) | b : (b << 32) | a;
  }
  return keys;
}

void SimpleShear::contact_geometry() {
  const double gd = p_.gamma_dot;
  const double inv_dt = 1.0 / dt_;
  const bool fr = frictional();
  const bool pc = pressure_controlled();
  const double eps = eps_dot_;
  double min_gap = 0.0, overlap_sum = 0.0;
  std::size_t active = 0;
  for (std::size_t k = 0; k < c_.size(); ++k) {
    const auto a = c_.i[k], b = c_.j[k];
    const Separation s = cell_.separation(g_.x[a], g_.y[a], g_.x[b], g_.y[b]);
    const double d = std::sqrt(s.dx * s.dx + s.dy * s.dy);
    const double nx = s.dx / d, ny = s.dy / d;
    const double gap = d - g_.r[a] - g_.r[b];
    c_.nx[k] = nx;
    c_.ny[k] = ny;
    c_.dist[k] = d;
    c_.gap[k] = gap;
    c_.dy[k] = s.dy;
    // Relative affine velocity of j's image: gamma_dot * dy * x_hat; the
    // streaming rotation -gamma_dot/2 of both disks adds gamma_dot (r_i+r_j)/2 along t.
    c_.bias_n[k] = gap * inv_dt + gd * s.dy * nx;
    if (pc) c_.bias_n[k] += eps * d;  // the dilation's approach (or separation) of the pair
    if (fr) c_.bias_t[k] = -gd * s.dy * ny + 0.5 * gd * (g_.r[a] + g_.r[b]);
    min_gap = std::min(min_gap, gap);
    if (c_.pn[k] > 0) {
      ++active;
      overlap_sum += std::max(0.0, -gap);
    }
  }
  last_.min_gap = min_gap;
  last_.mean_overlap = active ? overlap_sum / static_cast<double>(active) : 0.0;
  last_.contacts = c_.size();
  last_.active = active;
}

// dv~_x = -gamma_dot v~_y dt and, under pressure control, dv~ = -eps_dot v~ dt:
// v~_y e, (v~_x - h v~_y) e with e = exp(-eps_dot dt) solve both exactly.
void SimpleShear::free_flight() {
  const double h = p_.dstrain;
  const bool pc = pressure_controlled();
  const double e = pc ? std::exp(-eps_dot_ * dt_) : 1.0;
  if (want_energy_) {
    double w = 0.0;
    for (std::size_t k = 0; k < g_.size(); ++k) {
      const double vx = g_.vx[k], vy = g_.vy[k];
      const double vx_new = pc ? (vx - h * vy) * e : vx - h * vy;
      const double vy_new = pc ? vy * e : vy;
      w += 0.5 * g_.m[k] * (vx_new * vx_new - vx * vx);
      if (pc) w += 0.5 * g_.m[k] * (vy_new * vy_new - vy * vy);
    }
    last_.sllod_work = w;
  }
  if (!pc) {
    for (std::size_t k = 0; k < g_.size(); ++k) g_.vx[k] -= h * g_.vy[k];
    return;
  }
  for (std::size_t k = 0; k < g_.size(); ++k) {
    g_.vx[k] = (g_.vx[k] - h * g_.vy[k]) * e;
    g_.vy[k] *= e;
  }
}

void SimpleShear::integrate() {
  const double h = p_.dstrain;
  for (std::size_t k = 0; k < g_.size(); ++k) {
    g_.x[k] += dt_ * g_.vx[k] + h * g_.y[k];
    g_.y[k] += dt_ * g_.vy[k];
  }
  cell_.shear_by(h);
  double affine_motion = h;  // relative to a pair's separation, for the Verlet list
  if (pressure_controlled()) {
    // The dilation about the centre: a pair's separation changes by |s - 1| of itself.
    const double s = std::exp(eps_dot_ * dt_);
    for (std::size_t k = 0; k < g_.size(); ++k) {
      g_.x[k] *= s;
      g_.y[k] *= s;
    }
    cell_.dilate_by(s);
    affine_motion = std::abs(h) + std::abs(s - 1.0);
  }
  for (std::size_t k = 0; k < g_.size(); ++k) cell_.wrap(g_.x[k], g_.y[k]);
  verlet_.note_step(g_, dt_, affine_motion);
  if (pressure_controlled()) update_feedback();
}

// The next step's dilation rate from this step's pressure (ShearParams).
void SimpleShear::update_feedback() {
  const std::int64_t n = steps_ - hold_steps_;  // feedback steps before this one
  if (n < 0) {  // the hold
    last_.feedback_clamped = false;
    eps_dot_ = 0.0;
    return;
  }
  const double keep = std::min(std::exp(-p_.dstrain / p_.pressure_filter_strain), n / (n + 1.0));
  p_filtered_ = keep * p_filtered_ + (1.0 - keep) * p_step_;
  const double x = p_filtered_ / p_.pressure;
  // Linear on [0.1, 4], flat above, steep below (ShearParams); -inf before any contact.
  const double error = x >= 0.1 ? std::min(x - 1.0, 3.0) : (x > 0 ? std::log(10 * x) / std::sqrt(10 * x) - 0.9 : -HUGE_VAL);
  const double rate = error / p_.pressure_strain;
  last_.feedback_clamped = x < 0.1 || x > 4.0 || std::abs(rate) > kPressureRateBound;
  eps_dot_ = p_.gamma_dot * std::clamp(rate, -kPressureRateBound, kPressureRateBound);
}

// The energy ledger's two looks at the contact velocities: after the free
// flight, and at the end of the step.
void SimpleShear::before_warm_start() {
  if (want_energy_) contact_velocities(un_free_, ut_free_);
}

void SimpleShear::after_solve() {
  if (feedback_reads_pressure()) measure_step_pressure();
  if (want_energy_) energy_ledger();
}

// p = (sum m v~^2 + sum d P_n / dt) / (2A), the trace of measure/mechanics'
// stress over 2 (a tangential impulse does no work on the trace), with the
// velocities after the solve: the signal of the pressure feedback.
void SimpleShear::measure_step_pressure() {
  double kin = 0.0, con = 0.0;
  for (std::size_t k = 0; k < g_.size(); ++k) kin += g_.m[k] * (g_.vx[k] * g_.vx[k] + g_.vy[k] * g_.vy[k]);
  for (std::size_t k = 0; k < c_.size(); ++k) con += c_.dist[k] * c_.pn[k];
  p_step_ = (kin + con / dt_) / (2.0 * cell_.area());
}

// Relative velocities at each contact, affine and streaming parts included.
void SimpleShear::contact_velocities(std::vector<double>& un, std::vector<double>& ut) const {
  un.resize(c_.size());
  ut.resize(c_.size());
  const bool fr = frictional();
  for (std::size_t k = 0; k < c_.size(); ++k) {
    const auto a = c_.i[k], b = c_.j[k];
    const RelativeVelocity u = relative_velocity(g_, a, b, c_.nx[k], c_.ny[k]);
    un[k] = u.normal() + affine_normal_velocity(k);
    ut[k] = fr ? u.tangential(g_.w[a], g_.r[a], g_.w[b], g_.r[b]) + c_.bias_t[k] : 0.0;
  }
}

// dKE over the impulse phase = sum P.(w_free + w_end)/2 with w the peculiar
// relative velocity; splitting u = w + affine gives the two terms below.
void SimpleShear::energy_ledger() {
  contact_velocities(un_end_, ut_end_);
  const bool fr = frictional();
  double diss = 0.0, aff = 0.0;
  for (std::size_t k = 0; k < c_.size(); ++k) {
    const double an = affine_normal_velocity(k);
    diss -= c_.pn[k] * 0.5 * (un_free_[k] + un_end_[k]);
    aff -= c_.pn[k] * an;
    if (fr) {
      diss -= c_.pt[k] * 0.5 * (ut_free_[k] + ut_end_[k]);
      aff -= c_.pt[k] * c_.bias_t[k];
    }
  }
  last_.dissipated = diss;
  last_.affine_work = aff;
}

}  // namespace cdrheo
