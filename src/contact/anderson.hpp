#pragma once
// Anderson acceleration (type II) of a fixed-point iteration x <- G(x). From
// the last m differences of iterates g_k = G(x_k) and residuals
// f_k = g_k - x_k, the mixed iterate is
//   x_{k+1} = g_k - dG gamma,   gamma = argmin |f_k - dF gamma|_2,
// a least-squares problem in m unknowns (normal equations with a small
// ridge, solved by Eigen's LDLT). Serial, in a fixed order: the same inputs
// give the same bits.
#include <vector>

namespace cdrheo {

class AndersonMixer {
 public:
  explicit AndersonMixer(int depth = 5) : depth_(depth) {}

  int depth() const { return depth_; }
  // Forgets the history (a restart).
  void clear();
  // Records g = G(x_k) and f = G(x_k) - x_k. With mix, replaces g by the
  // mixed iterate (g itself while fewer than one difference is stored).
  void push(std::vector<double>& g, const std::vector<double>& f, bool mix);

 private:
  int depth_;
  int stored_ = 0, head_ = 0;                 // differences kept; next slot of the ring
  std::vector<std::vector<double>> dF_, dG_;  // ring of f and g differences
  std::vector<double> gram_;                  // dF_p . dF_q, depth x depth
  std::vector<double> f_prev_, g_prev_;
  bool primed_ = false;                       // f_prev_, g_prev_ hold the last push
};

}  // namespace cdrheo
