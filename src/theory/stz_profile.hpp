#pragma once
// Profile chi2 of the STZ fit and the profile-likelihood intervals from it.
//
// With each point's error held at sigma (the free fit's effective errors,
// as for the upper limit on 1/zeta: the surface whose minimum is the free
// fit and whose curvature is its covariance), the chi2
//   S(A, kappa, c) = sum_k ((y_k - f(s_k)) / sigma_k)^2
// is minimised over the other parameters with one held, inside the physical
// region c >= 0 (and A >= 0). At fixed kappa the curve is linear in A and
// B = A c, so each profile is a search over kappa alone around a
// closed-form inner solve:
//   kappa held: (A, B) by least squares with A, B >= 0;
//   c held:     A by least squares;
//   A held:     B by least squares, B >= 0 (c = B / A);
//   s* held:    c = s* tanh(kappa s*) (the definition of s*), then A.
// The search over kappa takes the lowest point of a log grid of kappa s_max
// from 1e-8 to 100 (250 nodes, so several minima are compared, not just the
// nearest one) and refines it by Brent's method.
#include <functional>
#include <vector>

#include "theory/stz.hpp"

namespace cdrheo::theory {

// The quantity a profile holds.
enum class StzProfiled { A, kappa, inv_zeta, s_star };

class StzHeldChi2 {
 public:
  // cdrheo::Error for data or errors fit_stz would refuse.
  StzHeldChi2(const StzData& d, const std::vector<double>& sigma);
  // The minimum of S with `which` held at value (> 0; c and s* >= 0).
  StzProfilePoint at(StzProfiled which, double value) const;
  // The minimum of S over c >= 0 with kappa s_max in [lo, hi] (within the grid's range).
  StzProfilePoint minimum(double lo, double hi) const;
  double max_kappa() const { return max_kappa_; }

  // The model's columns at one kappa, a_k = sinh(kappa s_k) and
  // b_k = cosh(kappa s_k) / s_k, and their sums weighted by w_k = 1/sigma_k^2.
  struct Columns {
    std::vector<double> a, b;
    double aa = 0, ab = 0, bb = 0, ay = 0, by = 0;
  };
  // An inner solve: the curve f = A a - B b (c = B / A).
  struct Linear {
    double A = 0, B = 0;
  };

 private:
  Columns columns(double kappa) const;
  // From the residuals themselves: the sums' quadratic form loses every digit
  // where A a and B b are large and nearly cancel.
  double chi2(const Columns& m, const Linear& f) const;
  StzProfilePoint point(const Columns& m, const Linear& f, double kappa) const;
  StzProfilePoint minimise_over_kappa(const std::function<Linear(const Columns&, double)>& inner, std::size_t first,
                                      std::size_t last) const;
  std::vector<double> s_, y_, w_;
  double s_max_ = 0, max_kappa_ = 0;
  std::vector<double> grid_;  // ln kappa
  std::vector<Columns> grid_columns_;
};

// Bracketing steps of the interval search away from the minimum: relative
// for A and kappa (steps in their logarithm), absolute for c and s*.
struct StzProfileSteps {
  double A = 0.1, kappa = 0.1, c = 1e-3, s_star = 1e-3;
};

// The interval {value: profile chi2 <= best.chi2 + delta} of one quantity,
// one per delta (ascending), around best, the minimum of S over c >= 0, with
// first bracketing step `step`. Each end is the first crossing going out
// from the minimum, bracketed by doubling steps and found by Brent's method
// (relative 1e-9; the search for a larger delta goes on from the crossing of
// the smaller one). Without a crossing a search stops at 1e4 times or 1e-4
// times the best A or kappa, at kappa s_max = 100, c = 10 or s* = 10 (end
// open: infinity or 0), or at 1e-6 of the first step above c = 0 or s* = 0:
// then the end is 0, `boundary` if c = 0 (s* = 0) itself is inside, else
// `open` (c -> 0+ allowed only along kappa -> 0: zeta unbounded, s* not).
// StzFitFailed if the profile falls below best.chi2 (a lower minimum: best
// is not the fit's minimum).
std::vector<StzInterval> stz_profile_interval(const StzHeldChi2& S, const StzProfilePoint& best, StzProfiled which,
                                              double step, const std::vector<double>& deltas);

// The intervals of A, kappa, c, zeta (= 1/c, ends swapped) and theta*
// (= atan s*), one set per delta.
std::vector<StzProfileIntervals> stz_profile_intervals(const StzHeldChi2& S, const StzProfilePoint& best,
                                                       const StzProfileSteps& steps, const std::vector<double>& deltas);

}  // namespace cdrheo::theory
