#include "store/shear_record.hpp"

#include <cstdio>
#include <iterator>

#include "store/point_cache.hpp"
#include "base/error.hpp"
#include "io/h5file.hpp"
#include "io/provenance.hpp"
#include "store/mean_errors.hpp"

namespace cdrheo::app {

namespace {

const char* kSteadyNames[] = {"p_over_gd2",    "sigma_over_gd2", "T_over_gd2", "sigma_over_p",    "gd_over_sqrtT",
                              "T_over_p",      "N1",             "alpha",      "inertial_number", "sweeps"};

}  // namespace

void write_shear_point(io::H5Writer& h5, const std::string& group, const ShearPointResult& r) {
  const std::string g = group == "/" ? "" : group;
  const ShearPoint& pt = r.point;
  const std::string par = g + "/params";
  h5.attr(par, "N", static_cast<std::int64_t>(pt.n));
  h5.attr(par, "nu", pt.nu);
  h5.attr(par, "mu", pt.shear.mu);
  h5.attr(par, "gamma_dot", pt.shear.gamma_dot);
  h5.attr(par, "dstrain", pt.shear.dstrain);
  h5.attr(par, "dt", pt.shear.dstrain / pt.shear.gamma_dot);
  h5.attr(par, "tol", pt.shear.tol);
  h5.attr(par, "max_sweeps", static_cast<std::int64_t>(pt.shear.max_sweeps));
  h5.attr(par, "skin", pt.shear.skin);
  h5.attr(par, "relax", pt.shear.relax);
  h5.attr(par, "strain", pt.strain);
  h5.attr(par, "avg_from", pt.avg_from);
  h5.attr(par, "sample_every", static_cast<std::int64_t>(pt.sample_every));
  h5.attr(par, "seed", static_cast<std::int64_t>(pt.seed));
  h5.attr(par, "mean_radius", pt.material.mean_radius);
  h5.attr(par, "relative_width", pt.material.relative_width);
  h5.attr(par, "L", r.L);

  const ShearSeries& s = r.series;
  write_series(h5, g + "/series", s);
  h5.dataset(g + "/series/alpha", r.alpha);

  const std::string st = g + "/steady";
  write_mean_errors(h5, st, r.steady);
  const std::string d = g + "/diagnostics";
  h5.attr(d, "steps", static_cast<std::int64_t>(r.steps));
  h5.attr(d, "capped_fraction", r.capped_fraction);
  h5.attr(d, "max_overlap_over_D", r.max_overlap_over_D);
  h5.attr(d, "mean_overlap_over_D", r.mean_overlap_over_D);
  h5.attr(d, "energy_closure", r.energy_closure);
  h5.attr(d, "stress_closure", r.stress_closure);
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
  r.steady = read_mean_errors(h5, "/steady", {std::begin(kSteadyNames), std::end(kSteadyNames)});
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
