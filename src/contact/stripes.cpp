#include "contact/stripes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cdrheo {

namespace {

template <class T>
void permute(std::vector<T>& v, const std::vector<std::size_t>& order) {
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  v.swap(out);
}

}  // namespace

int stripe_count(double L, double cutoff, int max_stripes) {
  int S = std::min(max_stripes, static_cast<int>(std::floor(L / cutoff)));
  S -= S % 2;
  return S < 4 ? 0 : S;
}

int schedule_by_stripes(ContactSet& c, const Grains& g, double L, double cutoff, int max_stripes) {
  c.class_begin.clear();
  c.phase_begin.clear();
  const int S = stripe_count(L, cutoff, max_stripes);
  if (S == 0) return 0;
  const double h = L / S;
  auto stripe = [&](std::uint32_t k) { return std::clamp(static_cast<int>((g.y[k] + L / 2) / h), 0, S - 1); };

  // Class of stripe k at position k/2 (even k: phase 0) or S/2 + k/2 (odd k: phase 1).
  const std::size_t n = c.size();
  std::vector<int> cls(n);
  for (std::size_t k = 0; k < n; ++k) {
    const int a = stripe(c.i[k]), b = stripe(c.j[k]);
    int lower;
    if (a == b) lower = a;
    else if ((b - a + S) % S == 1) lower = a;
    else if ((a - b + S) % S == 1) lower = b;
    else throw std::logic_error("contact spans non-adjacent stripes: stripe height below the cutoff");
    cls[k] = lower % 2 == 0 ? lower / 2 : S / 2 + lower / 2;
  }
  std::vector<std::size_t> count(S + 1, 0);
  for (int x : cls) ++count[x + 1];
  for (int k = 0; k < S; ++k) count[k + 1] += count[k];
  c.class_begin = count;
  std::vector<std::size_t> order(n), fill(count.begin(), count.end() - 1);
  for (std::size_t k = 0; k < n; ++k) order[fill[cls[k]]++] = k;  // stable
  permute(c.i, order);
  permute(c.j, order);
  for (auto* v : {&c.nx, &c.ny, &c.dist, &c.gap, &c.dy, &c.inv_wn, &c.inv_wt, &c.bias_n, &c.bias_t, &c.pn, &c.pt})
    permute(*v, order);
  c.phase_begin = {0, static_cast<std::size_t>(S / 2), static_cast<std::size_t>(S)};
  return S;
}

}  // namespace cdrheo
