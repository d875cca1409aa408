#include "figkit/replica_output.hpp"

#include <cstdint>
#include <limits>

#include "base/error.hpp"

namespace cdrheo::app {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::size_t replicas_per_point(const std::vector<const std::vector<measure::ReplicaValues>*>& points) {
  std::size_t r = 0;
  for (const auto* p : points)
    if (p) {
      if (r != 0 && p->size() != r) throw Error("write_replicas_h5: the points have different replica counts");
      r = p->size();
    }
  return r;
}

}  // namespace

std::string replica_rule_text(std::size_t replicas) {
  return "each point: the mean of its " + std::to_string(replicas) +
         " replicas (seeds seed, seed + 1, ...); its error: sqrt(max(mean within-run error^2, variance of the "
         "replica means) / " + std::to_string(replicas) + ")";
}

void write_replicas_h5(io::H5Writer& h5, const std::string& group,
                       const std::vector<const std::vector<measure::ReplicaValues>*>& points,
                       const std::vector<std::string>& quantities) {
  const std::size_t R = replicas_per_point(points);
  if (R == 0) return;
  h5.attr(group, "count", static_cast<std::int64_t>(R));
  h5.attr(group, "combination", replica_rule_text(R));
  std::vector<std::int64_t> seeds;
  for (const auto* p : points)
    for (std::size_t r = 0; r < R; ++r) seeds.push_back(p ? static_cast<std::int64_t>((*p)[r].seed) : -1);
  h5.dataset(group + "/seed", seeds);
  for (const std::string& q : quantities) {
    std::vector<double> value, error, scatter, within;
    for (const auto* p : points) {
      std::vector<measure::ReplicaValues> with_q;
      for (std::size_t r = 0; r < R; ++r) {
        const measure::MeanError* me = nullptr;
        if (p)
          if (const auto it = (*p)[r].values.find(q); it != (*p)[r].values.end()) me = &it->second;
        value.push_back(me ? me->mean : kNaN);
        error.push_back(me ? me->error : kNaN);
        if (me) with_q.push_back((*p)[r]);
      }
      const bool combined = with_q.size() >= 2;
      const measure::ReplicaMean m = combined ? measure::combine_replicas(with_q, q) : measure::ReplicaMean{};
      scatter.push_back(combined ? m.scatter_error : kNaN);
      within.push_back(combined ? m.within_error : kNaN);
    }
    h5.dataset(group + "/" + q, value);
    h5.dataset(group + "/" + q + "_err", error);
    h5.dataset(group + "/" + q + "_scatter_err", scatter);
    h5.dataset(group + "/" + q + "_within_err", within);
  }
  for (std::size_t k = 0; k < points.size(); ++k)
    for (std::size_t r = 0; r < R; ++r) {
      const std::string v = points[k] ? (*points[k])[r].verdict : "did not run";
      h5.attr(group, "verdict_" + std::to_string(k * R + r), v.empty() ? "trusted" : v);
    }
}

}  // namespace cdrheo::app
