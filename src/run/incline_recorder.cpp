#include "run/incline_recorder.hpp"

#include <algorithm>
#include <cmath>

namespace cdrheo::app {

InclineRecorder::InclineRecorder(Incline& sim, const InclinePoint& pt, InclineSeries& series)
    : sim_(sim),
      pt_(pt),
      S_(series),
      t0_(sim.time()),
      D_(pt.material.mean_diameter()),
      ke_unit_(4.0 * pt.material.mean_r2() * pt.incline.g * D_ * static_cast<double>(sim.n_mobile())),
      steps0_(sim.steps()),
      series_every_(std::max<std::int64_t>(1, std::llround(pt.series_dt / pt.incline.dt))) {}

bool InclineRecorder::advance() {
  sim_.step();
  const auto& L = sim_.last();
  row_sweeps_ += L.sweeps;
  row_sweeps_max_ = std::max(row_sweeps_max_, L.sweeps);
  row_capped_ += L.converged ? 0 : 1;
  row_rebuilds_ += L.rebuilt ? 1 : 0;
  row_overlap_ = std::max(row_overlap_, -L.min_gap);
  ++row_steps_;
  if (sim_.steps() % series_every_ != 0) return false;
  double v2 = 0;
  const Grains& gr = sim_.grains();
  for (std::size_t k = 0; k < gr.size(); ++k) v2 = std::max(v2, gr.vx[k] * gr.vx[k] + gr.vy[k] * gr.vy[k]);
  worst_step_ = std::max(worst_step_, pt_.incline.dt * std::sqrt(v2) / pt_.incline.skin);
  const double t = sim_.time() - t0_, q = sim_.flow_rate(), ke = sim_.kinetic_energy() / ke_unit_;
  S_.t.push_back(t);
  S_.flow_rate.push_back(q);
  S_.ke.push_back(ke);
  S_.sweeps_mean.push_back(static_cast<double>(row_sweeps_) / row_steps_);
  S_.sweeps_max.push_back(row_sweeps_max_);
  S_.capped.push_back(static_cast<double>(row_capped_));
  S_.max_overlap.push_back(row_overlap_ / D_);
  S_.contacts.push_back(static_cast<double>(sim_.last().contacts));
  S_.rebuild_every.push_back(row_rebuilds_ ? static_cast<double>(row_steps_) / row_rebuilds_ : 0.0);
  S_.averaging.push_back(averaging_ ? 1.0 : 0.0);
  all_sweeps_ += row_sweeps_;
  all_capped_ += row_capped_;
  all_rebuilds_ += row_rebuilds_;
  worst_overlap_ = std::max(worst_overlap_, row_overlap_);
  row_sweeps_ = row_steps_ = row_capped_ = row_rebuilds_ = 0;
  row_sweeps_max_ = 0;
  row_overlap_ = 0;
  det_.add(t, q, ke);
  return true;
}

void InclineRecorder::finish(InclineResult& r) const {
  r.steps = sim_.steps() - steps0_;
  r.capped_fraction = r.steps ? static_cast<double>(all_capped_) / r.steps : 0.0;
  r.max_overlap_over_D = worst_overlap_ / D_;
  r.max_step_over_skin = worst_step_;
  r.rebuild_every = all_rebuilds_ ? static_cast<double>(r.steps) / all_rebuilds_ : 0.0;
  r.sweeps_mean = r.steps ? static_cast<double>(all_sweeps_) / r.steps : 0.0;
  r.snapshot = sim_.grains();
  r.snapshot_time = sim_.time() - t0_;
}

}  // namespace cdrheo::app
