#include "run/flow_verdict.hpp"

#include <algorithm>
#include <cmath>

#include "measure/block_average.hpp"

namespace cdrheo::app {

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

}  // namespace cdrheo::app
