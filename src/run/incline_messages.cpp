#include "run/incline_messages.hpp"

#include <cmath>
#include <cstdio>

namespace cdrheo::app {

namespace {

constexpr std::size_t kLine = 640;

}  // namespace

std::string incline_where(double theta_deg, double mu, double H_D) {
  char b[128];
  std::snprintf(b, sizeof b, "theta = %g deg, mu = %g, H = %g <D>", theta_deg, mu, H_D);
  return b;
}

std::string incline_option(const std::string& name) {
  return " (--" + name + "; --incline-" + name + " in the sweep drivers)";
}

std::string stopped_message(const std::string& where, double t, double ke) {
  char m[kLine];
  std::snprintf(m, sizeof m,
                "%s: the pile came to rest %.4g time units after the tilt (KE %.3g <m> g <D> per grain): the "
                "angle is below the angle of repose, there is no steady flow to average",
                where.c_str(), t, ke);
  return m;
}

std::string accelerating_early_message(const std::string& where, double since, double t,
                                       const PlateauDetector::Verdict& now, const PlateauDetector::Verdict& half) {
  char m[kLine];
  std::snprintf(m, sizeof m,
                "%s: no steady flow: since t = %.4g the flow rate has risen between the last two quarters by more "
                "than %gx the allowed change and by at least %g%% of its rise at t/2 (at t = %.4g: %.2g%%, allowed "
                "%.2g%%; at t/2: %.2g%%): the growth is not slowing down, as it would on the way to a plateau; the "
                "layer keeps accelerating: the angle is above the steady range",
                where.c_str(), since, AccelerationWatch::kFactor, 100 * AccelerationWatch::kKeep, t,
                100 * now.q_change, 100 * now.q_allowed, 100 * half.q_change);
  return m;
}

std::string creeping_message(const std::string& where, double t, double ke, double ke_rest, double ke_flow) {
  char m[kLine];
  std::snprintf(m, sizeof m,
                "%s: no steady flow by t = %.4g: the pile neither stops nor flows (KE %.3g <m> g <D> per grain, "
                "between the rest threshold %.3g and the flow threshold %.3g): the angle is at the edge of the "
                "steady range (raise t_max%s to see which way it goes)",
                where.c_str(), t, ke, ke_rest, ke_flow, incline_option("t-max").c_str());
  return m;
}

std::string no_plateau_message(const std::string& where, double t, const PlateauDetector::Verdict& v,
                               bool too_fast) {
  const bool up = v.q_change > 0;
  const std::string advice = up ? "the layer keeps accelerating: the angle is above the steady range (or raise t_max" +
                                      incline_option("t-max") + ")"
                                : "the flow is still slowing down, perhaps towards a stop: raise t_max" +
                                      incline_option("t-max");
  char m[kLine];
  std::snprintf(m, sizeof m,
                "%s: no steady flow by t = %.4g: the flow rate still %s by %.2g%% between the last two quarters "
                "(allowed %.2g%%)%s; %s",
                where.c_str(), t, up ? "rises" : "falls", 100 * std::abs(v.q_change), 100 * v.q_allowed,
                too_fast ? ", and grains move more than <D>/2 per step" : "", advice.c_str());
  return m;
}

namespace {

// What may still find a steady flow after a drifting verdict.
std::string drifting_advice() {
  return "a later plateau test, t_min" + incline_option("t-min") + ", or a longer average, t_avg" +
         incline_option("t-avg") + ", may find one, or the angle has no steady flow";
}

}  // namespace

std::string drifting_momentum_message(const std::string& where, double t_steady, double accel_fraction,
                                      double accel_tol, const PlateauDetector::Verdict& drift) {
  char m[kLine];
  std::snprintf(m, sizeof m,
                "%s: the plateau found at t = %.4g did not hold over the averaging window: %.2g%% of the driving "
                "went into %s (allowed %.2g%%; flow rate %+.2g%% between its halves); %s",
                where.c_str(), t_steady, 100 * std::abs(accel_fraction),
                accel_fraction > 0 ? "acceleration" : "deceleration", 100 * accel_tol, 100 * drift.q_change,
                drifting_advice().c_str());
  return m;
}

std::string drifting_halves_message(const std::string& where, double t_steady, const PlateauDetector::Verdict& drift) {
  char m[kLine];
  std::snprintf(m, sizeof m,
                "%s: the plateau found at t = %.4g did not hold over the averaging window: between its halves the "
                "flow rate changed by %+.2g%%, the kinetic energy by %+.2g%% (allowed %.2g%%, %.2g%%: %gx the "
                "plateau tolerance or %g standard errors); %s",
                where.c_str(), t_steady, 100 * drift.q_change, 100 * drift.ke_change, 100 * drift.q_allowed,
                100 * drift.ke_allowed, PlateauDetector::kDriftTolFactor, PlateauDetector::kDriftSeFactor,
                drifting_advice().c_str());
  return m;
}

std::string steady_message(const std::string& where, double t_steady, double t_natural, double t_avg) {
  char m[kLine];
  std::snprintf(m, sizeof m, "%s: steady after %.4g time units (%.4g sqrt(<D>/g)), averaged over %.4g",
                where.c_str(), t_steady, t_steady / t_natural, t_avg);
  return m;
}

}  // namespace cdrheo::app
