#include "figkit/density_sweep_output.hpp"

#include <algorithm>
#include <cmath>

#include "figkit/replica_output.hpp"
#include "io/table.hpp"
#include "store/shear_record.hpp"

namespace cdrheo::app {

const std::vector<std::string>& sweep_quantities() { return shear_steady_names(); }

bool is_pressure_sweep(const SweepOutcome& o) {
  return std::any_of(o.results.begin(), o.results.end(),
                     [](const ShearPointResult& r) { return pressure_controlled(r.point.shear); });
}

namespace {

struct Columns {
  std::vector<std::string> names;
  std::vector<std::vector<double>> cols;
  std::vector<std::string> failures;
};

Columns columns(const SweepOutcome& o) {
  Columns c;
  const bool pc = is_pressure_sweep(o);
  const auto& quantities = shear_steady_names(pc);
  c.names = pc ? std::vector<std::string>{"I", "start_nu", "mu", "N", "trusted"}
               : std::vector<std::string>{"nu", "mu", "N", "trusted"};
  for (const auto& q : quantities) {
    c.names.push_back(q);
    c.names.push_back(q + "_err");
  }
  c.names.push_back("capped_fraction");
  c.names.push_back("max_overlap_over_D");
  c.names.push_back("relaxation_strain");  // mean over the replicas
  c.names.push_back("run_strain");         // of the longest replica
  if (pc) c.names.push_back("continues_I");  // the I of the point it continues; 0: from a packing at start_nu
  c.cols.resize(c.names.size());
  for (std::size_t k = 0; k < o.results.size(); ++k) {
    if (!o.failed[k].empty()) {
      c.failures.push_back(o.failed[k]);
      continue;
    }
    const ShearPointResult& r = o.results[k];
    std::size_t col = 0;
    const ShearPoint* from = r.point.start_from.get();
    if (pc) c.cols[col++].push_back(prescribed_inertial_number(r.point));
    c.cols[col++].push_back(from ? std::nan("") : r.point.nu);  // a continued run starts where the one before ended
    c.cols[col++].push_back(r.point.shear.mu);
    c.cols[col++].push_back(static_cast<double>(r.point.n));
    c.cols[col++].push_back(distrust_reason(r).empty() ? 1.0 : 0.0);
    for (const auto& q : quantities) {
      c.cols[col++].push_back(r.steady.at(q).mean);
      c.cols[col++].push_back(r.steady.at(q).error);
    }
    c.cols[col++].push_back(r.capped_fraction);
    c.cols[col++].push_back(r.max_overlap_over_D);
    c.cols[col++].push_back(r.relaxation_strain);
    c.cols[col++].push_back(r.window_to);
    if (pc) c.cols[col++].push_back(from ? prescribed_inertial_number(*from) : 0.0);
  }
  return c;
}

// The replicas of the points that ran, point after point (none when every point ran once).
std::vector<const std::vector<measure::ReplicaValues>*> replica_lists(const SweepOutcome& o) {
  std::vector<const std::vector<measure::ReplicaValues>*> lists;
  for (std::size_t k = 0; k < o.results.size(); ++k)
    if (o.failed[k].empty() && k < o.replicas.size() && !o.replicas[k].empty()) lists.push_back(&o.replicas[k]);
  return lists;
}

}  // namespace

void write_sweep_table(const std::string& path, const SweepOutcome& o, const std::vector<std::string>& header) {
  Columns c = columns(o);
  std::vector<std::string> h = header;
  for (const auto& f : c.failures) h.push_back("point not run: " + f);
  if (const auto lists = replica_lists(o); !lists.empty())
    h.push_back(replica_rule_text(lists.front()->size()));
  io::write_table(path, c.names, c.cols, h);
}

void write_sweep_h5(io::H5Writer& h5, const std::string& group, const SweepOutcome& o) {
  const Columns c = columns(o);
  for (std::size_t k = 0; k < c.names.size(); ++k) h5.dataset(group + "/" + c.names[k], c.cols[k]);
  h5.attr(group, "failed_points", static_cast<std::int64_t>(c.failures.size()));
  for (std::size_t k = 0; k < c.failures.size(); ++k) h5.attr(group, "failed_" + std::to_string(k), c.failures[k]);
  if (const auto lists = replica_lists(o); !lists.empty())
    write_replicas_h5(h5, group + "/replicas", lists, shear_steady_names(is_pressure_sweep(o)));
}


}  // namespace cdrheo::app
