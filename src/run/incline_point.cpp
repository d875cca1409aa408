#include "run/incline_point.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "io/progress.hpp"
#include "base/error.hpp"

namespace cdrheo::app {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

double mean_of(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v;
  return x.empty() ? std::numeric_limits<double>::quiet_NaN() : s / static_cast<double>(x.size());
}

// Derived per-slab columns of one set of profiles.
std::map<std::string, std::vector<double>> derived(const measure::Profiles& P, double gx, double gy) {
  std::map<std::string, std::vector<double>> c;
  const std::size_t n = P.y.size();
  for (const char* k : {"gd_over_sqrtT", "T_over_p", "sigma_over_p", "sigma_over_syy", "p_weight", "sigma_weight",
                        "syy_over_weight", "sigma_over_weight", "p_over_weight"})
    c[k].resize(n);
  for (std::size_t s = 0; s < n; ++s) {
    const double pw = -gy * P.M[s], sw = gx * P.M[s];
    c["gd_over_sqrtT"][s] = P.gd[s] / std::sqrt(P.T[s]);
    c["T_over_p"][s] = P.T[s] / P.p[s];
    c["sigma_over_p"][s] = P.sigma[s] / P.p[s];
    c["sigma_over_syy"][s] = P.sigma[s] / P.syy[s];
    c["p_weight"][s] = pw;
    c["sigma_weight"][s] = sw;
    c["syy_over_weight"][s] = P.syy[s] / pw;
    c["sigma_over_weight"][s] = sw != 0 ? P.sigma[s] / sw : std::numeric_limits<double>::quiet_NaN();
    c["p_over_weight"][s] = P.p[s] / pw;
  }
  return c;
}

const std::vector<double>& column(const measure::Profiles& P, const std::map<std::string, std::vector<double>>& d,
                                  const std::string& name) {
  if (name == "nu") return P.nu;
  if (name == "ux") return P.ux;
  if (name == "T") return P.T;
  if (name == "gd") return P.gd;
  if (name == "p") return P.p;
  if (name == "sigma") return P.sigma;
  if (name == "syy") return P.syy;
  if (name == "sxx") return P.sxx;
  if (name == "N1") return P.N1;
  if (name == "M") return P.M;
  if (name == "count") return P.count;
  return d.at(name);
}

const std::vector<std::string> kErrColumns = {"nu", "ux", "T", "gd", "p", "sigma", "syy", "sxx", "N1",
                                              "gd_over_sqrtT", "T_over_p", "sigma_over_p", "sigma_over_syy",
                                              "syy_over_weight", "sigma_over_weight", "p_over_weight"};
// Bulk invariants: the slab values averaged over the bulk slabs, per block.
const std::vector<std::string> kBulkColumns = {"nu", "T_over_p", "sigma_over_p", "sigma_over_syy", "gd_over_sqrtT",
                                               "N1", "syy_over_weight", "sigma_over_weight", "p_over_weight"};

// Free surface: the height where the packing fraction falls to half of
// nu_ref, searched down from the top, linear between slab centres.
double surface_at(const measure::Profiles& P, double nu_ref) {
  const int n = static_cast<int>(P.y.size());
  for (int s = n - 1; s > 0; --s) {
    if (P.nu[s - 1] >= 0.5 * nu_ref && P.nu[s] < 0.5 * nu_ref) {
      const double f = (P.nu[s - 1] - 0.5 * nu_ref) / (P.nu[s - 1] - P.nu[s]);
      return P.y[s - 1] + f * (P.y[s] - P.y[s - 1]);
    }
    if (P.nu[s] >= 0.5 * nu_ref) return P.y[s];
  }
  return P.y.empty() ? 0.0 : P.y[0];
}

}  // namespace

const char* to_string(FlowStatus s) {
  switch (s) {
    case FlowStatus::steady: return "steady";
    case FlowStatus::stopped: return "stopped";
    case FlowStatus::creeping: return "creeping";
    case FlowStatus::accelerating: return "accelerating";
    case FlowStatus::decelerating: return "decelerating";
    case FlowStatus::drifting: return "drifting";
  }
  return "?";
}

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

void PlateauDetector::add(double t, double q, double ke) {
  t_.push_back(t);
  q_.push_back(q);
  ke_.push_back(ke);
}

