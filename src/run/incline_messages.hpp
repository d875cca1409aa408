#pragma once
// The one-line verdicts of an incline run, as stored with the point and
// printed by the drivers. Where a verdict suggests a longer or later test,
// it names the input and both spellings of its option: --t-max in the
// single-run incline drivers, --incline-t-max in the sweep drivers.
#include <string>

#include "run/flow_verdict.hpp"

namespace cdrheo::app {

// "theta = 12 deg, mu = 0, H = 20 <D>": which point a message is about.
std::string incline_where(double theta_deg, double mu, double H_D);

// " (--t-max; --incline-t-max in the sweep drivers)" for name "t-max".
std::string incline_option(const std::string& name);

std::string stopped_message(const std::string& where, double t, double ke);
std::string accelerating_early_message(const std::string& where, double since, double t,
                                       const PlateauDetector::Verdict& now, const PlateauDetector::Verdict& half);
std::string creeping_message(const std::string& where, double t, double ke, double ke_rest, double ke_flow);
// No plateau by t_max (or grains moving more than <D>/2 per step).
std::string no_plateau_message(const std::string& where, double t, const PlateauDetector::Verdict& v,
                               bool too_fast);
// The plateau did not hold over the averaging window: the layer's momentum
// changed too much (accel_fraction beyond accel_tol) or the window's halves
// disagree (drift). A longer t_max cannot change this verdict, which is
// taken over [t_steady, t_steady + t_avg]: a later plateau test (t_min) or a
// longer average (t_avg) may.
std::string drifting_momentum_message(const std::string& where, double t_steady, double accel_fraction,
                                      double accel_tol, const PlateauDetector::Verdict& drift);
std::string drifting_halves_message(const std::string& where, double t_steady, const PlateauDetector::Verdict& drift);
std::string steady_message(const std::string& where, double t_steady, double t_natural, double t_avg);

}  // namespace cdrheo::app
