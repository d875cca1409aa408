#include "contact/anderson.hpp"

#include <cmath>
#include <utility>

namespace cdrheo {

namespace {

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
  return s;
}

// Solves A x = b in place (A: n x n, row-major) by Gaussian elimination with
// partial pivoting; false if A is singular to working precision.
bool solve_small(std::vector<double>& A, std::vector<double>& b, int n) {
  for (int c = 0; c < n; ++c) {
    int piv = c;
    for (int r = c + 1; r < n; ++r)
      if (std::abs(A[r * n + c]) > std::abs(A[piv * n + c])) piv = r;
    if (!(std::abs(A[piv * n + c]) > 0.0)) return false;
    if (piv != c) {
      for (int k = 0; k < n; ++k) std::swap(A[c * n + k], A[piv * n + k]);
      std::swap(b[c], b[piv]);
    }
    for (int r = c + 1; r < n; ++r) {
      const double f = A[r * n + c] / A[c * n + c];
      for (int k = c; k < n; ++k) A[r * n + k] -= f * A[c * n + k];
      b[r] -= f * b[c];
    }
  }
  for (int c = n - 1; c >= 0; --c) {
    for (int k = c + 1; k < n; ++k) b[c] -= A[c * n + k] * b[k];
    b[c] /= A[c * n + c];
  }
  return true;
}

}  // namespace

void AndersonMixer::clear() {
  stored_ = head_ = 0;
  primed_ = false;
}

void AndersonMixer::push(std::vector<double>& g, const std::vector<double>& f, bool mix) {
  const std::size_t n = g.size();
  if (dF_.size() != static_cast<std::size_t>(depth_)) {
    dF_.assign(depth_, {});
    dG_.assign(depth_, {});
    gram_.assign(static_cast<std::size_t>(depth_) * depth_, 0.0);
  }
  if (primed_ && f_prev_.size() == n) {
    const int h = head_;
    auto& df = dF_[h];
    auto& dg = dG_[h];
    df.resize(n);
    dg.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      df[k] = f[k] - f_prev_[k];
      dg[k] = g[k] - g_prev_[k];
    }
    head_ = (head_ + 1) % depth_;
    if (stored_ < depth_) ++stored_;
    // The Gram matrix of the differences, one new row per push.
    for (int p = 0; p < stored_; ++p) gram_[h * depth_ + p] = gram_[p * depth_ + h] = dot(df, dF_[p]);
  } else {
    stored_ = head_ = 0;
  }
  f_prev_ = f;
  g_prev_ = g;
  primed_ = true;
  if (!mix || stored_ == 0) return;
  // Normal equations of min |f - dF gamma|, with a ridge of 1e-10 of the
  // trace that keeps nearly parallel differences from blowing gamma up.
  const int m = stored_;
  std::vector<double> A(static_cast<std::size_t>(m) * m), b(m);
  double trace = 0.0;
  for (int p = 0; p < m; ++p) {
    for (int q = 0; q < m; ++q) A[p * m + q] = gram_[p * depth_ + q];
    b[p] = dot(dF_[p], f);
    trace += A[p * m + p];
  }
  if (!(trace > 0.0)) return;
  for (int p = 0; p < m; ++p) A[p * m + p] += 1e-10 * trace;
  if (!solve_small(A, b, m)) return;
  for (int p = 0; p < m; ++p) {
    const auto& dg = dG_[p];
    for (std::size_t k = 0; k < n; ++k) g[k] -= b[p] * dg[k];
  }
}

}  // namespace cdrheo
