#pragma once
// The shear point's fields (io/record.hpp): the one description of a shear
// point, walked by write_shear_point (a figure's layout), save_point and
// load_point (the cache file: that layout plus what a reload needs).
#include "io/provenance.hpp"
#include "io/record.hpp"
#include "run/point_keys.hpp"
#include "run/shear_point.hpp"
#include "run/state_io.hpp"
#include "store/mean_errors.hpp"
#include "store/shear_record.hpp"

namespace cdrheo::app {

// The inputs of the run; energy and snapshots are the cache file's only.
template <class A, class P>
void shear_params_fields(A&& a, P& pt) {
  a.field("N", pt.n);
  a.field("nu", pt.nu);
  a.field("mu", pt.shear.mu);
  a.field("gamma_dot", pt.shear.gamma_dot);
  a.field("dstrain", pt.shear.dstrain);
  a.derived("dt", pt.shear.dstrain / pt.shear.gamma_dot);
  a.field("tol", pt.shear.tol);
  a.field("max_sweeps", pt.shear.max_sweeps);
  a.field("skin", pt.shear.skin);
  a.field("relax", pt.shear.relax);
  a.field("anderson", pt.shear.anderson);
  a.field("anderson_period", pt.shear.anderson_period);
  a.field("pressure", pt.shear.pressure);
  a.field("pressure_strain", pt.shear.pressure_strain);
  a.field("pressure_filter_strain", pt.shear.pressure_filter_strain);
  a.field("pressure_hold_strain", pt.shear.pressure_hold_strain);
  a.field("strain", pt.strain);
  a.field("avg_from", pt.avg_from);
  a.field("transient_relaxations", pt.transient_relaxations);
  a.field("window_relaxations", pt.window_relaxations);
  a.field("max_strain", pt.max_strain);
  a.field("sample_every", pt.sample_every);
  a.field("seed", pt.seed);
  a.field("mean_radius", pt.material.mean_radius);
  a.field("relative_width", pt.material.relative_width);
}

// write_shear_point's layout: params, series (raw and alpha), steady values
// with their errors (the names of shear_steady_names()), diagnostics.
template <class A, class R>
void shear_point_fields(A&& a, R& r) {
  shear_params_fields(a.at("params"), r.point);
  a.field("params/L", r.L);
  series_fields(a.at("series"), r.series);
  a.field("series/alpha", r.alpha);
  a.each(r.steady, shear_steady_names(pressure_controlled(r.point.shear)),
         [&](const std::string& name, auto& me) { mean_error_fields(a.at("steady"), name, me); });
  a.field("steady/window_from", r.window_from);
  a.field("steady/window_to", r.window_to);
  a.field("steady/relaxation_strain", r.relaxation_strain);
  a.field("steady/window_short", r.window_short);
  a.field("diagnostics/steps", r.steps);
  a.field("diagnostics/capped_fraction", r.capped_fraction);
  a.field("diagnostics/max_overlap_over_D", r.max_overlap_over_D);
  a.field("diagnostics/mean_overlap_over_D", r.mean_overlap_over_D);
  a.field("diagnostics/energy_closure", r.energy_closure);
  a.field("diagnostics/stress_closure", r.stress_closure);
  a.field("diagnostics/feedback_clamped_steps", r.feedback_clamped_steps);
  mean_error_fields(a.at("diagnostics"), "nu_drift", r.nu_drift);
  a.derived("diagnostics/nu_drift_z", [&] { return nu_drift_z(r); });
  a.derived("diagnostics/pressure_z", [&] { return pressure_z(r); });
}

// The cache file: the key (checked by load_cached before reading), the
// layout above, the inputs it leaves out, the snapshots. No timings.
template <class A, class R>
void shear_point_file_fields(A&& a, R& r) {
  a.derived("cache_key", [&] { return point_key(r.point); });
  a.derived("code_version", [] { return io::code_version(); });
  shear_point_fields(a, r);
  a.field("params/energy", r.point.energy);
  a.field("params/snapshots", r.point.snapshots);
  snapshot_list_fields(a, "snapshots", r.snapshots);
}

}  // namespace cdrheo::app
