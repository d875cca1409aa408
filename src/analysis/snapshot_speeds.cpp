#include "analysis/snapshot_speeds.hpp"

#include <cmath>

#include "base/error.hpp"
#include "measure/mechanics.hpp"
#include "measure/statistics.hpp"

namespace cdrheo::app {

std::vector<double> speed_over_sqrtT(const Grains& g, double& T) {
  const std::size_t n = g.size();
  double mx = 0, my = 0;
  for (std::size_t k = 0; k < n; ++k) {
    mx += g.vx[k];
    my += g.vy[k];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  T = granular_temperature(g, false);
  if (!(T > 0)) throw Error("the snapshot has no velocity fluctuations (T = 0): cannot scale the speeds");
  std::vector<double> s(n);
  for (std::size_t k = 0; k < n; ++k) s[k] = std::hypot(g.vx[k] - mx, g.vy[k] - my) / std::sqrt(T);
  return s;
}

SnapshotSpeeds snapshot_speeds(const ShearPointResult& r, const Snapshot& chosen) {
  SnapshotSpeeds s;
  for (const auto& sn : r.snapshots) {
    double T = 0;
    s.snap_means.push_back(measure::mean(speed_over_sqrtT(sn.grains, T)));
    s.snap_strain.push_back(sn.strain);
  }
  s.sd_snap = measure::sd(s.snap_means);
  s.speed = speed_over_sqrtT(chosen.grains, s.T);
  s.mean = measure::mean(s.speed);
  s.sd = measure::sd(s.speed);
  const double n = static_cast<double>(s.speed.size());
  double sd_q = 0, mq = 0;  // q's mean summed as q / n term by term
  for (double v : s.speed) mq += (v - s.mean * v * v / 2) / n;
  for (double v : s.speed) sd_q += (v - s.mean * v * v / 2 - mq) * (v - s.mean * v * v / 2 - mq);
  s.se_grains = std::sqrt(sd_q / (n - 1)) / std::sqrt(n);
  return s;
}

}  // namespace cdrheo::app
