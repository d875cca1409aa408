#pragma once
// How an incline flow is judged from its series since the tilt: the flow
// status, the plateau test of the flow rate Q and the kinetic energy over
// growing windows, and the early "accelerating" verdict (the protocol is in
// run/incline_point.hpp).
#include <vector>

namespace cdrheo::app {

enum class FlowStatus { steady, stopped, creeping, accelerating, decelerating, drifting };
const char* to_string(FlowStatus s);

// Plateau test on the series since the tilt (see the header comment).
class PlateauDetector {
 public:
  void add(double t, double q, double ke);
  struct Verdict {
    bool steady = false;
    double q_a = 0, q_b = 0, ke_a = 0, ke_b = 0;  // window means
    double q_change = 0, ke_change = 0;           // (b - a) / b
    double q_allowed = 0, ke_allowed = 0;         // allowed |b - a| / b
  };
  // Windows [t/2, 3t/4) and [3t/4, t], t the last time added.
  Verdict check(double tol) const;
  // Same test on two given windows [a0, a1) and [a1, b1]; the allowed
  // change is max(tol, se_factor combined standard errors).
  Verdict compare(double a0, double a1, double b1, double tol, double se_factor = 2.0) const;
  // The averaging window's test (step 3, r.drift): compare() on its two
  // halves with kDriftTolFactor x plateau_tol and kDriftSeFactor standard
  // errors, looser than the plateau test so that the slow flow-rate
  // fluctuations of a narrow strip do not fail it at random, yet a flow
  // that keeps speeding up while it is averaged does (paper preset, 8 deg,
  // mu = 0: +36% between the halves, while the momentum test saw 1.1%).
  static constexpr double kDriftTolFactor = 2.0, kDriftSeFactor = 3.0;
  Verdict hold(double a0, double a1, double b1, double plateau_tol) const;
  const std::vector<double>& t() const { return t_; }
  const std::vector<double>& q() const { return q_; }
  const std::vector<double>& ke() const { return ke_; }

 private:
  std::vector<double> t_, q_, ke_;
};

// The early verdict of step 2, fed after every row: true once, from
// t_max/4 on (t the last time added), `now` (det.check(tol)) has had Q rising
// by more than 4x the allowed change and by at least 90% of its rise at t/2,
// at every row since `since()` and for 10% of t.
class AccelerationWatch {
 public:
  static constexpr double kFactor = 4.0;  // rise > kFactor x the allowed plateau change
  static constexpr double kKeep = 0.9;    // and >= kKeep x the rise at t/2
  static constexpr double kFrom = 0.25;   // from kFrom x t_max on
  static constexpr double kHold = 1.1;    // held from t1 to kHold x t1

  bool update(const PlateauDetector& det, const PlateauDetector::Verdict& now, double t_max, double tol);
  double since() const { return since_; }
  const PlateauDetector::Verdict& half() const { return half_; }  // the test at t/2, last computed

 private:
  double since_ = -1;
  PlateauDetector::Verdict half_;
};

}  // namespace cdrheo::app
