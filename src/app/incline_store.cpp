#include "app/incline_store.hpp"

#include <cstdio>

#include "app/point_cache.hpp"
#include "app/shear_store.hpp"
#include "core/error.hpp"
#include "io/provenance.hpp"
#include "io/stats_io.hpp"
#include "io/table.hpp"

namespace cdrheo::app {

namespace {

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

std::string incline_point_key(const InclinePoint& pt) {
  char buf[1400];
  const InclineParams& q = pt.incline;
  const PileOptions& p = pt.pile;
  std::snprintf(buf, sizeof buf,
                "cdrheo-incline-point v2; theta=%.17g g=%.17g dt=%.17g mu=%.17g tol=%.17g max_sweeps=%d relax=%.17g "
                "skin=%.17g order=%d; Lx=%.17g H=%.17g fill=%.17g insert=%.17g ke_rest=%.17g max_settle=%.17g "
                "settle_tol=%.17g; seed=%llu settle_dt=%.17g t_max=%.17g t_min=%.17g steady_tol=%.17g accel_tol=%.17g "
                "ke_flow=%.17g t_avg=%.17g block=%.17g series_dt=%.17g sample_every=%d slab=%.17g margin=%.17g; "
                "mean_radius=%.17g relative_width=%.17g; simulation=%s",
                q.theta_deg, q.g, q.dt, q.mu, q.tol, q.max_sweeps, q.relax, q.skin, q.contact_order, p.Lx_D, p.H_D,
                p.nu_fill, p.insert_fraction, p.ke_rest, p.max_settle_time, p.settle_tol,
                static_cast<unsigned long long>(pt.seed), pt.settle_dt, pt.t_max, pt.t_min, pt.steady_tol,
                pt.accel_tol, pt.ke_flow, pt.t_avg, pt.block_time, pt.series_dt, pt.sample_every, pt.slab_D,
                pt.bulk_margin_D, pt.material.mean_radius, pt.material.relative_width,
                io::simulation_version().c_str());
  return buf;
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
  if (!bulk_names.empty()) r.bulk = io::read_mean_errors(h5, "/bulk", bulk_names);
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
