#include "app/shear_store.hpp"

#include <cstdio>
#include <filesystem>

#include "core/error.hpp"
#include "io/h5file.hpp"
#include "io/provenance.hpp"

namespace cdrheo::app {

namespace {

const char* kSteadyNames[] = {"p_over_gd2",    "sigma_over_gd2", "T_over_gd2", "sigma_over_p",    "gd_over_sqrtT",
                              "T_over_p",      "N1",             "alpha",      "inertial_number", "sweeps"};

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

}  // namespace

std::string point_key(const ShearPoint& pt) {
  char buf[768];
  const ShearParams& s = pt.shear;
  std::snprintf(buf, sizeof buf,
                "cdrheo-shear-point v2; N=%zu nu=%.17g strain=%.17g avg_from=%.17g sample_every=%d seed=%llu "
                "energy=%d snapshots=%d gamma_dot=%.17g dstrain=%.17g mu=%.17g tol=%.17g max_sweeps=%d skin=%.17g "
                "mean_radius=%.17g relative_width=%.17g; code=%s",
                pt.n, pt.nu, pt.strain, pt.avg_from, pt.sample_every, static_cast<unsigned long long>(pt.seed),
                pt.energy ? 1 : 0, pt.snapshots, s.gamma_dot, s.dstrain, s.mu, s.tol, s.max_sweeps, s.skin,
                pt.material.mean_radius, pt.material.relative_width, io::code_version().c_str());
  return buf;
}

std::string point_file(const std::string& cache_dir, const ShearPoint& pt) {
  char name[32];
  std::snprintf(name, sizeof name, "%016llx.h5", static_cast<unsigned long long>(fnv1a(point_key(pt))));
  return (std::filesystem::path(cache_dir) / name).string();
}

void save_point(const std::string& path, const ShearPointResult& r) {
  io::H5Writer h5(path);
  h5.attr("/", "cache_key", point_key(r.point));
  h5.attr("/", "code_version", io::code_version());
  write_shear_point(h5, "/", r);
  h5.attr("/params", "energy", static_cast<std::int64_t>(r.point.energy));
  h5.attr("/params", "snapshots", static_cast<std::int64_t>(r.point.snapshots));
  h5.attr("/snapshots", "count", static_cast<std::int64_t>(r.snapshots.size()));
  for (std::size_t k = 0; k < r.snapshots.size(); ++k) {
    const Snapshot& sn = r.snapshots[k];
    const std::string g = "/snapshots/" + std::to_string(k);
    h5.attr(g, "strain", sn.strain);
    h5.attr(g, "L", sn.cell.L());
    h5.attr(g, "offset", sn.cell.offset());
    h5.dataset(g + "/x", sn.grains.x, "length");
    h5.dataset(g + "/y", sn.grains.y, "length");
    h5.dataset(g + "/vx", sn.grains.vx, "length/time, peculiar");
    h5.dataset(g + "/vy", sn.grains.vy, "length/time, peculiar");
    h5.dataset(g + "/w", sn.grains.w, "1/time, about -gamma_dot/2");
    h5.dataset(g + "/r", sn.grains.r, "length");
  }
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
  pt.strain = pd("strain");
  pt.avg_from = pd("avg_from");
  pt.sample_every = static_cast<int>(pi("sample_every"));
  pt.seed = static_cast<std::uint64_t>(pi("seed"));
  pt.material.mean_radius = pd("mean_radius");
  pt.material.relative_width = pd("relative_width");
  pt.energy = pi("energy") != 0;
  pt.snapshots = static_cast<int>(pi("snapshots"));
  r.L = pd("L");

  const auto names = r.series.names();
  auto cols = r.series.columns();
  for (std::size_t k = 0; k < names.size(); ++k)
    *cols[k] = h5.read_doubles("/series/" + names[k]);
  r.alpha = h5.read_doubles("/series/alpha");
  for (const char* n : kSteadyNames) {
    measure::MeanError me{};
    me.mean = h5.attr_double("/steady", n);
    me.error = h5.attr_double("/steady", std::string(n) + "_err");
    me.n = static_cast<std::size_t>(h5.attr_int("/steady", std::string(n) + "_n"));
    me.block_size = static_cast<std::size_t>(h5.attr_int("/steady", std::string(n) + "_block"));
    r.steady[n] = me;
  }
  r.steps = h5.attr_int("/diagnostics", "steps");
  r.capped_fraction = h5.attr_double("/diagnostics", "capped_fraction");
  r.max_overlap_over_D = h5.attr_double("/diagnostics", "max_overlap_over_D");
  r.energy_closure = h5.attr_double("/diagnostics", "energy_closure");
  r.stress_closure = h5.attr_double("/diagnostics", "stress_closure");
  const auto count = h5.attr_int("/snapshots", "count");
  for (std::int64_t k = 0; k < count; ++k) {
    const std::string g = "/snapshots/" + std::to_string(k);
    Snapshot sn;
    sn.strain = h5.attr_double(g, "strain");
    sn.cell = LeesEdwardsCell(h5.attr_double(g, "L"));
    sn.cell.set_offset(h5.attr_double(g, "offset"));
    sn.grains.resize(h5.read_doubles(g + "/r").size());
    sn.grains.x = h5.read_doubles(g + "/x");
    sn.grains.y = h5.read_doubles(g + "/y");
    sn.grains.vx = h5.read_doubles(g + "/vx");
    sn.grains.vy = h5.read_doubles(g + "/vy");
    sn.grains.w = h5.read_doubles(g + "/w");
    sn.grains.r = h5.read_doubles(g + "/r");
    set_mass_and_inertia(sn.grains);
    r.snapshots.push_back(std::move(sn));
  }
  return r;
}

std::optional<ShearPointResult> load_cached(const std::string& path, const ShearPoint& pt) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  try {
    io::H5Reader h5(path);
    if (!h5.has_attr("/", "cache_key") || h5.attr_string("/", "cache_key") != point_key(pt)) return std::nullopt;
    return load_point(path);
  } catch (const Error& e) {
    std::fprintf(stderr, "warning: ignoring unreadable cache file: %s\n", e.what());
    return std::nullopt;
  }
}

}  // namespace cdrheo::app