PlateauDetector::Verdict PlateauDetector::compare(double a0, double a1, double b1, double tol,
                                                  double se_factor) const {
  Verdict v;
  const auto qa = measure::slice_by(t_, q_, a0, a1), qb = measure::slice_by(t_, q_, a1, b1);
  const auto ka = measure::slice_by(t_, ke_, a0, a1), kb = measure::slice_by(t_, ke_, a1, b1);
  if (qa.size() < 2 || qb.size() < 2) return v;
  auto test = [se_factor](const std::vector<double>& a, const std::vector<double>& b, double tol, double& ma,
                          double& mb, double& change, double& allowed) {
    const measure::MeanError ea = measure::block_average(a), eb = measure::block_average(b);
    ma = ea.mean;
    mb = eb.mean;
    const double scale = std::abs(mb) > 0 ? std::abs(mb) : 1.0;
    change = (mb - ma) / scale;
    const double se = std::sqrt(ea.error * ea.error + eb.error * eb.error);
    allowed = std::max(tol, se_factor * (std::isfinite(se) ? se : 0.0) / scale);
    return std::abs(change) <= allowed;
  };
  // KE goes as the square of the flow rate: twice the relative change.
  const bool q_ok = test(qa, qb, tol, v.q_a, v.q_b, v.q_change, v.q_allowed);
  const bool k_ok = test(ka, kb, 2 * tol, v.ke_a, v.ke_b, v.ke_change, v.ke_allowed);
  v.steady = q_ok && k_ok;
  return v;
}

PlateauDetector::Verdict PlateauDetector::hold(double a0, double a1, double b1, double plateau_tol) const {
  return compare(a0, a1, b1, kDriftTolFactor * plateau_tol, kDriftSeFactor);
}

PlateauDetector::Verdict PlateauDetector::check(double tol) const {
  if (t_.empty()) return {};
  const double t = t_.back();
  return compare(0.5 * t, 0.75 * t, t, tol);
}

// An approach to a plateau, Q ~ 1 - exp(-t/tau), rises less at t than at
// t/2 at every t (20% against 24% at t = tau, and below 20% after); a layer
// under constant acceleration rises by 2/7 at any t. The margins (4x the
// allowed change, 90% of the rise at t/2, held over 10% of t) come from the
// series of 10 runs (quick sweeps and figure 8, paper 20 and 22 deg, mu =
// 0): 3x, 100%, held for one row, called a noisy quick 12 deg flow
// accelerating at t = 117 (it is steady at 150); with these margins no
// steady run is called, the quick 26 deg (mu = 0) and 32 deg (mu = 0.4) are
// called at t = 111 and 113 and the paper's 22 deg (+24% at t = 2000, +23%
// still at t_max = 4000) at t = 1442.
bool AccelerationWatch::update(const PlateauDetector& det, const PlateauDetector::Verdict& now, double t_max,
                               double tol) {
  if (det.t().empty()) return false;
  const double t = det.t().back();
  bool rising = t >= kFrom * t_max && now.q_change > kFactor * now.q_allowed;
  if (rising) {
    half_ = det.compare(0.25 * t, 0.375 * t, 0.5 * t, tol);
    rising = now.q_change >= kKeep * half_.q_change;
  }
  if (!rising) {
    since_ = -1;
    return false;
  }
  if (since_ < 0) since_ = t;
  return t >= kHold * since_;
}

