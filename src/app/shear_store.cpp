#include "app/shear_store.hpp"

#include <cstdio>
#include <iterator>

#include "app/point_cache.hpp"
#include "core/error.hpp"
#include "io/h5file.hpp"
#include "io/provenance.hpp"
#include "io/stats_io.hpp"

namespace cdrheo::app {

namespace {

const char* kSteadyNames[] = {"p_over_gd2",    "sigma_over_gd2", "T_over_gd2", "sigma_over_p",    "gd_over_sqrtT",
                              "T_over_p",      "N1",             "alpha",      "inertial_number", "sweeps"};

}  // namespace

void write_grains(io::H5Writer& h5, const std::string& group, const Grains& g) {
  h5.dataset(group + "/x", g.x, "length");
  h5.dataset(group + "/y", g.y, "length");
  h5.dataset(group + "/vx", g.vx, "length/time, peculiar");
  h5.dataset(group + "/vy", g.vy, "length/time, peculiar");
  h5.dataset(group + "/w", g.w, "1/time, about -gamma_dot/2");
  h5.dataset(group + "/r", g.r, "length");
  h5.dataset(group + "/id", std::vector<std::int64_t>(g.id.begin(), g.id.end()));
}

Grains read_grains(const io::H5Reader& h5, const std::string& group) {
  Grains g;
  g.resize(h5.read_doubles(group + "/r").size());
  g.x = h5.read_doubles(group + "/x");
  g.y = h5.read_doubles(group + "/y");
  g.vx = h5.read_doubles(group + "/vx");
  g.vy = h5.read_doubles(group + "/vy");
  g.w = h5.read_doubles(group + "/w");
  g.r = h5.read_doubles(group + "/r");
  const auto id = h5.read_ints(group + "/id");
  const std::size_t n = g.r.size();
  if (g.x.size() != n || g.y.size() != n || g.vx.size() != n || g.vy.size() != n || g.w.size() != n || id.size() != n)
    throw Error("'" + h5.path() + "': grain arrays under " + group + " differ in length");
  for (std::size_t k = 0; k < n; ++k) g.id[k] = static_cast<std::uint32_t>(id[k]);
  set_mass_and_inertia(g);
  return g;
}

void write_series(io::H5Writer& h5, const std::string& group, const ShearSeries& s) {
  const auto names = s.names();
  const auto cols = s.columns();
  for (std::size_t k = 0; k < names.size(); ++k) h5.dataset(group + "/" + names[k], *cols[k]);
}

ShearSeries read_series(const io::H5Reader& h5, const std::string& group) {
  ShearSeries s;
  const auto names = s.names();
  auto cols = s.columns();
  for (std::size_t k = 0; k < names.size(); ++k) *cols[k] = h5.read_doubles(group + "/" + names[k]);
  return s;
}

void write_snapshots(io::H5Writer& h5, const std::string& group, const std::vector<Snapshot>& snaps) {
  h5.attr(group, "count", static_cast<std::int64_t>(snaps.size()));
  for (std::size_t k = 0; k < snaps.size(); ++k) {
    const std::string g = group + "/" + std::to_string(k);
    h5.attr(g, "strain", snaps[k].strain);
    h5.attr(g, "L", snaps[k].cell.L());
    h5.attr(g, "offset", snaps[k].cell.offset());
    write_grains(h5, g, snaps[k].grains);
  }
}

std::vector<Snapshot> read_snapshots(const io::H5Reader& h5, const std::string& group) {
  std::vector<Snapshot> out;
  const auto count = h5.attr_int(group, "count");
  for (std::int64_t k = 0; k < count; ++k) {
    const std::string g = group + "/" + std::to_string(k);
    Snapshot sn;
    sn.strain = h5.attr_double(g, "strain");
    sn.cell = LeesEdwardsCell(h5.attr_double(g, "L"));
    sn.cell.set_offset(h5.attr_double(g, "offset"));
    sn.grains = read_grains(h5, g);
    out.push_back(std::move(sn));
  }
  return out;
}

std::string point_key(const ShearPoint& pt) {
  char buf[768];
  const ShearParams& s = pt.shear;
  std::snprintf(buf, sizeof buf,
                "cdrheo-shear-point v3; N=%zu nu=%.17g strain=%.17g avg_from=%.17g sample_every=%d seed=%llu "
                "energy=%d snapshots=%d gamma_dot=%.17g dstrain=%.17g mu=%.17g tol=%.17g max_sweeps=%d relax=%.17g skin=%.17g "
                "mean_radius=%.17g relative_width=%.17g; simulation=%s",
                pt.n, pt.nu, pt.strain, pt.avg_from, pt.sample_every, static_cast<unsigned long long>(pt.seed),
                pt.energy ? 1 : 0, pt.snapshots, s.gamma_dot, s.dstrain, s.mu, s.tol, s.max_sweeps, s.relax, s.skin,
                pt.material.mean_radius, pt.material.relative_width, io::simulation_version().c_str());
  return buf;
}

std::string point_file(const std::string& cache_dir, const ShearPoint& pt) {
  return cache_file(cache_dir, point_key(pt));
}

void save_point(const std::string& path, const ShearPointResult& r) {
  io::H5Writer h5(path);
  h5.attr("/", "cache_key", point_key(r.point));
  h5.attr("/", "code_version", io::code_version());
  write_shear_point(h5, "/", r);
  h5.attr("/params", "energy", static_cast<std::int64_t>(r.point.energy));
  h5.attr("/params", "snapshots", static_cast<std::int64_t>(r.point.snapshots));
  write_snapshots(h5, "/snapshots", r.snapshots);
  h5.commit();
}

ShearPointResult load_point(const std::string& path) {
  io::H5Reader h5(path);
  ShearPointResult r;
  ShearPoint& pt = r.point;
  auto pd = [&](const char* n) { return h5.attr_double("/params", n); };
  auto pi = [&](const char* n) { return h5.attr_int("/params", n); };
  pt.n = static_cast<std::size_t>(pi("N"));
  pt.nu = pd("nu");
  pt.shear.mu = pd("mu");
  pt.shear.gamma_dot = pd("gamma_dot");
  pt.shear.dstrain = pd("dstrain");
  pt.shear.tol = pd("tol");
  pt.shear.max_sweeps = static_cast<int>(pi("max_sweeps"));
  pt.shear.skin = pd("skin");
  pt.shear.relax = pd("relax");
  pt.strain = pd("strain");
  pt.avg_from = pd("avg_from");
  pt.sample_every = static_cast<int>(pi("sample_every"));
  pt.seed = static_cast<std::uint64_t>(pi("seed"));
  pt.material.mean_radius = pd("mean_radius");
  pt.material.relative_width = pd("relative_width");
  pt.energy = pi("energy") != 0;
  pt.snapshots = static_cast<int>(pi("snapshots"));
  r.L = pd("L");

  r.series = read_series(h5, "/series");
  r.alpha = h5.read_doubles("/series/alpha");
  r.steady = io::read_mean_errors(h5, "/steady", {std::begin(kSteadyNames), std::end(kSteadyNames)});
  r.steps = h5.attr_int("/diagnostics", "steps");
  r.capped_fraction = h5.attr_double("/diagnostics", "capped_fraction");
  r.max_overlap_over_D = h5.attr_double("/diagnostics", "max_overlap_over_D");
  r.mean_overlap_over_D = h5.attr_double("/diagnostics", "mean_overlap_over_D");
  r.energy_closure = h5.attr_double("/diagnostics", "energy_closure");
  r.stress_closure = h5.attr_double("/diagnostics", "stress_closure");
  r.snapshots = read_snapshots(h5, "/snapshots");
  return r;
}

std::optional<ShearPointResult> load_cached(const std::string& path, const ShearPoint& pt) {
  if (!cache_key_matches(path, point_key(pt))) return std::nullopt;
  try {
    return load_point(path);
  } catch (const Error& e) {
    std::fprintf(stderr, "warning: ignoring unreadable cache file: %s\n", e.what());
    return std::nullopt;
  }
}

}  // namespace cdrheo::app
