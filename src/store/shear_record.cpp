#include "store/shear_record.hpp"

#include <cstdio>

#include "base/error.hpp"
#include "io/h5file.hpp"
#include "store/point_cache.hpp"
#include "store/shear_schema.hpp"

namespace cdrheo::app {

const std::vector<std::string>& shear_steady_names(bool pressure_control) {
  static const std::vector<std::string> names = {"p_over_gd2",    "sigma_over_gd2", "T_over_gd2", "sigma_over_p",
                                                 "gd_over_sqrtT", "T_over_p",       "N1",         "alpha",
                                                 "inertial_number", "sweeps"};
  static const std::vector<std::string> with_nu = [] {
    std::vector<std::string> v = names;
    v.insert(v.begin(), "nu");
    return v;
  }();
  return pressure_control ? with_nu : names;
}

void write_shear_point(io::H5Writer& h5, const std::string& group, const ShearPointResult& r) {
  shear_point_fields(io::H5Out(h5, group), r);
}

std::string point_file(const std::string& cache_dir, const ShearPoint& pt) {
  return cache_file(cache_dir, point_key(pt));
}

void save_point(const std::string& path, const ShearPointResult& r) {
  io::H5Writer h5(path);
  shear_point_file_fields(io::H5Out(h5), r);
  h5.commit();
}

ShearPointResult load_point(const std::string& path) {
  const io::H5Reader h5(path);
  ShearPointResult r;
  shear_point_file_fields(io::H5In(h5), r);
  return r;
}

ShearPointResult load_point(const std::string& path, const ShearPoint& pt) {
  ShearPointResult r = load_point(path);
  r.point.start_from = pt.start_from;  // not in the file: the key names it
  return r;
}

std::optional<ShearPointResult> load_cached(const std::string& path, const ShearPoint& pt) {
  if (!cache_key_matches(path, point_key(pt))) return std::nullopt;
  try {
    return load_point(path, pt);
  } catch (const Error& e) {
    std::fprintf(stderr, "warning: ignoring unreadable cache file: %s\n", e.what());
    return std::nullopt;
  }
}

}  // namespace cdrheo::app
