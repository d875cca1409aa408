#include "run/shear_continuation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "base/error.hpp"
#include "measure/d2min.hpp"

namespace cdrheo::app {

namespace {

std::int64_t steps_for(double strain, double h) {
  const long k = std::lround(strain / h);
  if (k < 1 || std::abs(static_cast<double>(k) * h - strain) > 1e-9 * strain)
    throw Error("strain " + std::to_string(strain) + " is not a whole number of steps of " + std::to_string(h));
  return k;
}

}  // namespace

ShearContinuation continue_shear(const Snapshot& start, const ShearParams& p, const std::vector<double>& strains,
                                 double mean_diameter, bool reversed) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::int64_t> at_step;
  for (double s : strains) at_step.push_back(steps_for(s, p.dstrain));
  if (!std::is_sorted(at_step.begin(), at_step.end())) throw Error("continuation strains must increase");
  ShearContinuation out;
  out.start = start;
  out.start.strain = 0;
  Snapshot first = out.start;
  if (reversed) {
    measure::mirror_x(first.grains, first.cell);
    out.engine_start = first;
  }
  SimpleShear sim(p, std::move(first.grains), first.cell);
  for (std::size_t next = 0; next < at_step.size();) {
    sim.step();
    ++out.steps;
    out.capped += sim.last().converged ? 0 : 1;
    out.max_overlap_over_D = std::max(out.max_overlap_over_D, -sim.last().min_gap / mean_diameter);
    for (; next < at_step.size() && sim.steps() == at_step[next]; ++next) {
      Snapshot now{sim.strain(), sim.cell(), sim.grains_by_id()};
      if (reversed) {
        out.engine_at.push_back(now);
        measure::mirror_x(now.grains, now.cell);
        now.strain = -now.strain;
      }
      out.at.push_back(std::move(now));
    }
  }
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

double ShearBothWays::max_overlap_over_D() const {
  return std::max(forward.max_overlap_over_D, reversed.max_overlap_over_D);
}

ShearBothWays continue_both_ways(const Snapshot& start, const ShearParams& p, const std::vector<double>& forward,
                                 const std::vector<double>& reversed, double mean_diameter) {
  return {continue_shear(start, p, forward, mean_diameter), continue_shear(start, p, reversed, mean_diameter, true)};
}

Snapshot on_affine_flow(Snapshot s) {
  for (auto* v : {&s.grains.vx, &s.grains.vy, &s.grains.w}) std::fill(v->begin(), v->end(), 0.0);
  return s;
}

Snapshot with_rate_scaled(Snapshot s, double factor) {
  for (std::size_t i = 0; i < s.grains.size(); ++i) {
    s.grains.vx[i] *= factor;
    s.grains.vy[i] *= factor;
    s.grains.w[i] *= factor;
  }
  return s;
}

}  // namespace cdrheo::app
