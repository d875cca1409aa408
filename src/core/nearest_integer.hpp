#pragma once
// std::nearbyint in the default rounding mode (to nearest, ties to even),
// inlined: baseline x86-64 has no rounding instruction, so the library call
// and the registers it spills cost more than the pair test around it in the
// cell-list search. Adding and removing 1.5 * 2^52 leaves exactly the
// integer nearest q for |q| < 2^51, the value nearbyint gives (a zero
// comes out +0 where nearbyint may give -0, which dx -= L * it cannot show
// unless dx is itself -0); larger or non-finite q take the library.
#include <cmath>

namespace cdrheo {

inline double nearest_integer(double q) {
  constexpr double shifter = 6755399441055744.0;  // 1.5 * 2^52
  if (!(std::abs(q) < 2251799813685248.0)) return std::nearbyint(q);  // 2^51
  return (q + shifter) - shifter;
}

}  // namespace cdrheo
