#include "run/shear_point.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "run/checkpoint.hpp"
#include "io/progress.hpp"
#include "run/point_keys.hpp"
#include "run/relaxation_window.hpp"
#include "run/solver_trust.hpp"
#include "base/cpu_clock.hpp"
#include "base/error.hpp"
#include "base/format.hpp"
#include "measure/batch_means.hpp"
#include "measure/block_average.hpp"
#include "measure/statistics.hpp"
#include "scene/packing.hpp"

namespace cdrheo::app {

namespace {

using Clock = std::chrono::steady_clock;

// Stretches of a run whose window is set in relaxation strains: each at
// least 25% longer than the last, so a few reach any max_strain in practice.
constexpr int kMaxStretches = 12;

// Pressure control: the largest difference between the packing fractions of
// the window's two halves, in their combined batch-means errors, of a
// settled run. The halves' errors miss part of nu's slow fluctuations: over
// 18 settled runs (N = 400, I = 0.05-0.2, window [4, 12]) that difference
// had an rms of 1.33 errors, so a flag at 3 distrusted one settled run in
// 20; at 4, three of its own SDs, none. A cell still compressing shows 5.7
// (tests/unit/test_pressure_shear.cpp); docs/pressure_shear.md. A point of
// replicas is tested on their combined drift (store/shear_sweep.cpp).
constexpr double kMaxDriftZ = 4.0;

// Pressure control: the largest distance of the window's mean pressure from
// the target, in its batch-means error. Where the filtered pressure stays on
// the feedback's linear part the mean is the target; excursions off it (a
// burst above 4 p0, a quiet stretch below p0 / 10, the rate bound) shift
// the mean by what they leave uncorrected, and this measures that shift
// directly. The loop holds the mean tighter than its error (the paper
// study's 13 trusted controlled points: |z| <= 0.6), so 4 errors flags
// only a shift well beyond the error of the point's inertial number.
constexpr double kMaxPressureZ = 4.0;

// Mean and batch-means error of x over the rows with strain in [lo, hi].
measure::MeanError steady_between(const std::vector<double>& strain, const std::vector<double>& x, double lo,
                                  double hi) {
  return measure::batch_means(measure::slice_by(strain, x, lo, hi));
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

std::vector<double> row_packing_fractions(const ShearPoint& pt, const ShearSeries& s) {
  if (pressure_controlled(pt.shear)) return s.nu;
  return std::vector<double>(s.rows(), pt.nu);
}

double window_packing_fraction(const ShearPoint& pt, const ShearSeries& s, double lo, double hi) {
  if (!pressure_controlled(pt.shear)) return pt.nu;
  const std::vector<double> nu = measure::slice_by(s.strain, s.nu, lo, hi);
  if (nu.empty()) throw Error("no series row in the strain window [" + fmt(lo) + ", " + fmt(hi) + "]");
  return measure::mean(nu);
}

ShearInvariants shear_invariants(const ShearPoint& pt, const ShearSeries& s) {
  ShearInvariants v;
  const double gd = pt.shear.gamma_dot;
  const double gd2 = gd * gd;
  for (std::size_t k = 0; k < s.rows(); ++k) {
    v.p_gd2.push_back(s.p[k] / gd2);
    v.s_gd2.push_back(s.sigma[k] / gd2);
    v.T_gd2.push_back(s.T[k] / gd2);
    v.s_p.push_back(s.sigma[k] / s.p[k]);
    v.gd_sqrtT.push_back(gd / std::sqrt(s.T[k]));
    v.T_p.push_back(s.T[k] / s.p[k]);
  }
  return v;
}

namespace {
constexpr double kGrainDensity = 4.0 / std::numbers::pi;  // areal mass density of a grain (mass pi R^2 rho = 4 R^2)
}  // namespace

measure::MeanError inertial_number(const measure::MeanError& p_over_gd2, double mean_diameter) {
  const double I = mean_diameter * std::sqrt(kGrainDensity / p_over_gd2.mean);
  return {I, 0.5 * I * p_over_gd2.error / p_over_gd2.mean, p_over_gd2.n, p_over_gd2.block_size};
}

double prescribed_inertial_number(const ShearPoint& pt) {
  return pt.shear.gamma_dot * pt.material.mean_diameter() * std::sqrt(kGrainDensity / pt.shear.pressure);
}

double nu_drift_z(const ShearPointResult& r) {
  return pressure_controlled(r.point.shear) ? r.nu_drift.mean / r.nu_drift.error : 0.0;
}

double pressure_z(const ShearPointResult& r) {
  if (!pressure_controlled(r.point.shear)) return 0.0;
  const ShearPoint& pt = r.point;
  const measure::MeanError& p = r.steady.at("p_over_gd2");
  return (p.mean - pt.shear.pressure / (pt.shear.gamma_dot * pt.shear.gamma_dot)) / p.error;
}

double pressure_at_inertial_number(double I, double gamma_dot, double mean_diameter) {
  const double x = gamma_dot * mean_diameter / I;
  return kGrainDensity * x * x;
}

namespace {

void check(const ShearPoint& pt) {
  if (!(pt.strain > 0) || !std::isfinite(pt.strain)) throw Error("total strain must be positive");
  if (!(pt.avg_from >= 0 && pt.avg_from < pt.strain))
    throw Error("averaging window start " + std::to_string(pt.avg_from) + " must lie in [0, strain)");
  if (pt.sample_every < 1) throw Error("sample interval must be at least one step");
  if (!(pt.transient_relaxations >= 0 && pt.window_relaxations >= 0))
    throw Error("relaxation strain counts of the window must not be negative");
  if (relaxation_window_on(pt) && !(pt.max_strain >= pt.strain && std::isfinite(pt.max_strain)))
    throw Error("a window in relaxation strains needs a maximum strain of at least the strain " + std::to_string(pt.strain));
  const double longest = relaxation_window_on(pt) ? pt.max_strain : pt.strain;
  if (longest / pt.shear.dstrain > 1e9) throw Error("more than 1e9 steps requested: increase the strain step");
  if (const ShearPoint* from = pt.start_from.get()) {
    // At fixed volume the start would set the density: only the dilating cell can take another run's state.
    if (!pressure_controlled(pt.shear)) throw Error("only a pressure-controlled run continues another run");
    if (from->snapshots < 1) throw Error("the run a point continues must keep its final configuration (snapshots >= 1)");
    if (from->n != pt.n || from->material.mean_radius != pt.material.mean_radius ||
        from->material.relative_width != pt.material.relative_width)
      throw Error("a continued run needs the grains of the run it continues (N and the radius distribution)");
  }
}

}  // namespace

std::string distrust_reason(const ShearPointResult& r) {
  const std::string solver = solver_distrust_reason(r.capped_fraction, r.max_overlap_over_D);
  if (!solver.empty()) return solver;
  // A point sits at its inertial number when its mean pressure is the
  // target's; steps off the feedback's linear part (scene/simple_shear.hpp)
  // are harmless when they leave that mean in place.
  if (const double z = pressure_z(r); std::abs(z) > kMaxPressureZ)
    return "mean pressure off its target by " + fmt("%.2g", z) +
           " errors, the feedback off its linear part on " + std::to_string(r.feedback_clamped_steps) +
           " steps of the window (the pressure had not settled, or comes in bursts)";
  // The cell still moving: the window began before the feedback settled.
  if (const double z = nu_drift_z(r); std::abs(z) > kMaxDriftZ)
    return "packing fraction drifting over the window (halves differ by " + fmt("%.2g", z) +
           " errors): the pressure feedback had not settled; start the window later";
  if (!r.window_short) return solver;
  return "window of " + fmt("%.3g", (r.window_to - r.window_from) / r.relaxation_strain) +
         " relaxation strains, fewer than asked, at the maximum strain";
}

namespace {

void check_control(const ShearPoint& pt, const RunControl& ctl) {
  if (pt.start_from && !ctl.start) throw Error("a continued run needs the final configuration of the run it continues");
  if (ctl.start && !pt.start_from && !ctl.checkpoint.empty())
    throw Error("a run from a given start configuration takes no checkpoint (its key does not name the start)");
  if (ctl.start && ctl.start->grains.size() != pt.n)
    throw Error("start configuration holds " + std::to_string(ctl.start->grains.size()) + " grains, not " +
                std::to_string(pt.n));
}

// The start: the given configuration, or a fresh packing from the seed.
Packing start_packing(const ShearPoint& pt, const RunControl& ctl) {
  if (!ctl.start) return make_packing(pt.n, pt.nu, pt.material, pt.seed);
  Packing pk;
  pk.grains = ctl.start->grains;
  pk.cell = ctl.start->cell;
  return pk;
}

// What the stepping loop keeps besides the scene and the sampler; a
// checkpoint carries it across a restart.
struct Tally {
  std::int64_t capped = 0;
  double worst = 0.0, wall_before = 0.0;
};

// One stretch of the run: from wherever the scene is (0, a checkpoint's step
// or the end of the previous stretch) to strain `to`, taking the snapshots
// evenly over [snap_from, to], writing checkpoints every checkpoint_seconds
// and at stop_after_strain (then throws Stopped). Nothing when the scene is
// already past `to` (a resumed run replaying its earlier stretches).
void step_to(double to, double snap_from, SimpleShear& sim, ShearSampler& sampler, const ShearPoint& pt,
             const RunControl& ctl, const std::string& key, const std::string& label, bool quiet, Tally& tally,
             ShearPointResult& r) {
  const auto steps = static_cast<std::int64_t>(std::llround(to / pt.shear.dstrain));
  if (sim.steps() >= steps) return;
  const auto t0 = Clock::now();
  auto last_checkpoint = t0;
  auto checkpoint = [&] {
    save_checkpoint(ctl.checkpoint, {key, sim.save_state(), sampler.state(), tally.capped, tally.worst,
                                     tally.wall_before + seconds_since(t0), r.packing_seconds, r.snapshots});
  };
  Progress progress(label, to, quiet);
  // Snapshots of an earlier stretch are replaced by this one's.
  std::erase_if(r.snapshots, [&](const Snapshot& sn) { return sn.strain < snap_from - 0.5 * pt.shear.dstrain; });
  std::vector<std::int64_t> snap_steps;
  for (int k = 1; k <= pt.snapshots; ++k)
    snap_steps.push_back(std::llround((snap_from + k * (to - snap_from) / pt.snapshots) / pt.shear.dstrain));
  std::size_t next_snap = r.snapshots.size();
  while (sim.steps() < steps) {
    sim.step();
    sampler.after_step();
    if (next_snap < snap_steps.size() && sim.steps() >= snap_steps[next_snap]) {
      r.snapshots.push_back({sim.strain(), sim.cell(), sim.grains_by_id()});
      ++next_snap;
    }
    tally.capped += sim.last().converged ? 0 : 1;
    tally.worst = std::max(tally.worst, -sim.last().min_gap);
    if ((sim.steps() & 255) == 0) progress.update(sim.strain());
    if (!ctl.checkpoint.empty() && sampler.at_row_boundary() && sim.steps() < steps) {
      const bool stop = sim.strain() >= ctl.stop_after_strain - 0.5 * pt.shear.dstrain;
      if (stop || std::chrono::duration<double>(Clock::now() - last_checkpoint).count() >= ctl.checkpoint_seconds) {
        checkpoint();
        last_checkpoint = Clock::now();
      }
      if (stop) throw Stopped("stopped at strain " + std::to_string(sim.strain()) + " as asked; checkpoint in '" +
                              ctl.checkpoint + "'");
    }
  }
  progress.update(sim.strain());
  progress.finish();
  tally.wall_before += seconds_since(t0);
}

// The fixed window, or the stretches a window in relaxation strains needs
// (run/relaxation_window.hpp). The decisions read only the series rows up
// to each stretch's end, so a run resumed from a checkpoint makes them again
// alike. Returns the window of the last stretch.
ShearWindow run_stretches(SimpleShear& sim, ShearSampler& sampler, const ShearPoint& pt, const RunControl& ctl,
                          const std::string& key, const std::string& label, bool quiet, Tally& tally,
                          ShearPointResult& r) {
  ShearWindow w{pt.avg_from, pt.strain};
  step_to(w.to, w.from, sim, sampler, pt, ctl, key, label, quiet, tally, r);
  for (int pass = 1; pass < kMaxStretches; ++pass) {
    const ShearWindow next = next_window(pt, sampler.series(), w);
    if (next == w) break;
    step_to(next.to, std::max(next.from, w.to), sim, sampler, pt, ctl, key, label, quiet, tally, r);
    w = next;
  }
  return w;
}

// Diagnostics of the whole run from the tally and the series: capped
// fraction, overlaps, the energy ledger's closures; alpha row by row.
void diagnose(const ShearSampler& sampler, const Tally& tally, ShearPointResult& r) {
  const ShearPoint& pt = r.point;
  r.capped_fraction = r.steps ? static_cast<double>(tally.capped) / r.steps : 0.0;
  r.max_overlap_over_D = tally.worst / pt.material.mean_diameter();
  r.series = sampler.series();
  const ShearSeries& s = r.series;
  for (double m : s.mean_overlap) r.mean_overlap_over_D += m;
  if (s.rows()) r.mean_overlap_over_D /= static_cast<double>(s.rows()) * pt.material.mean_diameter();
  r.alpha = alpha_series(s, pt.shear.gamma_dot, row_packing_fractions(pt, s), pt.material.mean_radius);
  if (pt.energy && s.rows() > 0) {
    const double dke = s.ke.back() - sampler.initial_ke();
    const double in = s.e_injected.back(), diss = s.e_dissipated.back(), st = s.e_stress.back();
    r.energy_closure = (in - diss - dke) / in;
    r.stress_closure = (st - diss - dke) / st;
  }
}

// Steady means over the window, with batch-means errors (measure/batch_means.hpp).
void steady_averages(ShearPointResult& r) {
  const ShearPoint& pt = r.point;
  const ShearSeries& s = r.series;
  const std::size_t in_window = measure::slice_by(s.strain, s.strain, r.window_from, r.window_to).size();
  if (in_window < 2)
    throw Error("the steady window [" + std::to_string(r.window_from) + ", " + std::to_string(r.window_to) + "] holds " +
                std::to_string(in_window) + " series rows: lengthen --strain, lower --avg-from or --sample-every, or refine --dstrain");
  const ShearInvariants v = shear_invariants(pt, s);
  auto steady = [&](const std::vector<double>& x) { return steady_between(s.strain, x, r.window_from, r.window_to); };
  r.steady["p_over_gd2"] = steady(v.p_gd2);
  r.steady["sigma_over_gd2"] = steady(v.s_gd2);
  r.steady["T_over_gd2"] = steady(v.T_gd2);
  r.steady["sigma_over_p"] = steady(v.s_p);
  r.steady["gd_over_sqrtT"] = steady(v.gd_sqrtT);
  r.steady["T_over_p"] = steady(v.T_p);
  r.steady["N1"] = steady(s.n1);
  r.steady["alpha"] = steady(r.alpha);
  r.steady["inertial_number"] = inertial_number(r.steady["p_over_gd2"], pt.material.mean_diameter());
  r.steady["sweeps"] = steady(s.sweeps_mean);
  if (pressure_controlled(pt.shear)) r.steady["nu"] = steady(s.nu);
  if (!(r.steady["p_over_gd2"].mean > 0))
    throw Error("no stress developed at packing fraction " + std::to_string(pt.nu) +
                ": the grains never touched (simple shear needs a dense packing)");
  for (const auto& [name, me] : r.steady)
    if (!std::isfinite(me.mean)) throw Error("steady " + name + " is not finite at nu = " + std::to_string(pt.nu));
  if (pressure_controlled(pt.shear)) {
    for (const double c : measure::slice_by(s.strain, s.feedback_clamped, r.window_from, r.window_to))
      r.feedback_clamped_steps += static_cast<std::int64_t>(c);
    const double mid = 0.5 * (r.window_from + r.window_to);
    const measure::MeanError a = steady_between(s.strain, s.nu, r.window_from, mid);
    const measure::MeanError b = steady_between(s.strain, s.nu, mid, r.window_to);
    r.nu_drift = {b.mean - a.mean, std::hypot(a.error, b.error), a.n + b.n, std::max(a.block_size, b.block_size)};
  }
  r.relaxation_strain =
      energy_relaxation_strain(s, window_packing_fraction(pt, s, r.window_from, r.window_to), r.window_from, r.window_to);
}

}  // namespace

ShearPointResult run_shear_point(const ShearPoint& pt, const std::string& label, bool quiet, const RunControl& ctl) {
  check(pt);
  check_control(pt, ctl);
  ShearPointResult r;
  r.point = pt;
  const auto t0 = Clock::now();
  Packing pk = start_packing(pt, ctl);
  r.packing_seconds = seconds_since(t0);
  r.L = pk.cell.L();

  SimpleShear sim(pt.shear, std::move(pk.grains), pk.cell);
  ShearSampler sampler(sim, pt.sample_every, pt.energy);
  Tally tally;
  const std::string key = point_key(pt);
  if (!ctl.checkpoint.empty() && std::filesystem::exists(ctl.checkpoint)) {
    ShearCheckpoint c = load_checkpoint(ctl.checkpoint);
    if (c.key != key)
      throw Error("checkpoint '" + ctl.checkpoint + "' belongs to another run (inputs or code version differ)");
    sim.load_state(c.sim);
    sampler.restore(std::move(c.sampler));
    tally = {c.capped, c.worst_overlap, c.wall_seconds};
    r.packing_seconds = c.packing_seconds;
    r.snapshots = std::move(c.snapshots);
    if (!quiet) std::fprintf(stderr, "[%s] resuming from checkpoint at strain %g\n", label.c_str(), sim.strain());
  }
  const double cpu0 = process_cpu_seconds();
  const ShearWindow w = run_stretches(sim, sampler, pt, ctl, key, label, quiet, tally, r);
  r.cpu_seconds = process_cpu_seconds() - cpu0;  // this session's part only, after a resume
  r.window_from = w.from;
  r.window_to = w.to;
  r.window_short = w.short_of_target;
  r.steps = sim.steps();
  r.wall_seconds = tally.wall_before;
  diagnose(sampler, tally, r);
  steady_averages(r);
  if (const std::string why = distrust_reason(r); !why.empty())
    std::fprintf(stderr, "warning: nu = %.4g, mu = %g: %s (largest overlap %.2g <D>); %s\n", pt.nu, pt.shear.mu,
                 why.c_str(), r.max_overlap_over_D,
                 solver_distrust_reason(r.capped_fraction, r.max_overlap_over_D).empty()
                     ? "raise the maximum strain"
                     : "raise --max-sweeps or lower --dstrain");
  if (!ctl.checkpoint.empty()) std::filesystem::remove(ctl.checkpoint);  // the run is complete
  return r;
}

std::string summarize(const ShearPointResult& r) {
  char buf[512];
  auto m = [&](const char* k) { return r.steady.at(k); };
  std::snprintf(buf, sizeof buf,
                "N=%zu nu=%.3f mu=%.2f gd=%g: p/gd2=%.4g(%.2g) sigma/p=%.4f(%.2g) T/gd2=%.4g(%.2g) N1=%.4f(%.2g) "
                "alpha=%.4g(%.2g) sweeps=%.1f capped=%.3g%% overlap=%.2g<D> closure=%.2g wall=%.1fs",
                r.point.n, r.point.nu, r.point.shear.mu, r.point.shear.gamma_dot, m("p_over_gd2").mean,
                m("p_over_gd2").error, m("sigma_over_p").mean, m("sigma_over_p").error, m("T_over_gd2").mean,
                m("T_over_gd2").error, m("N1").mean, m("N1").error, m("alpha").mean, m("alpha").error,
                m("sweeps").mean, 100 * r.capped_fraction, r.max_overlap_over_D, r.energy_closure, r.wall_seconds);
  return buf;
}

}  // namespace cdrheo::app
