#include "run/incline_point.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "base/error.hpp"
#include "base/format.hpp"
#include "io/progress.hpp"
#include "run/incline_messages.hpp"
#include "run/incline_profiles.hpp"
#include "run/incline_recorder.hpp"

namespace cdrheo::app {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

void check_incline_point(const InclinePoint& pt) {
  check_incline_params(pt.incline);
  auto pos = [](double v, const char* what) {
    if (!(v > 0) || !std::isfinite(v)) throw Error(std::string(what) + " must be positive and finite");
  };
  pos(pt.pile.Lx_D, "strip width Lx");
  pos(pt.pile.H_D, "pile height H");
  pos(pt.settle_dt, "deposition time step");
  pos(pt.pile.settle_tol, "deposition NLGS tolerance");
  pos(pt.t_max, "time limit t_max");
  pos(pt.t_avg, "averaging time");
  pos(pt.block_time, "block time");
  pos(pt.series_dt, "series interval");
  pos(pt.slab_D, "slab height");
  pos(pt.steady_tol, "steady tolerance");
  pos(pt.accel_tol, "acceleration tolerance");
  pos(pt.ke_flow, "flow kinetic energy threshold");
  if (!(pt.ke_flow > pt.pile.ke_rest))
    throw Error("the flow threshold ke_flow (" + fmt("%g", pt.ke_flow) + ") must exceed the rest threshold ke_rest (" +
                fmt("%g", pt.pile.ke_rest) + ")");
  if (!(pt.t_min >= 0)) throw Error("t_min must be >= 0");
  if (!(pt.bulk_margin_D >= 0)) throw Error("bulk margin must be >= 0");
  if (pt.sample_every < 1) throw Error("sample interval must be at least one step");
  if (pt.t_min >= pt.t_max) throw Error("t_min must be below t_max");
  if (pt.block_time < pt.incline.dt * pt.sample_every)
    throw Error("a block (" + fmt("%g", pt.block_time) + ") must hold at least one sample (dt x sample_every = " +
                fmt("%g", pt.incline.dt * pt.sample_every) + ")");
  if (pt.t_avg < 8 * pt.block_time)
    throw Error("the averaging time (" + fmt("%g", pt.t_avg) + ") must hold at least 8 blocks of " +
                fmt("%g", pt.block_time) + " for error bars");
  if ((pt.t_max + pt.t_avg) / pt.incline.dt > 2e9) throw Error("more than 2e9 steps requested: raise dt");
  if (pt.series_dt < pt.incline.dt) throw Error("the series interval must be at least one time step");
  if (2 * pt.bulk_margin_D + 2 * pt.slab_D > pt.pile.H_D)
    throw Error("pile height H = " + fmt("%g", pt.pile.H_D) + " <D> leaves no bulk between margins of " +
                fmt("%g", pt.bulk_margin_D) + " <D> from the base and the surface: raise H or lower the margin");
}

void check_incline_start(const InclinePoint& pt, const InclineStart& start) {
  const double Lx = pt.pile.Lx_D * pt.material.mean_diameter();
  if (!(std::abs(start.pile.Lx - Lx) <= 1e-9 * Lx))
    throw Error("the start's strip is " + fmt("%g", start.pile.Lx) + " wide, the point's " + fmt("%g", Lx));
  const std::size_t n = pile_grain_count(pt.pile, pt.material);
  if (start.pile.n_mobile != n || start.grains.size() != start.pile.n_mobile + start.pile.n_fixed)
    throw Error("the start holds " + std::to_string(start.pile.n_mobile) + " mobile grains of " +
                std::to_string(start.grains.size()) + ", the point's pile " + std::to_string(n));
}

namespace {

// Stage 2: tilted, run until a verdict. Steady: r.t_steady, r.plateau set,
// status steady; otherwise the status and r.message say why not.
void wait_for_plateau(InclineRecorder& rec, const InclinePoint& pt, const std::string& where,
                      const std::string& label, bool quiet, InclineResult& r) {
  const InclineSeries& S = r.series;
  const PlateauDetector& det = rec.detector();
  AccelerationWatch accel_watch;
  Progress progress(label + " to steady", pt.t_max, quiet, "time");
  for (;;) {
    if (!rec.advance()) continue;
    const double t = S.t.back();
    progress.update(t);
    if (t < pt.t_min) continue;
    if (S.ke.back() < pt.pile.ke_rest) {
      r.status = FlowStatus::stopped;
      r.message = stopped_message(where, t, S.ke.back());
      break;
    }
    r.plateau = det.check(pt.steady_tol);
    const bool moving = r.plateau.ke_b >= pt.ke_flow;
    if (r.plateau.steady && moving) {
      r.t_steady = t;
      break;
    }
    if (accel_watch.update(det, r.plateau, pt.t_max, pt.steady_tol)) {
      r.status = FlowStatus::accelerating;
      r.message = accelerating_early_message(where, accel_watch.since(), t, r.plateau, accel_watch.half());
      break;
    }
    if (t >= pt.t_max && !moving) {
      r.status = FlowStatus::creeping;
      r.message = creeping_message(where, t, S.ke.back(), pt.pile.ke_rest, pt.ke_flow);
      break;
    }
    const bool too_fast = rec.max_speed() * pt.incline.dt > 0.5 * pt.material.mean_diameter();
    if (t >= pt.t_max || too_fast) {
      r.status = r.plateau.q_change > 0 ? FlowStatus::accelerating : FlowStatus::decelerating;
      r.message = no_plateau_message(where, t, r.plateau, too_fast);
      break;
    }
  }
  progress.finish();
}

// Stage 3: t_avg of steps with the profile sums taken every sample_every
// steps, one block per block_time; r.accel_fraction from the layer's x
// momentum over the window.
std::vector<measure::ProfileSums> average_profiles(Incline& sim, InclineRecorder& rec, const InclinePoint& pt,
                                                   const std::string& label, bool quiet, InclineResult& r) {
  const double D = pt.material.mean_diameter(), dt = pt.incline.dt;
  double top = 0;
  for (std::size_t k = 0; k < sim.grains().size(); ++k)
    if (!sim.fixed(k)) top = std::max(top, sim.grains().y[k] + sim.grains().r[k]);
  measure::SlabGrid grid;
  grid.y0 = 0.0;
  grid.h = pt.slab_D * D;
  grid.n = static_cast<int>(std::ceil(1.25 * top / grid.h)) + 2;
  std::vector<measure::ProfileSums> blocks;
  measure::ProfileSums block(grid, sim.strip().Lx());
  long counter = 0;
  const bool fr = sim.frictional();
  sim.set_observer({.start = {}, .solved = [&](const Incline& s) {
                       if (counter++ % pt.sample_every == 0)
                         measure::accumulate_profiles(block, s.grains(), s.contacts(), s.dt(), fr);
                     }});
  const auto steps_per_block = std::max<std::int64_t>(1, std::llround(pt.block_time / dt));
  const auto avg_steps = std::llround(pt.t_avg / dt);
  const std::int64_t first = sim.steps();
  rec.start_averaging();
  auto momentum_x = [&] {
    double px = 0, m = 0;
    const Grains& gr = sim.grains();
    for (std::size_t k = 0; k < gr.size(); ++k)
      if (!sim.fixed(k)) {
        px += gr.m[k] * gr.vx[k];
        m += gr.m[k];
      }
    return std::pair{px, m};
  };
  const auto [px_start, mass] = momentum_x();
  const double t_avg_start = sim.time();
  Progress progress(label + " averaging", pt.t_avg, quiet, "time");
  while (sim.steps() - first < avg_steps) {
    rec.advance();
    if ((sim.steps() - first) % steps_per_block == 0) {
      blocks.push_back(block);
      block.clear();
    }
    if ((sim.steps() & 63) == 0) progress.update(rec.since_tilt() - r.t_steady);
  }
  progress.finish();
  sim.set_observer({});
  r.blocks = blocks.size();
  r.accel_fraction = (momentum_x().first - px_start) / (sim.gx() * mass * (sim.time() - t_avg_start));
  return blocks;
}

// The window's verdict: the plateau must hold over it (momentum and halves).
void judge_window(const InclinePoint& pt, const std::string& where, InclineResult& r) {
  if (!(std::abs(r.accel_fraction) <= pt.accel_tol)) {
    r.status = FlowStatus::drifting;
    r.message = drifting_momentum_message(where, r.t_steady, r.accel_fraction, pt.accel_tol, r.drift);
  } else if (!r.drift.steady) {
    r.status = FlowStatus::drifting;
    r.message = drifting_halves_message(where, r.t_steady, r.drift);
  } else {
    r.message = steady_message(where, r.t_steady, std::sqrt(pt.material.mean_diameter() / pt.incline.g), pt.t_avg);
  }
}

Incline deposit_or_restart(const InclinePoint& pt, const InclineStart* start, InclineResult& r) {
  if (start) {
    check_incline_start(pt, *start);
    r.pile = start->pile;
    return Incline(pt.incline, start->grains, PeriodicStrip(start->pile.Lx));
  }
  PileOptions po = pt.pile;
  po.settle_dt = pt.settle_dt;
  return make_settled_pile(po, pt.incline, pt.material, pt.seed, &r.pile);
}

}  // namespace

InclineResult run_incline_point(const InclinePoint& pt, const std::string& label, bool quiet,
                                const InclineStart* start) {
  check_incline_point(pt);
  InclineResult r;
  r.point = pt;
  // ---- 1. deposition (or the given start)
  const auto t_start = Clock::now();
  Incline sim = deposit_or_restart(pt, start, r);
  r.deposition_seconds = seconds_since(t_start);
  const auto t_run = Clock::now();
  // ---- 2. tilt and wait for the plateau
  sim.set_angle_deg(pt.incline.theta_deg);
  InclineRecorder rec(sim, pt, r.series);
  const std::string where = incline_where(pt.incline.theta_deg, pt.incline.mu, pt.pile.H_D);
  wait_for_plateau(rec, pt, where, label, quiet, r);
  if (r.status == FlowStatus::steady) {
    // ---- 3. averaging, then the window's verdict
    const auto blocks = average_profiles(sim, rec, pt, label, quiet, r);
    rec.finish(r);
    r.wall_seconds = seconds_since(t_run);
    r.drift = rec.detector().hold(r.t_steady, r.t_steady + 0.5 * pt.t_avg,
                                  r.t_steady + pt.t_avg + 0.5 * pt.series_dt, pt.steady_tol);
    reduce_profiles(blocks, sim.gx(), sim.gy(), pt, where, r);
    judge_window(pt, where, r);
  } else {
    rec.finish(r);
    r.wall_seconds = seconds_since(t_run);
  }
  return r;
}

void require_steady(const InclineResult& r) {
  if (r.status != FlowStatus::steady) throw Error(r.message);
}

std::string summarize(const InclineResult& r) {
  char buf[900], cost[96];
  if (r.from_cache)
    std::snprintf(cost, sizeof cost, "read from the cache");
  else
    std::snprintf(cost, sizeof cost, "deposition %.1fs, run %.1fs", r.deposition_seconds, r.wall_seconds);
  if (r.bulk.empty()) {
    std::snprintf(buf, sizeof buf, "%s [%s] steps=%lld, %s", r.message.c_str(), to_string(r.status),
                  static_cast<long long>(r.steps), cost);
    return buf;
  }
  auto m = [&](const char* k) { return r.bulk.at(k); };
  const double tan_t = std::tan(r.point.incline.theta_deg * std::numbers::pi / 180.0);
  std::snprintf(buf, sizeof buf,
                "%s [%s]; N=%zu surface %.2f <D>, bulk [%.1f, %.1f] <D>: nu=%.4f(%.2g) sigma/p=%.4f(%.2g) "
                "sigma/Syy=%.4f(%.2g) tan=%.4f T/p=%.4g(%.2g) gd/sqrtT=%.4f(%.2g) N1=%.4f(%.2g) Syy/weight=%.4f(%.2g) "
                "T fit rms %.2g, accel %.2g%%; sweeps %.1f, capped %.3g%%, overlap %.2g <D>, step/skin %.2g, dt*gd %.2g, rebuild "
                "every %.1f; %s",
                r.message.c_str(), to_string(r.status), r.pile.n_mobile, r.y_surface / r.point.material.mean_diameter(),
                r.bulk_lo / r.point.material.mean_diameter(), r.bulk_hi / r.point.material.mean_diameter(),
                m("nu").mean, m("nu").error, m("sigma_over_p").mean, m("sigma_over_p").error,
                m("sigma_over_syy").mean, m("sigma_over_syy").error, tan_t, m("T_over_p").mean, m("T_over_p").error,
                m("gd_over_sqrtT").mean, m("gd_over_sqrtT").error, m("N1").mean, m("N1").error,
                m("syy_over_weight").mean, m("syy_over_weight").error, r.T_fit_rms, 100 * r.accel_fraction, r.sweeps_mean,
                100 * r.capped_fraction, r.max_overlap_over_D, r.max_step_over_skin, r.max_shear_step,
                r.rebuild_every, cost);
  return buf;
}

}  // namespace cdrheo::app
