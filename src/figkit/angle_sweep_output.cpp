#include "figkit/angle_sweep_output.hpp"

#include <cstdio>
#include <limits>

#include "figkit/replica_output.hpp"
#include "io/table.hpp"

namespace cdrheo::app {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double status_code(const InclineSweepPoint& p) {
  return p.failed.empty() ? static_cast<double>(static_cast<int>(p.status)) : -1.0;
}

// The per-point columns shared by the table and the HDF5 datasets.
std::vector<std::pair<std::string, std::vector<double>>> sweep_columns(const InclineSweepOutcome& o) {
  std::vector<std::pair<std::string, std::vector<double>>> c;
  auto col = [&](const std::string& name, auto f) {
    std::vector<double> v;
    for (const auto& p : o.points) v.push_back(f(p));
    c.emplace_back(name, std::move(v));
  };
  col("theta_deg", [](const InclineSweepPoint& p) { return p.theta_deg; });
  col("mu", [](const InclineSweepPoint& p) { return p.mu; });
  col("H_D", [](const InclineSweepPoint& p) { return p.H_D; });
  col("status", status_code);
  col("steady", [](const InclineSweepPoint& p) { return p.steady() ? 1.0 : 0.0; });
  col("tan_theta", [](const InclineSweepPoint& p) { return p.tan_theta(); });
  // Untrusted steady flows keep their values here (steady = 0, trusted = 0).
  for (const auto& q : incline_sweep_quantities()) {
    col(q, [&](const InclineSweepPoint& p) { return p.has_bulk() ? p.bulk.at(q).mean : kNaN; });
    col(q + "_err", [&](const InclineSweepPoint& p) { return p.has_bulk() ? p.bulk.at(q).error : kNaN; });
  }
  col("t_steady", [](const InclineSweepPoint& p) { return p.t_steady; });
  col("accel_fraction", [](const InclineSweepPoint& p) { return p.accel_fraction; });
  col("y_surface_D", [](const InclineSweepPoint& p) { return p.y_surface_D; });
  col("n_mobile", [](const InclineSweepPoint& p) { return static_cast<double>(p.n_mobile); });
  col("capped_fraction", [](const InclineSweepPoint& p) { return p.capped_fraction; });
  col("max_overlap_over_D", [](const InclineSweepPoint& p) { return p.max_overlap_over_D; });
  col("sweeps_mean", [](const InclineSweepPoint& p) { return p.sweeps_mean; });
  col("trusted", [](const InclineSweepPoint& p) { return p.distrust_reason().empty() ? 1.0 : 0.0; });
  return c;
}

std::string status_name(const InclineSweepPoint& p) { return p.failed.empty() ? to_string(p.status) : "failed"; }

// The point's one-line message, with the reason when its solves are not trusted.
std::string message_with_trust(const InclineSweepPoint& p) {
  const std::string why = p.failed.empty() ? p.distrust_reason() : "";
  return why.empty() ? p.message : p.message + " [not trusted: " + why + "]";
}

// Every point's replicas (nullptr for a point that could not run), or none
// when every point ran once.
std::vector<const std::vector<measure::ReplicaValues>*> replica_lists(const InclineSweepOutcome& o) {
  std::vector<const std::vector<measure::ReplicaValues>*> lists;
  bool any = false;
  for (const auto& p : o.points) {
    lists.push_back(p.replicas.empty() ? nullptr : &p.replicas);
    any = any || !p.replicas.empty();
  }
  return any ? lists : std::vector<const std::vector<measure::ReplicaValues>*>{};
}

}  // namespace

void write_incline_sweep_table(const std::string& path, const InclineSweepOutcome& o,
                               const std::vector<std::string>& header) {
  std::vector<std::string> hdr = header;
  hdr.push_back("status codes: -1 failed, 0 steady, 1 stopped, 2 creeping, 3 accelerating, 4 decelerating, 5 drifting");
  hdr.push_back("steady = 1: status steady and trusted (< 1% of steps at the sweep cap, overlaps < 1e-3 <D>); the "
                "figures compare and fit only these");
  char line[96];
  std::snprintf(line, sizeof line, "steady angles: %g to %g deg", o.lowest_steady_deg(), o.highest_steady_deg());
  hdr.push_back(line);
  if (const auto lists = replica_lists(o); !lists.empty())
    for (const auto* l : lists)
      if (l) {
        hdr.push_back(replica_rule_text(l->size()) + ", over its steady and trusted replicas");
        break;
      }
  for (const auto& p : o.points) {
    std::snprintf(line, sizeof line, "theta=%g mu=%g H=%g %s: ", p.theta_deg, p.mu, p.H_D, status_name(p).c_str());
    hdr.push_back(line + message_with_trust(p));
  }
  std::vector<std::string> names;
  std::vector<std::vector<double>> cols;
  for (auto& [n, v] : sweep_columns(o)) {
    names.push_back(n);
    cols.push_back(std::move(v));
  }
  io::write_table(path, names, cols, hdr);
}

void write_incline_sweep_h5(io::H5Writer& h5, const std::string& group, const InclineSweepOutcome& o) {
  const std::string g = group == "/" ? "" : group;
  for (const auto& [n, v] : sweep_columns(o)) h5.dataset(g + "/" + n, v);
  h5.attr(g.empty() ? "/" : g, "status_codes",
          "-1 failed, 0 steady, 1 stopped, 2 creeping, 3 accelerating, 4 decelerating, 5 drifting");
  h5.attr(g.empty() ? "/" : g, "steady_range_lo_deg", o.lowest_steady_deg());
  h5.attr(g.empty() ? "/" : g, "steady_range_hi_deg", o.highest_steady_deg());
  for (std::size_t k = 0; k < o.points.size(); ++k) {
    h5.attr(g.empty() ? "/" : g, "status_" + std::to_string(k), status_name(o.points[k]));
    h5.attr(g.empty() ? "/" : g, "message_" + std::to_string(k), message_with_trust(o.points[k]));
  }
  if (const auto lists = replica_lists(o); !lists.empty())
    write_replicas_h5(h5, g + "/replicas", lists, incline_sweep_quantities());
}

}  // namespace cdrheo::app
