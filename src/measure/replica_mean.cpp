#include "measure/replica_mean.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "base/error.hpp"
#include "measure/statistics.hpp"

namespace cdrheo::measure {

ReplicaMean combine_replicas(const std::vector<MeanError>& runs) {
  if (runs.empty()) throw Error("combine_replicas: no replica");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::size_t r = runs.size();
  if (r == 1) return {runs[0], 1, nan, runs[0].error};

  const double R = static_cast<double>(r);
  std::vector<double> means, variances;
  std::size_t n = 0, block = 0;
  for (const MeanError& m : runs) {
    means.push_back(m.mean);
    variances.push_back(m.error * m.error);
    n += m.n;
    block = std::max(block, m.block_size);
  }
  const double mean = measure::mean(means), within_var = measure::mean(variances);
  const double scatter_sd = sd(means), scatter_var = scatter_sd * scatter_sd;

  // A NaN within-run error (a replica too short to have one) leaves the scatter alone.
  const double var = std::isnan(within_var) ? scatter_var : std::max(within_var, scatter_var);
  return {{mean, std::sqrt(var / R), n, block}, static_cast<int>(r), std::sqrt(scatter_var / R),
          std::sqrt(within_var / R)};
}

ReplicaMean combine_replicas(const std::vector<ReplicaValues>& replicas, const std::string& name) {
  std::vector<MeanError> runs;
  for (const ReplicaValues& r : replicas) {
    const auto it = r.values.find(name);
    if (it == r.values.end())
      throw Error("combine_replicas: the replica of seed " + std::to_string(r.seed) + " has no " + name);
    runs.push_back(it->second);
  }
  return combine_replicas(runs);
}

}  // namespace cdrheo::measure
