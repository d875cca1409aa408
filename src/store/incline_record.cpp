#include "store/incline_record.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "store/point_cache.hpp"
#include "store/shear_record.hpp"
#include "base/error.hpp"
#include "io/provenance.hpp"
#include "store/mean_errors.hpp"
#include "io/table.hpp"

namespace cdrheo::app {

namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

constexpr FlowStatus kStatuses[] = {FlowStatus::steady,       FlowStatus::stopped,      FlowStatus::creeping,
                                    FlowStatus::accelerating, FlowStatus::decelerating, FlowStatus::drifting};

FlowStatus status_from_string(const std::string& s, const std::string& file) {
  for (FlowStatus f : kStatuses)
    if (s == to_string(f)) return f;
  throw Error("'" + file + "': unknown flow status '" + s + "'");
}

// Map keys as one attribute ("a b c"; names hold no blank), read back with io::split_words.
template <class Map>
std::string joined_keys(const Map& m) {
  std::string s;
  for (const auto& kv : m) s += (s.empty() ? "" : " ") + kv.first;
  return s;
}

using Verdict = PlateauDetector::Verdict;
const std::pair<const char*, double Verdict::*> kVerdictNumbers[] = {
    {"q_a", &Verdict::q_a},           {"q_b", &Verdict::q_b},
    {"ke_a", &Verdict::ke_a},         {"ke_b", &Verdict::ke_b},
    {"q_change", &Verdict::q_change}, {"ke_change", &Verdict::ke_change},
    {"q_allowed", &Verdict::q_allowed}, {"ke_allowed", &Verdict::ke_allowed}};

void write_verdict(io::H5Writer& h5, const std::string& group, const Verdict& v) {
  h5.attr(group, "steady", static_cast<std::int64_t>(v.steady ? 1 : 0));
  for (const auto& [name, member] : kVerdictNumbers) h5.attr(group, name, v.*member);
}

Verdict read_verdict(const io::H5Reader& h5, const std::string& group) {
  Verdict v;
  v.steady = h5.attr_int(group, "steady") != 0;
  for (const auto& [name, member] : kVerdictNumbers) v.*member = h5.attr_double(group, name);
  return v;
}

}  // namespace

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
  const std::string g = group == "/" ? "" : group;
  const InclinePoint& pt = r.point;
  const std::string par = g + "/params";
  h5.attr(par, "theta_deg", pt.incline.theta_deg);
  h5.attr(par, "g", pt.incline.g);
  h5.attr(par, "mu", pt.incline.mu);
  h5.attr(par, "dt", pt.incline.dt);
  h5.attr(par, "settle_dt", pt.settle_dt);
  h5.attr(par, "settle_tol", pt.pile.settle_tol);
  h5.attr(par, "tol", pt.incline.tol);
  h5.attr(par, "max_sweeps", static_cast<std::int64_t>(pt.incline.max_sweeps));
  h5.attr(par, "relax", pt.incline.relax);
  h5.attr(par, "skin", pt.incline.skin);
  h5.attr(par, "Lx_D", pt.pile.Lx_D);
  h5.attr(par, "H_D", pt.pile.H_D);
  h5.attr(par, "nu_fill", pt.pile.nu_fill);
  h5.attr(par, "insert_fraction", pt.pile.insert_fraction);
  h5.attr(par, "ke_rest", pt.pile.ke_rest);
  h5.attr(par, "t_max", pt.t_max);
  h5.attr(par, "t_min", pt.t_min);
  h5.attr(par, "steady_tol", pt.steady_tol);
  h5.attr(par, "accel_tol", pt.accel_tol);
  h5.attr(par, "ke_flow", pt.ke_flow);
  h5.attr(par, "t_avg", pt.t_avg);
  h5.attr(par, "block_time", pt.block_time);
  h5.attr(par, "series_dt", pt.series_dt);
  h5.attr(par, "sample_every", static_cast<std::int64_t>(pt.sample_every));
  h5.attr(par, "slab_D", pt.slab_D);
  h5.attr(par, "bulk_margin_D", pt.bulk_margin_D);
  h5.attr(par, "seed", static_cast<std::int64_t>(pt.seed));
  h5.attr(par, "mean_radius", pt.material.mean_radius);
  h5.attr(par, "relative_width", pt.material.relative_width);
  h5.attr(par, "units", "lengths: paper units (<R> = 0.7); time: sqrt(length/g), sqrt(<D>/g) = " +
                            fmt("%.6g", std::sqrt(pt.material.mean_diameter() / pt.incline.g)));

  const std::string pile = g + "/deposition";
  h5.attr(pile, "n_mobile", static_cast<std::int64_t>(r.pile.n_mobile));
  h5.attr(pile, "n_fixed", static_cast<std::int64_t>(r.pile.n_fixed));
  h5.attr(pile, "Lx", r.pile.Lx);
  h5.attr(pile, "column_height", r.pile.column_height);
  h5.attr(pile, "insert_mean_y", r.pile.insert_mean_y);
  h5.attr(pile, "settle_time", r.pile.settle_time);
  h5.attr(pile, "settle_steps", static_cast<std::int64_t>(r.pile.settle_steps));
  h5.attr(pile, "ke_final", r.pile.ke_final);
  h5.attr(pile, "height", r.pile.height);
  h5.attr(pile, "max_overlap", r.pile.max_overlap);

  const std::string st = g + "/steady";
  h5.attr(st, "status", to_string(r.status));
  h5.attr(st, "message", r.message);
  h5.attr(st, "t_steady", r.t_steady);
  h5.attr(st, "t_steady_over_tD", r.t_steady / std::sqrt(pt.material.mean_diameter() / pt.incline.g));
  h5.attr(st, "plateau_q_change", r.plateau.q_change);
  h5.attr(st, "plateau_ke_change", r.plateau.ke_change);
  h5.attr(st, "drift_q_change", r.drift.q_change);
  h5.attr(st, "drift_ke_change", r.drift.ke_change);
  h5.attr(st, "accel_fraction", r.accel_fraction);

  const InclineSeries& S = r.series;
  const std::string se = g + "/series";
  h5.dataset(se + "/t", S.t, "time since the tilt");
  h5.dataset(se + "/flow_rate", S.flow_rate, "area flux per unit width, sum pi r^2 v_x / Lx");
  h5.dataset(se + "/ke", S.ke, "kinetic energy per mobile grain / (<m> g <D>)");
  h5.dataset(se + "/sweeps_mean", S.sweeps_mean);
  h5.dataset(se + "/sweeps_max", S.sweeps_max);
  h5.dataset(se + "/capped", S.capped, "steps at the sweep cap in the row");
  h5.dataset(se + "/max_overlap", S.max_overlap, "<D>");
  h5.dataset(se + "/contacts", S.contacts);
  h5.dataset(se + "/rebuild_every", S.rebuild_every, "steps");
  h5.dataset(se + "/averaging", S.averaging, "1 inside the averaging window");

  if (!r.profiles.value.y.empty()) {
    const auto& P = r.profiles.value;
    const std::string pr = g + "/profiles";
    const double D = pt.material.mean_diameter();
    std::vector<double> yD;
    for (double y : P.y) yD.push_back(y / D);
    h5.dataset(pr + "/y", P.y, "length, slab centre");
    h5.dataset(pr + "/y_over_D", yD, "mean diameters");
    for (const auto& [k, member] : profile_datasets()) h5.dataset(pr + "/" + k, P.*member);
    for (const auto& [k, v] : r.profiles.col) h5.dataset(pr + "/" + k, v);
    for (const auto& [k, v] : r.profiles.err) h5.dataset(pr + "/" + k + "_err", v);
    const std::string b = g + "/bulk";
    h5.attr(b, "y_surface", r.y_surface);
    h5.attr(b, "y_lo", r.bulk_lo);
    h5.attr(b, "y_hi", r.bulk_hi);
    h5.attr(b, "slabs", static_cast<std::int64_t>(r.bulk_slabs.size()));
    h5.attr(b, "blocks", static_cast<std::int64_t>(r.blocks));
    h5.attr(b, "T_slope", r.T_slope);
    h5.attr(b, "T_intercept", r.T_intercept);
    h5.attr(b, "T_fit_rms", r.T_fit_rms);
    h5.attr(b, "tan_theta", std::tan(pt.incline.theta_deg * std::numbers::pi / 180.0));
    write_mean_errors(h5, b, r.bulk);
  }
  const std::string d = g + "/diagnostics";
  h5.attr(d, "steps", static_cast<std::int64_t>(r.steps));
  h5.attr(d, "capped_fraction", r.capped_fraction);
  h5.attr(d, "max_overlap_over_D", r.max_overlap_over_D);
  h5.attr(d, "max_step_over_skin", r.max_step_over_skin);
  h5.attr(d, "max_shear_step", r.max_shear_step);
  h5.attr(d, "rebuild_every", r.rebuild_every);
  h5.attr(d, "sweeps_mean", r.sweeps_mean);
}