InclineResult run_incline_point(const InclinePoint& pt, const std::string& label, bool quiet) {
  check_incline_point(pt);
  InclineResult r;
  r.point = pt;
  const auto t_start = Clock::now();
  PileOptions po = pt.pile;
  po.settle_dt = pt.settle_dt;
  Incline sim = make_settled_pile(po, pt.incline, pt.material, pt.seed, &r.pile);
  r.deposition_seconds = seconds_since(t_start);
  const auto t_run = Clock::now();

  const double D = pt.material.mean_diameter();
  const double dt = pt.incline.dt, g = pt.incline.g;
  const double ke_unit = 4.0 * pt.material.mean_r2() * g * D * static_cast<double>(sim.n_mobile());
  sim.set_angle_deg(pt.incline.theta_deg);
  const double t0 = sim.time();
  const auto series_every = std::max<std::int64_t>(1, std::llround(pt.series_dt / dt));

  // Step statistics, per series row and over the run.
  long row_sweeps = 0, row_steps = 0, row_capped = 0, row_rebuilds = 0;
  int row_sweeps_max = 0;
  double row_overlap = 0;
  long all_sweeps = 0, all_capped = 0, all_rebuilds = 0;
  double worst_overlap = 0, worst_step = 0;
  bool averaging = false;
  PlateauDetector det;
  AccelerationWatch accel_watch;
  InclineSeries& S = r.series;

  auto advance = [&] {
    sim.step();
    const auto& L = sim.last();
    row_sweeps += L.sweeps;
    row_sweeps_max = std::max(row_sweeps_max, L.sweeps);
    row_capped += L.converged ? 0 : 1;
    row_rebuilds += L.rebuilt ? 1 : 0;
    row_overlap = std::max(row_overlap, -L.min_gap);
    ++row_steps;
    if (sim.steps() % series_every != 0) return false;
    double v2 = 0;
    const Grains& gr = sim.grains();
    for (std::size_t k = 0; k < gr.size(); ++k) v2 = std::max(v2, gr.vx[k] * gr.vx[k] + gr.vy[k] * gr.vy[k]);
    worst_step = std::max(worst_step, dt * std::sqrt(v2) / pt.incline.skin);
    const double t = sim.time() - t0, q = sim.flow_rate(), ke = sim.kinetic_energy() / ke_unit;
    S.t.push_back(t);
    S.flow_rate.push_back(q);
    S.ke.push_back(ke);
    S.sweeps_mean.push_back(static_cast<double>(row_sweeps) / row_steps);
    S.sweeps_max.push_back(row_sweeps_max);
    S.capped.push_back(static_cast<double>(row_capped));
    S.max_overlap.push_back(row_overlap / D);
    S.contacts.push_back(static_cast<double>(sim.last().contacts));
    S.rebuild_every.push_back(row_rebuilds ? static_cast<double>(row_steps) / row_rebuilds : 0.0);
    S.averaging.push_back(averaging ? 1.0 : 0.0);
    all_sweeps += row_sweeps;
    all_capped += row_capped;
    all_rebuilds += row_rebuilds;
    worst_overlap = std::max(worst_overlap, row_overlap);
    row_sweeps = row_steps = row_capped = row_rebuilds = 0;
    row_sweeps_max = 0;
    row_overlap = 0;
    det.add(t, q, ke);
    return true;
  };
  auto finish_stats = [&] {
    r.steps = sim.steps() - r.pile.settle_steps;
    r.capped_fraction = r.steps ? static_cast<double>(all_capped) / r.steps : 0.0;
    r.max_overlap_over_D = worst_overlap / D;
    r.max_step_over_skin = worst_step;
    r.rebuild_every = all_rebuilds ? static_cast<double>(r.steps) / all_rebuilds : 0.0;
    r.sweeps_mean = r.steps ? static_cast<double>(all_sweeps) / r.steps : 0.0;
    r.wall_seconds = seconds_since(t_run);
    r.snapshot = sim.grains();
    r.snapshot_time = sim.time() - t0;
  };

  // ---- 2. tilt and wait for the plateau
  char msg[512];
  const std::string where = "theta = " + fmt("%g", pt.incline.theta_deg) + " deg, mu = " + fmt("%g", pt.incline.mu) +
                            ", H = " + fmt("%g", pt.pile.H_D) + " <D>";
  Progress progress(label + " to steady", pt.t_max, quiet, "time");
  for (;;) {
    if (!advance()) continue;
    const double t = S.t.back();
    progress.update(t);
    if (t < pt.t_min) continue;
    if (S.ke.back() < pt.pile.ke_rest) {
      r.status = FlowStatus::stopped;
      std::snprintf(msg, sizeof msg,
                    "%s: the pile came to rest %.4g time units after the tilt (KE %.3g <m> g <D> per grain): the "
                    "angle is below the angle of repose, there is no steady flow to average",
                    where.c_str(), t, S.ke.back());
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
      std::snprintf(msg, sizeof msg,
                    "%s: no steady flow: since t = %.4g the flow rate has risen between the last two quarters by more "
                    "than %gx the allowed change and by at least %g%% of its rise at t/2 (at t = %.4g: %.2g%%, allowed "
                    "%.2g%%; at t/2: %.2g%%): the growth is not slowing down, as it would on the way to a plateau; the "
                    "layer keeps accelerating: the angle is above the steady range",
                    where.c_str(), accel_watch.since(), AccelerationWatch::kFactor, 100 * AccelerationWatch::kKeep, t,
                    100 * r.plateau.q_change, 100 * r.plateau.q_allowed, 100 * accel_watch.half().q_change);
      break;
    }
    const double u_max = worst_step * pt.incline.skin / dt;
    if (t >= pt.t_max && !moving) {
      r.status = FlowStatus::creeping;
      std::snprintf(msg, sizeof msg,
                    "%s: no steady flow by t = %.4g: the pile neither stops nor flows (KE %.3g <m> g <D> per grain, "
                    "between the rest threshold %.3g and the flow threshold %.3g): the angle is at the edge of the "
                    "steady range (raise --t-max to see which way it goes)",
                    where.c_str(), t, S.ke.back(), pt.pile.ke_rest, pt.ke_flow);
      break;
    }
    if (t >= pt.t_max || u_max * dt > 0.5 * D) {
      const bool up = r.plateau.q_change > 0;
      r.status = up ? FlowStatus::accelerating : FlowStatus::decelerating;
      std::snprintf(msg, sizeof msg,
                    "%s: no steady flow by t = %.4g: the flow rate still %s by %.2g%% between the last two quarters "
                    "(allowed %.2g%%)%s; %s",
                    where.c_str(), t, up ? "rises" : "falls", 100 * std::abs(r.plateau.q_change),
                    100 * r.plateau.q_allowed,
                    u_max * dt > 0.5 * D ? ", and grains move more than <D>/2 per step" : "",
                    up ? "the layer keeps accelerating: the angle is above the steady range (or raise --t-max)"
                       : "the flow is still slowing down, perhaps towards a stop: raise --t-max");
      break;
    }
  }
  progress.finish();
  if (r.status != FlowStatus::steady) {
    r.message = msg;
    finish_stats();
    return r;
  }

  // ---- 3. averaging
  double top = 0;
  for (std::size_t k = 0; k < sim.grains().size(); ++k)
    if (!sim.fixed(k)) top = std::max(top, sim.grains().y[k] + sim.grains().r[k]);
  measure::SlabGrid grid;
  grid.y0 = 0.0;
  grid.h = pt.slab_D * D;
  grid.n = static_cast<int>(std::ceil(1.25 * top / grid.h)) + 2;
  const double Lx = sim.strip().Lx();
  std::vector<measure::ProfileSums> blocks;
  measure::ProfileSums block(grid, Lx);
  long counter = 0;
  const bool fr = sim.frictional();
  sim.set_observer({.start = {}, .solved = [&](const Incline& s) {
                       if (counter++ % pt.sample_every == 0)
                         measure::accumulate_profiles(block, s.grains(), s.contacts(), s.dt(), fr);
                     }});
  const auto steps_per_block = std::max<std::int64_t>(1, std::llround(pt.block_time / dt));
  const auto avg_steps = std::llround(pt.t_avg / dt);
  const std::int64_t first = sim.steps();
  averaging = true;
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
  Progress progress2(label + " averaging", pt.t_avg, quiet, "time");
  while (sim.steps() - first < avg_steps) {
    advance();
    if ((sim.steps() - first) % steps_per_block == 0) {
      blocks.push_back(block);
      block.clear();
    }
    if ((sim.steps() & 63) == 0) progress2.update(sim.time() - t0 - r.t_steady);
  }
  progress2.finish();
  sim.set_observer({});
  r.blocks = blocks.size();
  r.accel_fraction = (momentum_x().first - px_start) / (sim.gx() * mass * (sim.time() - t_avg_start));
  finish_stats();

  r.drift = det.hold(r.t_steady, r.t_steady + 0.5 * pt.t_avg, r.t_steady + pt.t_avg + 0.5 * pt.series_dt,
                     pt.steady_tol);

  // Profiles: per block, and combined (fluctuations about each block's own
  // local mean, see measure::combine_blocks).
  ProfileTable& T = r.profiles;
  std::vector<measure::Profiles> bp;
  std::vector<std::map<std::string, std::vector<double>>> bd;
  for (const auto& b : blocks) {
    bp.push_back(measure::compute_profiles(b));
    bd.push_back(derived(bp.back(), sim.gx(), sim.gy()));
  }
  T.value = measure::combine_blocks(blocks, bp);
  T.col = derived(T.value, sim.gx(), sim.gy());
  for (const auto& name : kErrColumns) {
    std::vector<double> e(static_cast<std::size_t>(grid.n));
    for (int s = 0; s < grid.n; ++s) {
      std::vector<double> x;
      for (std::size_t b = 0; b < bp.size(); ++b) x.push_back(column(bp[b], bd[b], name)[s]);
      const bool finite = std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); });
      e[s] = finite ? measure::block_average(x).error : std::numeric_limits<double>::quiet_NaN();
    }
    T.err[name] = e;
  }

  // Surface and bulk.
  double nu_ref = pt.pile.nu_fill;
  for (int it = 0; it < 3; ++it) {
    r.y_surface = surface_at(T.value, nu_ref);
    r.bulk_lo = pt.bulk_margin_D * D;
    r.bulk_hi = r.y_surface - pt.bulk_margin_D * D;
    r.bulk_slabs.clear();
    for (int s = 0; s < grid.n; ++s)
      if (T.value.y[s] >= r.bulk_lo && T.value.y[s] <= r.bulk_hi) r.bulk_slabs.push_back(s);
    if (r.bulk_slabs.size() < 2)
      throw Error(where + ": the flowing layer is " + fmt("%.3g", r.y_surface / D) +
                  " <D> thick, too thin for a bulk " + fmt("%g", pt.bulk_margin_D) +
                  " <D> away from both the base and the surface (raise H or lower the bulk margin)");
    std::vector<double> nus;
    for (int s : r.bulk_slabs) nus.push_back(T.value.nu[s]);
    nu_ref = mean_of(nus);
  }
  // Bulk values: the combined profile's values averaged over the bulk slabs
  // (ratios of whole-window means: a ratio of noisy block values such as
  // gd_b / sqrt(T_b) would be biased by the noise); the standard error from
  // block averaging of the same bulk average taken block by block.
  auto bulk_mean = [&](const std::vector<double>& c) {
    double s = 0;
    for (int k : r.bulk_slabs) s += c[k];
    return s / static_cast<double>(r.bulk_slabs.size());
  };
  for (const auto& name : kBulkColumns) {
    std::vector<double> x;
    for (std::size_t b = 0; b < bp.size(); ++b) x.push_back(bulk_mean(column(bp[b], bd[b], name)));
    measure::MeanError me = measure::block_average(x);
    me.mean = bulk_mean(column(T.value, T.col, name));
    r.bulk[name] = me;
  }
  // T linear in the bulk: least-squares line and rms residual / mean.
  {
    double sy = 0, st = 0, syy = 0, syt = 0;
    const double nb = static_cast<double>(r.bulk_slabs.size());
    for (int s : r.bulk_slabs) {
      sy += T.value.y[s];
      st += T.value.T[s];
      syy += T.value.y[s] * T.value.y[s];
      syt += T.value.y[s] * T.value.T[s];
    }
    r.T_slope = (syt - sy * st / nb) / (syy - sy * sy / nb);
    r.T_intercept = (st - r.T_slope * sy) / nb;
    double rss = 0;
    for (int s : r.bulk_slabs) {
      const double e = T.value.T[s] - (r.T_intercept + r.T_slope * T.value.y[s]);
      rss += e * e;
    }
    r.T_fit_rms = std::sqrt(rss / nb) / (st / nb);
  }
  double gd_max = 0;
  for (int s = 0; s < grid.n; ++s)
    if (T.value.count[s] > 1 && std::isfinite(T.value.gd[s])) gd_max = std::max(gd_max, std::abs(T.value.gd[s]));
  r.max_shear_step = dt * gd_max;

  if (!(std::abs(r.accel_fraction) <= pt.accel_tol)) {
    r.status = FlowStatus::drifting;
    std::snprintf(msg, sizeof msg,
                  "%s: the plateau found at t = %.4g did not hold over the averaging window: %.2g%% of the driving "
                  "went into %s (allowed %.2g%%; flow rate %+.2g%% between its halves); lengthen --t-max/--t-avg "
                  "or check the angle",
                  where.c_str(), r.t_steady, 100 * std::abs(r.accel_fraction),
                  r.accel_fraction > 0 ? "acceleration" : "deceleration", 100 * pt.accel_tol,
                  100 * r.drift.q_change);
    r.message = msg;
  } else if (!r.drift.steady) {
    r.status = FlowStatus::drifting;
    std::snprintf(msg, sizeof msg,
                  "%s: the plateau found at t = %.4g did not hold over the averaging window: between its halves the "
                  "flow rate changed by %+.2g%%, the kinetic energy by %+.2g%% (allowed %.2g%%, %.2g%%: %gx the "
                  "plateau tolerance or %g standard errors); lengthen --t-max/--t-avg or check the angle",
                  where.c_str(), r.t_steady, 100 * r.drift.q_change, 100 * r.drift.ke_change,
                  100 * r.drift.q_allowed, 100 * r.drift.ke_allowed, PlateauDetector::kDriftTolFactor,
                  PlateauDetector::kDriftSeFactor);
    r.message = msg;
  } else {
    std::snprintf(msg, sizeof msg, "%s: steady after %.4g time units (%.4g sqrt(<D>/g)), averaged over %.4g",
                  where.c_str(), r.t_steady, r.t_steady / std::sqrt(D / g), pt.t_avg);
    r.message = msg;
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
