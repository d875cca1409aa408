#include "store/incline_record.hpp"

#include <cmath>
#include <cstdio>

#include "base/error.hpp"
#include "store/incline_schema.hpp"
#include "store/point_cache.hpp"

namespace cdrheo::app {

void FlowStatusWord::decode(const std::string& word, FlowStatus& s) const {
  for (FlowStatus f : {FlowStatus::steady, FlowStatus::stopped, FlowStatus::creeping, FlowStatus::accelerating,
                       FlowStatus::decelerating, FlowStatus::drifting})
    if (word == to_string(f)) {
      s = f;
      return;
    }
  throw Error("unknown flow status '" + word + "'");
}

std::vector<std::int64_t> FixedGrainFlags::encode(const Grains& g) const {
  std::vector<std::int64_t> fixed;
  for (double im : g.inv_m) fixed.push_back(im == 0.0 ? 1 : 0);
  return fixed;
}

void FixedGrainFlags::decode(const std::vector<std::int64_t>& fixed, Grains& g) const {
  if (fixed.size() != g.size())
    throw Error(std::to_string(fixed.size()) + " flags for " + std::to_string(g.size()) + " grains");
  for (std::size_t k = 0; k < fixed.size(); ++k)
    if (fixed[k]) g.inv_m[k] = g.inv_I[k] = 0.0;
}

double grain_time(const InclinePoint& pt) { return std::sqrt(pt.material.mean_diameter() / pt.incline.g); }

std::string incline_units_text(const InclinePoint& pt) {
  char t[32];
  std::snprintf(t, sizeof t, "%.6g", grain_time(pt));
  return std::string("lengths: paper units (<R> = 0.7); time: sqrt(length/g), sqrt(<D>/g) = ") + t;
}

const std::vector<std::pair<const char*, std::vector<double> measure::Profiles::*>>& profile_datasets() {
  using P = measure::Profiles;
  // Name order (as the std::map this list replaced), so the files keep their bytes.
  static const std::vector<std::pair<const char*, std::vector<double> P::*>> columns = {
      {"M", &P::M},         {"N1", &P::N1},           {"T", &P::T},     {"count", &P::count},
      {"gd", &P::gd},       {"nu", &P::nu},           {"p", &P::p},     {"sigma", &P::sigma},
      {"sxx", &P::sxx},     {"sxx_kin", &P::sxx_kin}, {"sxy", &P::sxy}, {"sxy_kin", &P::sxy_kin},
      {"syx", &P::syx},     {"syy", &P::syy},         {"syy_kin", &P::syy_kin}, {"ux", &P::ux}};
  return columns;
}

void write_incline_point(io::H5Writer& h5, const std::string& group, const InclineResult& r) {
  incline_point_fields(io::H5Out(h5, group), r);
}

void save_incline_result(const std::string& path, const InclineResult& r) {
  io::H5Writer h5(path);
  incline_file_fields(io::H5Out(h5), r);
  h5.commit();
}

InclineResult load_incline_result(const std::string& path, const InclinePoint& pt) {
  const io::H5Reader h5(path);
  if (!h5.has("/restore")) throw Error("'" + path + "' holds no /restore group (not an incline point file)");
  InclineResult r;
  incline_file_fields(io::H5In(h5), r);
  // The params read back are pt's numbers (the file holds pt's key); pt
  // also holds the inputs they leave out (contact_order, max_settle_time).
  r.point = pt;
  r.from_cache = true;
  return r;
}

InclineResult run_or_load_incline_result(const InclinePoint& pt, const std::string& cache_dir, bool quiet,
                                         bool* cached, std::string* file) {
  const std::string key = incline_point_key(pt);
  const std::string path = cache_file(cache_dir, key);
  InclineResult r;
  const bool from_cache = load_or_compute(
      path, key, [&] { r = load_incline_result(path, pt); },
      [&] {
        char name[64];
        std::snprintf(name, sizeof name, "theta=%g mu=%g H=%g", pt.incline.theta_deg, pt.incline.mu, pt.pile.H_D);
        r = run_incline_point(pt, name, quiet);
      },
      [&] { save_incline_result(path, r); }, quiet);
  if (cached) *cached = from_cache;
  if (file) *file = path;
  return r;
}

}  // namespace cdrheo::app
