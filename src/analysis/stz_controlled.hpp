#pragma once
// Figure 17's test (beyond the paper): the pressure-controlled points of a
// friction as predictions of the STZ fit to its fixed-volume points only
// (analysis/stz_analysis.hpp), and the numbers the yield-stress verdict
// rests on: whether the fit has a yield stress (zeta finite, s* > 0) and
// with what limits, how far down in gd/sqrt(T) each kind of point reaches,
// and what sigma/p the controlled points have there. Where the STZ fit
// finds no minimum (its iteration walks to the family's edge kappa -> 0,
// the paper study's mu = 0.4), the same test runs against that edge,
// gd/sqrt(T) = a s - b / s (theory/stz_linear_limit.hpp).
#include <string>
#include <vector>

#include "analysis/stz_analysis.hpp"
#include "store/shear_sweep.hpp"
#include "theory/stz_linear_limit.hpp"

namespace cdrheo::app {

// The edge of the STZ family fitted to a sweep's trusted fixed-volume points.
struct StzEdgeAnalysis {
  double mu = 0;
  std::vector<double> nu, s, s_err, y, y_err;  // trusted points, in sweep order
  theory::StzLinearLimit fit;
  std::vector<double> residual, s_on_curve;  // as in StzShearAnalysis
  std::string why;                           // the STZ fit's failure
};

// cdrheo::Error if the edge fit fails as well (fewer than 3 points, a <= 0).
StzEdgeAnalysis analyse_stz_edge(const SweepOutcome& fixed, double mu, const std::string& why);

struct StzControlledPrediction {
  double mu = 0;
  // The curve tested: the STZ fit, or (on_edge) the family's edge.
  bool on_edge = false;
  theory::StzLinearLimit edge;  // on_edge only
  // That curve's fit to the fixed-volume points.
  std::size_t fixed_points = 0;
  double fixed_chi2 = 0, fixed_p_value = 0;
  int fixed_dof = 0;
  // Trusted controlled points, in the sweep's order.
  std::vector<double> I, nu, s, s_err, y, y_err;
  std::vector<double> residual;    // (y - f(s)) / sqrt(y_err^2 + (f'(s) s_err)^2), as in the fit
  std::vector<double> s_on_curve;  // the curve's sigma/p at the point's gd/sqrt(T)
  double rms_residual = 0;         // NaN without points
  // The points as a test of the curve (nothing is fitted to them):
  // chi2 = sum of residual^2 on as many degrees of freedom as points, its
  // p-value, and the largest |residual| with its I.
  double chi2 = 0, p_value = 0, worst_residual = 0, worst_I = 0;
  // The curve's yield stress: s* (0 on the boundary 1/zeta = 0, or the edge
  // with b = 0) with its error. The STZ fit also has 1/zeta and s* with
  // their 95% profile-likelihood intervals (on the boundary [0, upper
  // limit]; inv_zeta_open_at_0: 1/zeta -> 0 is inside only along the edge
  // kappa -> 0, whose yield is finite) and how far the member with no yield
  // stress (1/zeta = 0 itself) lies above the minimum; within 3.841 no
  // yield stress is allowed at 95%. The edge allows none only at b = 0.
  bool at_boundary = false, no_yield_allowed95 = false, inv_zeta_open_at_0 = false;
  double s_star = 0, s_star_err = 0, inv_zeta = 0, inv_zeta_lo95 = 0, inv_zeta_hi95 = 0;
  double s_star_lo95 = 0, s_star_hi95 = 0, delta_chi2_no_yield = 0;
  // The lowest gd/sqrt(T) of the fixed-volume points and of the controlled
  // ones, sigma/p (with error) at the lowest controlled one and the curve's
  // sigma/p at its rate.
  double lowest_rate_fixed = 0, lowest_rate_controlled = 0, s_at_lowest = 0, s_at_lowest_err = 0,
         s_on_curve_at_lowest = 0;
};

StzControlledPrediction predict_controlled(const StzShearAnalysis& shear, const SweepOutcome& controlled);
StzControlledPrediction predict_controlled(const StzEdgeAnalysis& edge, const SweepOutcome& controlled);

// Below this p-value the controlled points are said to miss the curve.
inline constexpr double kPredictionMinPValue = 0.01;

// One paragraph: the curve and its yield stress, the residuals, and what
// the controlled points add (they test its limit only where they reach
// below the fixed-volume points).
std::string yield_stress_verdict(const StzControlledPrediction& p);

}  // namespace cdrheo::app
