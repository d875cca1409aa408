#include "theory/stz_profile.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "base/error.hpp"
#include "theory/solve1d.hpp"

namespace cdrheo::theory {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The kappa grid, in kappa s_max: from a straight line (A sinh(kappa s) ~
// A kappa s with A up to 1e4 times a typical value) to far beyond any
// measured branch (kappa s ~ 1), where the sums of sinh^2 still fit a double.
constexpr double kGridLow = 1e-8, kGridHigh = 100.0;
constexpr int kGridNodes = 250;

using Columns = StzHeldChi2::Columns;
using Linear = StzHeldChi2::Linear;

// c held: f = A (a - c b), A >= 0.
Linear with_c(const Columns& m, double c) {
  const double num = m.ay - c * m.by, den = m.aa - 2 * c * m.ab + c * c * m.bb;
  const double A = num > 0 && den > 0 ? num / den : 0.0;
  return {A, A * c};
}

// A held: f = A a - B b, B >= 0.
Linear with_A(const Columns& m, double A) { return {A, m.bb > 0 ? std::max(0.0, (A * m.ab - m.by) / m.bb) : 0.0}; }

// kappa held: A, B >= 0. The problem is convex: its minimum is the free one
// if that is feasible, else on an edge; with every y, a, b > 0 the edge
// A = 0 holds only the origin, so it is the edge B = 0 (A = ay / aa > 0).
Linear with_kappa(const Columns& m) {
  const double det = m.aa * m.bb - m.ab * m.ab;
  if (det > 0) {
    const double A = (m.bb * m.ay - m.ab * m.by) / det, B = (m.ab * m.ay - m.aa * m.by) / det;
    if (A > 0 && B >= 0) return {A, B};
  }
  return {m.aa > 0 ? std::max(0.0, m.ay / m.aa) : 0.0, 0.0};
}

}  // namespace

StzHeldChi2::StzHeldChi2(const StzData& d, const std::vector<double>& sigma) : s_(d.s), y_(d.y) {
  if (sigma.size() != d.s.size() || d.y.size() != d.s.size() || d.s.empty())
    throw Error("STZ profile: one error per point needed");
  double s_max = 0;
  for (std::size_t k = 0; k < d.s.size(); ++k) {
    if (!(sigma[k] > 0) || !std::isfinite(sigma[k])) throw Error("STZ profile: errors must be positive and finite");
    if (!(d.s[k] > 0) || !std::isfinite(d.s[k]) || !(d.y[k] > 0) || !std::isfinite(d.y[k]))
      throw Error("STZ profile needs positive finite sigma/p and gd/sqrt(T)");
    w_.push_back(1.0 / (sigma[k] * sigma[k]));
    s_max = std::max(s_max, d.s[k]);
  }
  s_max_ = s_max;
  max_kappa_ = kGridHigh / s_max;
  const double lo = std::log(kGridLow / s_max), hi = std::log(max_kappa_);
  for (int j = 0; j < kGridNodes; ++j) {
    grid_.push_back(lo + (hi - lo) * j / (kGridNodes - 1));
    grid_columns_.push_back(columns(std::exp(grid_.back())));
  }
}

StzHeldChi2::Columns StzHeldChi2::columns(double kappa) const {
  Columns m;
  for (std::size_t k = 0; k < w_.size(); ++k) {
    const double s = s_[k], y = y_[k], a = std::sinh(kappa * s), b = std::cosh(kappa * s) / s, w = w_[k];
    m.a.push_back(a), m.b.push_back(b);
    m.aa += w * a * a, m.ab += w * a * b, m.bb += w * b * b;
    m.ay += w * a * y, m.by += w * b * y;
  }
  return m;
}

double StzHeldChi2::chi2(const Columns& m, const Linear& f) const {
  double sum = 0;
  for (std::size_t k = 0; k < w_.size(); ++k) {
    const double r = y_[k] - f.A * m.a[k] + f.B * m.b[k];
    sum += w_[k] * r * r;
  }
  return sum;
}

StzProfilePoint StzHeldChi2::point(const Columns& m, const Linear& f, double kappa) const {
  return {f.A, kappa, f.A > 0 ? f.B / f.A : 0.0, chi2(m, f)};
}

StzProfilePoint StzHeldChi2::at(StzProfiled which, double value) const {
  const bool positive = which == StzProfiled::A || which == StzProfiled::kappa;
  if (!std::isfinite(value) || value < 0 || (positive && value == 0))
    throw Error("STZ profile: A and kappa must be positive and finite, 1/zeta and s* finite and >= 0");
  if (which == StzProfiled::kappa) {
    if (value > max_kappa_) throw Error("STZ profile: kappa sigma/p beyond " + std::to_string(kGridHigh));
    const Columns m = columns(value);
    return point(m, with_kappa(m), value);
  }
  const auto inner = [which, value](const Columns& m, double kappa) {
    if (which == StzProfiled::A) return with_A(m, value);
    if (which == StzProfiled::inv_zeta) return with_c(m, value);
    return with_c(m, value * std::tanh(kappa * value));  // s* held
  };
  return minimise_over_kappa(inner, 0, grid_.size() - 1);
}

StzProfilePoint StzHeldChi2::minimum(double lo, double hi) const {
  std::size_t first = 0, last = grid_.size() - 1;
  while (first < last && grid_[first] < std::log(lo / s_max_)) ++first;
  while (last > first && grid_[last] > std::log(hi / s_max_)) --last;
  return minimise_over_kappa([](const Columns& m, double) { return with_kappa(m); }, first, last);
}

// The lowest grid node of [first, last], refined by Brent's method between its neighbours.
StzProfilePoint StzHeldChi2::minimise_over_kappa(const std::function<Linear(const Columns&, double)>& inner,
                                                 std::size_t first, std::size_t last) const {
  std::size_t j = first;
  std::vector<double> chi2_at(grid_.size());
  for (std::size_t i = first; i <= last; ++i) {
    chi2_at[i] = chi2(grid_columns_[i], inner(grid_columns_[i], std::exp(grid_[i])));
    if (chi2_at[i] < chi2_at[j]) j = i;
  }
  double t = grid_[j];
  if (j > first && j < last && chi2_at[j] < chi2_at[j - 1] && chi2_at[j] < chi2_at[j + 1]) {
    const auto h = [&](double x) {
      const Columns m = columns(std::exp(x));
      return chi2(m, inner(m, std::exp(x)));
    };
    t = brent_minimum(h, grid_[j - 1], grid_[j], grid_[j + 1], 1e-7, "STZ profile over kappa").x;
  }
  const double kappa = std::exp(t);
  const Columns m = columns(kappa);
  return point(m, inner(m, kappa), kappa);
}

namespace {

// How a search moves one quantity: in its logarithm (A, kappa: positive, no
// physical boundary) or itself (c, s*: the boundary c = 0 at 0).
struct Axis {
  StzProfiled which;
  const char* name;
  bool log;
  double low, high;  // where the search stops, in the search coordinate
  double coordinate(double v) const { return log ? std::log(v) : v; }
  double value(double t) const { return log ? std::exp(t) : t; }
};

// c and s* stop 1e-6 of a first step above 0, then look at 0 itself: as
// c -> 0+ the profile may stay low along kappa -> 0, A -> infinity (where f
// tends to a s - b/s, with a finite yield), a limit the kappa grid cannot
// follow to c = 0, while at c = 0 (A sinh(kappa s)) it is higher.
Axis axis_of(const StzHeldChi2& S, StzProfiled which, double best, double step) {
  const double range = std::log(1e4);
  switch (which) {
    case StzProfiled::A:
      return {which, "A", true, std::log(best) - range, std::log(best) + range};
    case StzProfiled::kappa:
      return {which, "kappa", true, std::log(best) - range, std::min(std::log(best) + range, std::log(S.max_kappa()))};
    case StzProfiled::inv_zeta:
      return {which, "1/zeta", false, std::min(best, 1e-6 * step), 10.0};
    case StzProfiled::s_star:
      break;
  }
  return {which, "s*", false, std::min(best, 1e-6 * step), 10.0};
}

struct End {
  double value;
  StzIntervalEnd kind;
};

// The first crossing of chi2_min + delta from t_from (below it) in direction dir.
End search(const Axis& axis, const std::function<double(double)>& excess, double t_from, double step, int dir) {
  double t_prev = t_from;
  for (double reach = step;; reach *= 2) {
    double t = t_from + dir * reach;
    const bool last = dir > 0 ? t >= axis.high : t <= axis.low;
    if (last) t = dir > 0 ? axis.high : axis.low;
    if (excess(axis.value(t)) > 0) {
      const double a = axis.value(t_prev), b = axis.value(t);
      return {brent_root(excess, std::min(a, b), std::max(a, b), "STZ profile interval", 1e-9), StzIntervalEnd::crossing};
    }
    if (last) {
      if (dir < 0 && !axis.log) return {0.0, excess(0.0) > 0 ? StzIntervalEnd::open : StzIntervalEnd::boundary};
      return {dir > 0 ? kInf : 0.0, StzIntervalEnd::open};
    }
    t_prev = t;
  }
}

double best_value(const StzProfilePoint& best, StzProfiled which) {
  switch (which) {
    case StzProfiled::A:
      return best.A;
    case StzProfiled::kappa:
      return best.kappa;
    case StzProfiled::inv_zeta:
      return best.inv_zeta;
    case StzProfiled::s_star:
      break;
  }
  return best.inv_zeta > 0 ? stz_yield_ratio({best.A, best.kappa, 1.0 / best.inv_zeta}) : 0.0;
}

}  // namespace

std::vector<StzInterval> stz_profile_interval(const StzHeldChi2& S, const StzProfilePoint& best, StzProfiled which,
                                              double step, const std::vector<double>& deltas) {
  const double v0 = best_value(best, which);
  const Axis axis = axis_of(S, which, v0, step);
  const double tol = 1e-6 * std::max(1.0, best.chi2);
  double delta = 0;
  const std::function<double(double)> excess = [&](double v) {
    const double rise = S.at(which, v).chi2 - best.chi2;
    if (rise < -tol)
      throw StzFitFailed(std::string("STZ fit: the profile chi2 at ") + axis.name + " = " + std::to_string(v) +
                         " lies " + std::to_string(-rise) + " below the fit's minimum (a second minimum)");
    return rise - delta;
  };
  std::vector<StzInterval> out;
  End lo{v0, StzIntervalEnd::crossing}, hi = lo;
  for (double d : deltas) {
    delta = d;
    // A wider interval goes on from the narrower one's crossings (or shares its boundary or open end).
    if (lo.kind == StzIntervalEnd::crossing) lo = search(axis, excess, axis.coordinate(lo.value), step, -1);
    if (hi.kind == StzIntervalEnd::crossing) hi = search(axis, excess, axis.coordinate(hi.value), step, +1);
    out.push_back({lo.value, hi.value, lo.kind, hi.kind});
  }
  return out;
}

std::vector<StzProfileIntervals> stz_profile_intervals(const StzHeldChi2& S, const StzProfilePoint& best,
                                                       const StzProfileSteps& steps, const std::vector<double>& deltas) {
  const auto A = stz_profile_interval(S, best, StzProfiled::A, steps.A, deltas);
  const auto kappa = stz_profile_interval(S, best, StzProfiled::kappa, steps.kappa, deltas);
  const auto c = stz_profile_interval(S, best, StzProfiled::inv_zeta, steps.c, deltas);
  const auto s_star = stz_profile_interval(S, best, StzProfiled::s_star, steps.s_star, deltas);
  std::vector<StzProfileIntervals> out;
  for (std::size_t i = 0; i < deltas.size(); ++i) {
    // zeta = 1/c: c's lower end 0 (boundary) is zeta = infinity, an open c = infinity is zeta = 0.
    const StzInterval zeta{1.0 / c[i].hi, 1.0 / c[i].lo, c[i].hi_end, c[i].lo_end};
    const StzInterval theta{std::atan(s_star[i].lo), std::atan(s_star[i].hi), s_star[i].lo_end, s_star[i].hi_end};
    out.push_back({deltas[i], A[i], kappa[i], c[i], zeta, theta});
  }
  return out;
}

}  // namespace cdrheo::theory
