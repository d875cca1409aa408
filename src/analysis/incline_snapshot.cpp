#include "analysis/incline_snapshot.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "base/error.hpp"
#include "measure/profiles.hpp"

namespace cdrheo::app {

namespace {

// Packing fraction of the bulk slabs: profiles of the one configuration.
void bulk_packing(const InclinePoint& pt, const InclineResult& r, InclineSnapshotStats& s) {
  measure::SlabGrid grid;
  grid.y0 = 0;
  grid.h = pt.slab_D * pt.material.mean_diameter();
  grid.n = static_cast<int>(std::ceil(s.top / grid.h)) + 1;
  measure::ProfileSums ps(grid, r.pile.Lx);
  ContactSet none;
  measure::accumulate_profiles(ps, r.snapshot, none, pt.incline.dt, false);
  const measure::Profiles P = measure::compute_profiles(ps);
  double nu_sum = 0, nu_sq = 0;
  int nb = 0;
  for (int k : r.bulk_slabs)
    if (k < grid.n) {
      nu_sum += P.nu[k];
      nu_sq += P.nu[k] * P.nu[k];
      ++nb;
    }
  if (nb < 2) throw Error("the snapshot has no bulk slabs");
  s.bulk_slabs = nb;
  s.nu_bulk = nu_sum / nb;
  s.nu_sd = std::sqrt(std::max(0.0, nu_sq / nb - s.nu_bulk * s.nu_bulk) * nb / (nb - 1));
}

}  // namespace

InclineSnapshotStats incline_snapshot_stats(const InclinePoint& pt, const InclineResult& r) {
  const Grains& g = r.snapshot;
  InclineSnapshotStats s;
  double area = 0, flux = 0;
  for (std::size_t k = 0; k < g.size(); ++k)
    if (g.inv_m[k] != 0.0) {
      s.top = std::max(s.top, g.y[k] + g.r[k]);
      area += g.r[k] * g.r[k];
      flux += g.r[k] * g.r[k] * g.vx[k];
    }
  s.u_mean = flux / area;
  bulk_packing(pt, r, s);
  std::vector<double> qa;
  for (std::size_t k = 0; k < r.series.t.size(); ++k)
    if (r.series.averaging[k] > 0) qa.push_back(r.series.flow_rate[k]);
  double qm = 0, qs = 0;  // the mean summed as q / n term by term
  for (double q : qa) qm += q / static_cast<double>(qa.size());
  for (double q : qa) qs += (q - qm) * (q - qm) / static_cast<double>(qa.size() - 1);
  s.window_rows = qa.size();
  s.flow_rate_rel_sd = std::sqrt(qs) / qm;
  return s;
}

}  // namespace cdrheo::app
