#pragma once
// Contacts in structure-of-arrays form: the NLGS hot loop reads only the
// arrays it needs. A contact is an ordered pair i < j; n points from i to j,
// t is n rotated by +90 degrees. P_n, P_t are the impulses i exerts on j
// over one time step (j receives +P, i receives -P).
#include <cstdint>
#include <vector>

namespace cdrheo {

struct ContactSet {
  std::vector<std::uint32_t> i, j;
  std::vector<double> nx, ny;     // unit normal i -> j
  std::vector<double> dist;       // centre distance |l|
  std::vector<double> gap;        // dist - r_i - r_j
  std::vector<double> dy;         // y component of the branch vector (image-aware)
  std::vector<double> inv_wn;     // 1 / W_nn
  std::vector<double> inv_wt;     // 1 / W_tt (frictional path only)
  std::vector<double> bias_n;     // u_n = H^T v + bias_n must be >= 0 (gap/dt + affine part)
  std::vector<double> bias_t;     // affine + streaming-rotation part of u_t
  std::vector<double> pn, pt;     // impulses (warm-started)

  // Schedule for the parallel solver (contact/stripes.hpp): contacts grouped
  // in classes [class_begin[k], class_begin[k+1]), and phases of classes
  // [phase_begin[q], phase_begin[q+1]) that share no grain, so the classes of
  // a phase can be swept at the same time. Empty: one class, serial.
  std::vector<std::size_t> class_begin, phase_begin;

  std::size_t size() const { return i.size(); }
  void resize(std::size_t n) {
    class_begin.clear();
    phase_begin.clear();
    i.resize(n);
    j.resize(n);
    for (auto* v : {&nx, &ny, &dist, &gap, &dy, &inv_wn, &inv_wt, &bias_n, &bias_t, &pn, &pt})
      v->resize(n);
  }
};

}  // namespace cdrheo