void save_incline_result(const std::string& path, const InclineResult& r) {
  io::H5Writer h5(path);
  h5.attr("/", "cache_key", incline_point_key(r.point));
  h5.attr("/", "code_version", io::code_version());
  write_incline_point(h5, "/", r);

  // What write_incline_point leaves out or writes only for steady flows.
  const std::string re = "/restore";
  write_verdict(h5, re + "/plateau", r.plateau);
  write_verdict(h5, re + "/drift", r.drift);
  h5.attr(re, "y_surface", r.y_surface);
  h5.attr(re, "bulk_lo", r.bulk_lo);
  h5.attr(re, "bulk_hi", r.bulk_hi);
  h5.attr(re, "blocks", static_cast<std::int64_t>(r.blocks));
  h5.attr(re, "T_slope", r.T_slope);
  h5.attr(re, "T_intercept", r.T_intercept);
  h5.attr(re, "T_fit_rms", r.T_fit_rms);
  h5.attr(re, "snapshot_time", r.snapshot_time);
  h5.attr(re, "bulk_names", joined_keys(r.bulk));
  h5.attr(re, "profile_derived", joined_keys(r.profiles.col));
  h5.attr(re, "profile_errors", joined_keys(r.profiles.err));
  h5.attr(re, "bulk_slab_count", static_cast<std::int64_t>(r.bulk_slabs.size()));
  if (!r.bulk_slabs.empty())
    h5.dataset(re + "/bulk_slabs", std::vector<std::int64_t>(r.bulk_slabs.begin(), r.bulk_slabs.end()));
  h5.attr(re, "snapshot_size", static_cast<std::int64_t>(r.snapshot.size()));
  if (r.snapshot.size() > 0) {
    write_grains(h5, re + "/snapshot", r.snapshot);
    std::vector<std::int64_t> fixed;
    for (double im : r.snapshot.inv_m) fixed.push_back(im == 0.0 ? 1 : 0);
    h5.dataset(re + "/snapshot/fixed", fixed, "1 for the base grains (inv_m = inv_I = 0)");
  }
  h5.commit();
}

