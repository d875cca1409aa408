#include "run/checkpoint.hpp"

#include "run/state_io.hpp"
#include "base/error.hpp"
#include "io/h5file.hpp"
#include "io/provenance.hpp"

namespace cdrheo::app {

namespace {

std::vector<std::int64_t> widen(const std::vector<std::uint32_t>& v) { return {v.begin(), v.end()}; }
std::vector<std::uint32_t> narrow(const std::vector<std::int64_t>& v) {
  std::vector<std::uint32_t> out;
  for (auto x : v) out.push_back(static_cast<std::uint32_t>(x));
  return out;
}
std::vector<std::int64_t> keys(const std::vector<std::uint64_t>& v) { return {v.begin(), v.end()}; }

}  // namespace

void save_checkpoint(const std::string& path, const ShearCheckpoint& c) {
  io::H5Writer h5(path);
  h5.attr("/", "format", std::string("cdrheo shear checkpoint v2"));
  h5.attr("/", "cache_key", c.key);
  h5.attr("/", "code_version", io::code_version());
  const ShearState& s = c.sim;
  h5.attr("/state", "steps", s.steps);
  h5.attr("/state", "L", s.L);
  h5.attr("/state", "offset", s.offset);
  write_grains(h5, "/state/grains", s.grains);
  h5.dataset("/state/contacts/i", widen(s.ci));
  h5.dataset("/state/contacts/j", widen(s.cj));
  h5.dataset("/state/contacts/pn", s.pn);
  h5.dataset("/state/contacts/pt", s.pt);
  h5.dataset("/state/contacts/class_begin", std::vector<std::int64_t>(s.class_begin.begin(), s.class_begin.end()));
  h5.dataset("/state/contacts/phase_begin", std::vector<std::int64_t>(s.phase_begin.begin(), s.phase_begin.end()));
  h5.attr("/state/verlet", "cutoff", s.verlet.cutoff);
  h5.attr("/state/verlet", "max_disp2", s.verlet.max_disp2);
  h5.attr("/state/verlet", "strain_since_build", s.verlet.strain_since_build);
  h5.attr("/state/verlet", "builds", static_cast<std::int64_t>(s.verlet.builds));
  h5.dataset("/state/verlet/pairs", keys(s.verlet.pairs));
  h5.dataset("/state/verlet/ux", s.verlet.ux);
  h5.dataset("/state/verlet/uy", s.verlet.uy);
  write_series(h5, "/sampler/series", c.sampler.series);
  h5.attr("/sampler", "e_injected", c.sampler.e_injected);
  h5.attr("/sampler", "e_dissipated", c.sampler.e_dissipated);
  h5.attr("/sampler", "e_stress", c.sampler.e_stress);
  h5.attr("/sampler", "ke0", c.sampler.ke0);
  h5.attr("/run", "capped", c.capped);
  h5.attr("/run", "worst_overlap", c.worst_overlap);
  h5.attr("/run", "wall_seconds", c.wall_seconds);
  h5.attr("/run", "packing_seconds", c.packing_seconds);
  write_snapshots(h5, "/snapshots", c.snapshots);
  h5.commit();
}

ShearCheckpoint load_checkpoint(const std::string& path) {
  io::H5Reader h5(path);
  if (!h5.has_attr("/", "format") || h5.attr_string("/", "format") != "cdrheo shear checkpoint v2")
    throw Error("'" + path + "' is not a cdrheo shear checkpoint");
  ShearCheckpoint c;
  c.key = h5.attr_string("/", "cache_key");
  ShearState& s = c.sim;
  s.steps = h5.attr_int("/state", "steps");
  s.L = h5.attr_double("/state", "L");
  s.offset = h5.attr_double("/state", "offset");
  s.grains = read_grains(h5, "/state/grains");
  s.ci = narrow(h5.read_ints("/state/contacts/i"));
  s.cj = narrow(h5.read_ints("/state/contacts/j"));
  s.pn = h5.read_doubles("/state/contacts/pn");
  s.pt = h5.read_doubles("/state/contacts/pt");
  for (auto v : h5.read_ints("/state/contacts/class_begin")) s.class_begin.push_back(static_cast<std::size_t>(v));
  for (auto v : h5.read_ints("/state/contacts/phase_begin")) s.phase_begin.push_back(static_cast<std::size_t>(v));
  s.verlet.cutoff = h5.attr_double("/state/verlet", "cutoff");
  s.verlet.max_disp2 = h5.attr_double("/state/verlet", "max_disp2");
  s.verlet.strain_since_build = h5.attr_double("/state/verlet", "strain_since_build");
  s.verlet.builds = static_cast<long>(h5.attr_int("/state/verlet", "builds"));
  for (auto k : h5.read_ints("/state/verlet/pairs")) s.verlet.pairs.push_back(static_cast<std::uint64_t>(k));
  s.verlet.ux = h5.read_doubles("/state/verlet/ux");
  s.verlet.uy = h5.read_doubles("/state/verlet/uy");
  c.sampler.series = read_series(h5, "/sampler/series");
  c.sampler.e_injected = h5.attr_double("/sampler", "e_injected");
  c.sampler.e_dissipated = h5.attr_double("/sampler", "e_dissipated");
  c.sampler.e_stress = h5.attr_double("/sampler", "e_stress");
  c.sampler.ke0 = h5.attr_double("/sampler", "ke0");
  c.capped = h5.attr_int("/run", "capped");
  c.worst_overlap = h5.attr_double("/run", "worst_overlap");
  c.wall_seconds = h5.attr_double("/run", "wall_seconds");
  c.packing_seconds = h5.attr_double("/run", "packing_seconds");
  c.snapshots = read_snapshots(h5, "/snapshots");
  const std::size_t n = s.grains.size();
  if (s.ci.size() != s.cj.size() || s.pn.size() != s.ci.size() || s.pt.size() != s.ci.size() ||
      s.verlet.ux.size() != n || s.verlet.uy.size() != n)
    throw Error("'" + path + "' is a corrupt checkpoint (inconsistent array sizes)");
  if (!s.class_begin.empty() && (s.class_begin.back() != s.ci.size() || s.phase_begin.empty() ||
                                 s.phase_begin.back() + 1 != s.class_begin.size()))
    throw Error("'" + path + "' is a corrupt checkpoint (inconsistent solver schedule)");
  for (std::size_t k = 0; k < s.ci.size(); ++k)
    if (s.ci[k] >= n || s.cj[k] >= n) throw Error("'" + path + "' is a corrupt checkpoint (contact index out of range)");
  return c;
}

}  // namespace cdrheo::app
