#pragma once
// The incline point's fields (io/record.hpp): the one description of an
// incline point, walked by write_incline_point (a figure's layout),
// save_incline_result and load_incline_result (the cache file: /restore,
// then that layout).
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "io/provenance.hpp"
#include "io/record.hpp"
#include "run/incline_point.hpp"
#include "run/point_keys.hpp"
#include "run/state_io.hpp"
#include "store/incline_record.hpp"
#include "store/mean_errors.hpp"

namespace cdrheo::app {

// FlowStatus as its word (to_string).
struct FlowStatusWord {
  std::string encode(FlowStatus s) const { return to_string(s); }
  void decode(const std::string& word, FlowStatus& s) const;  // Error for an unknown word
};

// The base grains of a configuration (inv_m = inv_I = 0) as one flag per grain.
struct FixedGrainFlags {
  std::vector<std::int64_t> encode(const Grains& g) const;
  void decode(const std::vector<std::int64_t>& fixed, Grains& g) const;  // after the grains
};

// sqrt(<D>/g), the time unit of a grain, and params@units in words.
double grain_time(const InclinePoint& pt);
std::string incline_units_text(const InclinePoint& pt);

template <class A, class P>
void incline_params_fields(A&& a, P& pt) {
  a.field("theta_deg", pt.incline.theta_deg);
  a.field("g", pt.incline.g);
  a.field("mu", pt.incline.mu);
  a.field("dt", pt.incline.dt);
  a.field("settle_dt", pt.settle_dt);
  a.field("settle_tol", pt.pile.settle_tol);
  a.field("tol", pt.incline.tol);
  a.field("max_sweeps", pt.incline.max_sweeps);
  a.field("relax", pt.incline.relax);
  a.field("anderson", pt.incline.anderson);
  a.field("anderson_period", pt.incline.anderson_period);
  a.field("skin", pt.incline.skin);
  a.field("Lx_D", pt.pile.Lx_D);
  a.field("H_D", pt.pile.H_D);
  a.field("nu_fill", pt.pile.nu_fill);
  a.field("insert_fraction", pt.pile.insert_fraction);
  a.field("ke_rest", pt.pile.ke_rest);
  a.field("t_max", pt.t_max);
  a.field("t_min", pt.t_min);
  a.field("steady_tol", pt.steady_tol);
  a.field("accel_tol", pt.accel_tol);
  a.field("ke_flow", pt.ke_flow);
  a.field("t_avg", pt.t_avg);
  a.field("block_time", pt.block_time);
  a.field("series_dt", pt.series_dt);
  a.field("sample_every", pt.sample_every);
  a.field("slab_D", pt.slab_D);
  a.field("bulk_margin_D", pt.bulk_margin_D);
  a.field("seed", pt.seed);
  a.field("mean_radius", pt.material.mean_radius);
  a.field("relative_width", pt.material.relative_width);
  a.derived("units", [&] { return incline_units_text(pt); });
}

template <class A, class P>
void deposition_fields(A&& a, P& pile) {
  a.field("n_mobile", pile.n_mobile);
  a.field("n_fixed", pile.n_fixed);
  a.field("Lx", pile.Lx);
  a.field("column_height", pile.column_height);
  a.field("insert_mean_y", pile.insert_mean_y);
  a.field("settle_time", pile.settle_time);
  a.field("settle_steps", pile.settle_steps);
  a.field("ke_final", pile.ke_final);
  a.field("height", pile.height);
  a.field("max_overlap", pile.max_overlap);
}

// The verdict of the plateau or drift test (the cache file's /restore).
template <class A, class V>
void verdict_fields(A&& a, V& v) {
  a.field("steady", v.steady);
  a.field("q_a", v.q_a);
  a.field("q_b", v.q_b);
  a.field("ke_a", v.ke_a);
  a.field("ke_b", v.ke_b);
  a.field("q_change", v.q_change);
  a.field("ke_change", v.ke_change);
  a.field("q_allowed", v.q_allowed);
  a.field("ke_allowed", v.ke_allowed);
}

template <class A, class R>
void incline_steady_fields(A&& a, R& r) {
  a.field("status", r.status, FlowStatusWord{});
  a.field("message", r.message);
  a.field("t_steady", r.t_steady);
  a.derived("t_steady_over_tD", r.t_steady / grain_time(r.point));
  a.derived("plateau_q_change", r.plateau.q_change);
  a.derived("plateau_ke_change", r.plateau.ke_change);
  a.derived("drift_q_change", r.drift.q_change);
  a.derived("drift_ke_change", r.drift.ke_change);
  a.field("accel_fraction", r.accel_fraction);
}

template <class A, class S>
void incline_series_fields(A&& a, S& s) {
  a.field("t", s.t, "time since the tilt");
  a.field("flow_rate", s.flow_rate, "area flux per unit width, sum pi r^2 v_x / Lx");
  a.field("ke", s.ke, "kinetic energy per mobile grain / (<m> g <D>)");
  a.field("sweeps_mean", s.sweeps_mean);
  a.field("sweeps_max", s.sweeps_max);
  a.field("capped", s.capped, "steps at the sweep cap in the row");
  a.field("max_overlap", s.max_overlap, "<D>");
  a.field("contacts", s.contacts);
  a.field("rebuild_every", s.rebuild_every, "steps");
  a.field("averaging", s.averaging, "1 inside the averaging window");
}

// The profiles of a steady flow: the columns of measure::Profiles
// (profile_datasets()), the derived columns and the errors by name.
template <class A, class R>
void profile_fields(A&& a, R& r) {
  auto& P = r.profiles.value;
  a.field("y", P.y, "length, slab centre");
  const auto y_over_D = [&] {
    const double D = r.point.material.mean_diameter();
    std::vector<double> yD;
    for (double y : P.y) yD.push_back(y / D);
    return yD;
  };
  a.derived("y_over_D", y_over_D, "mean diameters");
  for (const auto& [name, member] : profile_datasets()) a.field(name, P.*member);
  for (auto& [name, v] : r.profiles.col) a.field(name, v);
  for (auto& [name, v] : r.profiles.err) a.field(name + "_err", v);
}

// The bulk means of a steady flow; the rest is for a reader of the file
// (the cache file's /restore holds these numbers for every flow).
template <class A, class R>
void bulk_fields(A&& a, R& r) {
  a.derived("y_surface", r.y_surface);
  a.derived("y_lo", r.bulk_lo);
  a.derived("y_hi", r.bulk_hi);
  a.derived("slabs", static_cast<std::int64_t>(r.bulk_slabs.size()));
  a.derived("blocks", r.blocks);
  a.derived("T_slope", r.T_slope);
  a.derived("T_intercept", r.T_intercept);
  a.derived("T_fit_rms", r.T_fit_rms);
  a.derived("tan_theta", std::tan(r.point.incline.theta_deg * std::numbers::pi / 180.0));
  for (auto& [name, me] : r.bulk) {
    mean_error_fields(a, name, me);
    if constexpr (io::is_reader<A>) {
      a.field(name + "_blocks", r.bulk_blocks[name]);
    } else {
      const auto it = r.bulk_blocks.find(name);
      if (it == r.bulk_blocks.end()) throw Error("incline record: bulk " + name + " has no block series");
      a.field(name + "_blocks", it->second);
    }
  }
}

// write_incline_point's layout: params, deposition, steady verdict, series,
// profiles and bulk means of a steady flow, diagnostics.
template <class A, class R>
void incline_point_fields(A&& a, R& r) {
  incline_params_fields(a.at("params"), r.point);
  deposition_fields(a.at("deposition"), r.pile);
  incline_steady_fields(a.at("steady"), r);
  incline_series_fields(a.at("series"), r.series);
  const bool flowed = !r.profiles.value.y.empty();
  a.optional("profiles", flowed, [&] { profile_fields(a.at("profiles"), r); });
  a.optional("bulk", flowed, [&] { bulk_fields(a.at("bulk"), r); });
  a.field("diagnostics/steps", r.steps);
  a.field("diagnostics/capped_fraction", r.capped_fraction);
  a.field("diagnostics/max_overlap_over_D", r.max_overlap_over_D);
  a.field("diagnostics/max_step_over_skin", r.max_step_over_skin);
  a.field("diagnostics/max_shear_step", r.max_shear_step);
  a.field("diagnostics/rebuild_every", r.rebuild_every);
  a.field("diagnostics/sweeps_mean", r.sweeps_mean);
}

// What the layout leaves out or holds only for steady flows: the verdicts,
// the bulk geometry and fit, the names of the maps' entries (walked before
// the layout, whose maps they name), the bulk slabs, the final configuration.
template <class A, class R>
void incline_restore_fields(A&& a, R& r) {
  verdict_fields(a.at("plateau"), r.plateau);
  verdict_fields(a.at("drift"), r.drift);
  a.field("y_surface", r.y_surface);
  a.field("bulk_lo", r.bulk_lo);
  a.field("bulk_hi", r.bulk_hi);
  a.field("blocks", r.blocks);
  a.field("T_slope", r.T_slope);
  a.field("T_intercept", r.T_intercept);
  a.field("T_fit_rms", r.T_fit_rms);
  a.field("snapshot_time", r.snapshot_time);
  a.keys("bulk_names", r.bulk);
  a.keys("profile_derived", r.profiles.col);
  a.keys("profile_errors", r.profiles.err);
  a.derived("bulk_slab_count", static_cast<std::int64_t>(r.bulk_slabs.size()));
  a.optional("bulk_slabs", !r.bulk_slabs.empty(), [&] { a.field("bulk_slabs", r.bulk_slabs); });
  a.derived("snapshot_size", static_cast<std::int64_t>(r.snapshot.size()));
  a.optional("snapshot", r.snapshot.size() > 0, [&] {
    grain_fields(a.at("snapshot"), r.snapshot);
    a.field("snapshot/fixed", r.snapshot, FixedGrainFlags{}, "1 for the base grains (inv_m = inv_I = 0)");
  });
}

// The cache file: the key (checked before reading), /restore, the layout.
// No timings: the same inputs give the same bytes.
template <class A, class R>
void incline_file_fields(A&& a, R& r) {
  a.derived("cache_key", [&] { return incline_point_key(r.point); });
  a.derived("code_version", [] { return io::code_version(); });
  incline_restore_fields(a.at("restore"), r);
  incline_point_fields(a, r);
}

}  // namespace cdrheo::app
