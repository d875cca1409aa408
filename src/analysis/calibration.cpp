#include "analysis/calibration.hpp"

#include <cmath>
#include <cstdio>

#include "base/error.hpp"
#include "core/rng.hpp"
#include "measure/replica_mean.hpp"
#include "measure/statistics.hpp"

namespace cdrheo::app {

namespace {

constexpr int kResamples = 2000;
constexpr std::uint64_t kBootstrapSeed = 20261217;

// The runs or groups a ratio is taken over: a mean and an error each.
struct Units {
  std::vector<double> mean, error;
};

// SD of the means^2 / mean error^2 over the units idx (indices into u).
double variance_ratio(const Units& u, const std::vector<std::size_t>& idx) {
  std::vector<double> means, variances;
  for (std::size_t i : idx) {
    means.push_back(u.mean[i]);
    variances.push_back(u.error[i] * u.error[i]);
  }
  const double sd = measure::sd(means);
  return sd * sd / measure::mean(variances);
}

std::vector<std::size_t> all_of(const Units& u) {
  std::vector<std::size_t> idx(u.mean.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  return idx;
}

std::vector<std::size_t> resample(const Units& u, Rng& rng) {
  std::vector<std::size_t> idx(u.mean.size());
  for (auto& i : idx) i = static_cast<std::size_t>(rng.uniform() * static_cast<double>(u.mean.size()));
  return idx;
}

Units groups_of(const std::vector<double>& means, const std::vector<double>& errors, int group) {
  Units u;
  const std::size_t g = static_cast<std::size_t>(group);
  for (std::size_t k = 0; k + g <= means.size(); k += g) {
    std::vector<measure::MeanError> runs;
    for (std::size_t r = k; r < k + g; ++r) runs.push_back({means[r], errors[r], 1, 1});
    const measure::MeanError c = measure::combine_replicas(runs).value;
    u.mean.push_back(c.mean);
    u.error.push_back(c.error);
  }
  return u;
}

// Ratios (sqrt of variance ratios) of several unit lists pooled, and their
// bootstrap uncertainty; one list gives that list's ratio.
Ratio pooled_ratio(const std::vector<const Units*>& lists, Rng& rng) {
  auto pooled = [&](auto pick) {
    double s = 0;
    for (const Units* u : lists) s += variance_ratio(*u, pick(*u));
    return std::sqrt(s / static_cast<double>(lists.size()));
  };
  Ratio r;
  r.value = pooled(all_of);
  double s = 0, s2 = 0;
  for (int b = 0; b < kResamples; ++b) {
    const double v = pooled([&](const Units& u) { return resample(u, rng); });
    s += v;
    s2 += v * v;
  }
  const double m = s / kResamples;
  r.uncertainty = std::sqrt(std::max(0.0, s2 / kResamples - m * m));
  return r;
}

}  // namespace

Calibration calibrate(const std::vector<ReplicaSample>& samples, int group) {
  if (group < 2) throw Error("calibrate: groups of at least 2 replicas");
  Calibration c;
  c.group = group;
  Rng rng(kBootstrapSeed);
  // Per quantity and method, the units of every point (for the pooled ratios).
  std::vector<std::pair<std::string, ErrorMethod>> order;
  std::map<std::pair<std::string, ErrorMethod>, std::vector<std::pair<Units, Units>>> by_quantity;
  for (const ReplicaSample& s : samples) {
    if (s.means.size() < 2 * static_cast<std::size_t>(group))
      throw Error("calibrate: " + s.point + " " + s.quantity + " has " + std::to_string(s.means.size()) +
                  " replicas, fewer than two groups of " + std::to_string(group));
    for (ErrorMethod m : error_methods()) {
      const Units single{s.means, s.errors.at(m)};
      const Units grouped = groups_of(s.means, s.errors.at(m), group);
      CalibrationEntry e{s.point, s.quantity, m, static_cast<int>(s.means.size()),
                         static_cast<int>(grouped.mean.size()), pooled_ratio({&single}, rng),
                         pooled_ratio({&grouped}, rng)};
      c.entries.push_back(e);
      const auto key = std::make_pair(s.quantity, m);
      if (!by_quantity.count(key)) order.push_back(key);
      by_quantity[key].push_back({single, grouped});
    }
  }
  for (const auto& key : order) {
    std::vector<const Units*> singles, groups;
    for (const auto& [s, g] : by_quantity[key]) {
      singles.push_back(&s);
      groups.push_back(&g);
    }
    c.pooled.push_back({key.first, key.second, static_cast<int>(singles.size()), pooled_ratio(singles, rng),
                        pooled_ratio(groups, rng)});
  }
  return c;
}

std::string calibration_table(const Calibration& c, const std::vector<std::string>& header, bool per_point) {
  std::string out;
  for (const auto& h : header) out += "# " + h + "\n";
  char line[256];
  std::snprintf(line, sizeof line,
                "# ratio = SD of independent means / rms of the errors reported for them (1: honest), _unc its "
                "bootstrap uncertainty; single: one run each; grouped: means of %d replicas as the figures combine "
                "them%s\n",
                c.group, per_point ? "" : "; pooled over the points of each quantity");
  out += line;
  if (!per_point) {
    out += "# quantity method points single single_unc grouped grouped_unc\n";
    for (const PooledRatio& p : c.pooled) {
      std::snprintf(line, sizeof line, "%-22s %-9s %2d %6.3f %6.3f %6.3f %6.3f\n", p.quantity.c_str(),
                    to_string(p.method).c_str(), p.points, p.single.value, p.single.uncertainty, p.grouped.value,
                    p.grouped.uncertainty);
      out += line;
    }
    return out;
  }
  out += "# point quantity method runs groups single single_unc grouped grouped_unc\n";
  for (const CalibrationEntry& e : c.entries) {
    std::snprintf(line, sizeof line, "%-30s %-22s %-9s %3d %3d %6.3f %6.3f %6.3f %6.3f\n", e.point.c_str(),
                  e.quantity.c_str(), to_string(e.method).c_str(), e.runs, e.groups, e.single.value,
                  e.single.uncertainty, e.grouped.value, e.grouped.uncertainty);
    out += line;
  }
  return out;
}

std::string samples_table(const std::vector<ReplicaSample>& samples, const std::vector<std::string>& header) {
  std::string out;
  for (const auto& h : header) out += "# " + h + "\n";
  out += "# point quantity replica mean";
  for (ErrorMethod m : error_methods()) out += " err_" + to_string(m);
  out += "\n";
  char line[128];
  for (const ReplicaSample& s : samples)
    for (std::size_t r = 0; r < s.means.size(); ++r) {
      out += s.point + " " + s.quantity + " " + std::to_string(r);
      std::snprintf(line, sizeof line, " %.17g", s.means[r]);
      out += line;
      for (ErrorMethod m : error_methods()) {
        std::snprintf(line, sizeof line, " %.17g", s.errors.at(m)[r]);
        out += line;
      }
      out += "\n";
    }
  return out;
}

}  // namespace cdrheo::app