InclineResult load_incline_result(const std::string& path, const InclinePoint& pt) {
  const io::H5Reader h5(path);
  const std::string re = "/restore";
  if (!h5.has(re)) throw Error("'" + path + "' holds no /restore group (not an incline point file)");
  InclineResult r;
  r.point = pt;

  PileInfo& pile = r.pile;
  pile.n_mobile = static_cast<std::size_t>(h5.attr_int("/deposition", "n_mobile"));
  pile.n_fixed = static_cast<std::size_t>(h5.attr_int("/deposition", "n_fixed"));
  pile.Lx = h5.attr_double("/deposition", "Lx");
  pile.column_height = h5.attr_double("/deposition", "column_height");
  pile.insert_mean_y = h5.attr_double("/deposition", "insert_mean_y");
  pile.settle_time = h5.attr_double("/deposition", "settle_time");
  pile.settle_steps = h5.attr_int("/deposition", "settle_steps");
  pile.ke_final = h5.attr_double("/deposition", "ke_final");
  pile.height = h5.attr_double("/deposition", "height");
  pile.max_overlap = h5.attr_double("/deposition", "max_overlap");

  r.status = status_from_string(h5.attr_string("/steady", "status"), path);
  r.message = h5.attr_string("/steady", "message");
  r.t_steady = h5.attr_double("/steady", "t_steady");
  r.accel_fraction = h5.attr_double("/steady", "accel_fraction");
  r.plateau = read_verdict(h5, re + "/plateau");
  r.drift = read_verdict(h5, re + "/drift");

  InclineSeries& S = r.series;
  for (auto [name, v] : {std::pair{"t", &S.t}, {"flow_rate", &S.flow_rate}, {"ke", &S.ke},
                         {"sweeps_mean", &S.sweeps_mean}, {"sweeps_max", &S.sweeps_max}, {"capped", &S.capped},
                         {"max_overlap", &S.max_overlap}, {"contacts", &S.contacts},
                         {"rebuild_every", &S.rebuild_every}, {"averaging", &S.averaging}})
    *v = h5.read_doubles(std::string("/series/") + name);

  if (h5.has("/profiles")) {
    measure::Profiles& P = r.profiles.value;
    P.y = h5.read_doubles("/profiles/y");
    for (const auto& [name, member] : profile_datasets()) P.*member = h5.read_doubles(std::string("/profiles/") + name);
    for (const auto& k : io::split_words(h5.attr_string(re, "profile_derived")))
      r.profiles.col[k] = h5.read_doubles("/profiles/" + k);
    for (const auto& k : io::split_words(h5.attr_string(re, "profile_errors")))
      r.profiles.err[k] = h5.read_doubles("/profiles/" + k + "_err");
  }
  const auto bulk_names = io::split_words(h5.attr_string(re, "bulk_names"));
  if (!bulk_names.empty()) r.bulk = read_mean_errors(h5, "/bulk", bulk_names);
  r.y_surface = h5.attr_double(re, "y_surface");
  r.bulk_lo = h5.attr_double(re, "bulk_lo");
  r.bulk_hi = h5.attr_double(re, "bulk_hi");
  r.blocks = static_cast<std::size_t>(h5.attr_int(re, "blocks"));
  r.T_slope = h5.attr_double(re, "T_slope");
  r.T_intercept = h5.attr_double(re, "T_intercept");
  r.T_fit_rms = h5.attr_double(re, "T_fit_rms");
  if (h5.attr_int(re, "bulk_slab_count") > 0)
    for (std::int64_t s : h5.read_ints(re + "/bulk_slabs")) r.bulk_slabs.push_back(static_cast<int>(s));

  r.steps = h5.attr_int("/diagnostics", "steps");
  r.capped_fraction = h5.attr_double("/diagnostics", "capped_fraction");
  r.max_overlap_over_D = h5.attr_double("/diagnostics", "max_overlap_over_D");
  r.max_step_over_skin = h5.attr_double("/diagnostics", "max_step_over_skin");
  r.max_shear_step = h5.attr_double("/diagnostics", "max_shear_step");
  r.rebuild_every = h5.attr_double("/diagnostics", "rebuild_every");
  r.sweeps_mean = h5.attr_double("/diagnostics", "sweeps_mean");
  r.from_cache = true;
  r.snapshot_time = h5.attr_double(re, "snapshot_time");
  if (h5.attr_int(re, "snapshot_size") > 0) {
    r.snapshot = read_grains(h5, re + "/snapshot");
    const auto fixed = h5.read_ints(re + "/snapshot/fixed");
    if (fixed.size() != r.snapshot.size()) throw Error("'" + path + "': snapshot/fixed has the wrong length");
    for (std::size_t k = 0; k < fixed.size(); ++k)
      if (fixed[k]) r.snapshot.inv_m[k] = r.snapshot.inv_I[k] = 0.0;
  }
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
