#include "contact/anderson.hpp"

#include <Eigen/Dense>

namespace cdrheo {

namespace {

Eigen::Map<const Eigen::VectorXd> view(const std::vector<double>& v) {
  return {v.data(), static_cast<Eigen::Index>(v.size())};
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
    for (int p = 0; p < stored_; ++p) gram_[h * depth_ + p] = gram_[p * depth_ + h] = view(df).dot(view(dF_[p]));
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
  Eigen::MatrixXd A(m, m);
  Eigen::VectorXd b(m);
  for (int p = 0; p < m; ++p) {
    for (int q = 0; q < m; ++q) A(p, q) = gram_[p * depth_ + q];
    b(p) = view(dF_[p]).dot(view(f));
  }
  const double trace = A.trace();
  if (!(trace > 0.0)) return;
  A.diagonal().array() += 1e-10 * trace;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(A);
  if (ldlt.info() != Eigen::Success) return;
  const Eigen::VectorXd gamma = ldlt.solve(b);
  if (!gamma.allFinite()) return;
  Eigen::Map<Eigen::VectorXd> out(g.data(), static_cast<Eigen::Index>(n));
  for (int p = 0; p < m; ++p) out -= gamma(p) * view(dG_[p]);
}

}  // namespace cdrheo
