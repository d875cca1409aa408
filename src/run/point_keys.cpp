#include "run/point_keys.hpp"

#include <cstdio>

#include "io/provenance.hpp"

namespace cdrheo::app {

namespace {

// The inputs part of a shear point's key (no version), a continued point's
// with its predecessor's inside: one version ends the whole key.
std::string shear_inputs(const ShearPoint& pt) {
  char buf[1024];
  const ShearParams& s = pt.shear;
  std::snprintf(buf, sizeof buf,
                "cdrheo-shear-point v6; N=%zu nu=%.17g strain=%.17g avg_from=%.17g transient_relaxations=%.17g "
                "window_relaxations=%.17g max_strain=%.17g sample_every=%d seed=%llu "
                "energy=%d snapshots=%d gamma_dot=%.17g dstrain=%.17g mu=%.17g tol=%.17g max_sweeps=%d relax=%.17g anderson=%d/%d "
                "skin=%.17g pressure=%.17g/%.17g/%.17g/%.17g mean_radius=%.17g relative_width=%.17g",
                pt.n, pt.nu, pt.strain, pt.avg_from, pt.transient_relaxations, pt.window_relaxations, pt.max_strain,
                pt.sample_every, static_cast<unsigned long long>(pt.seed),
                pt.energy ? 1 : 0, pt.snapshots, s.gamma_dot, s.dstrain, s.mu, s.tol, s.max_sweeps, s.relax, s.anderson,
                s.anderson_period, s.skin, s.pressure, s.pressure_strain, s.pressure_filter_strain, s.pressure_hold_strain,
                pt.material.mean_radius, pt.material.relative_width);
  std::string key = buf;
  if (pt.start_from) key += "; start_from={" + shear_inputs(*pt.start_from) + "}";
  return key;
}

}  // namespace

std::string point_key(const ShearPoint& pt) { return shear_inputs(pt) + "; simulation=" + io::simulation_version(); }

std::string incline_point_key(const InclinePoint& pt) {
  char buf[1400];
  const InclineParams& q = pt.incline;
  const PileOptions& p = pt.pile;
  std::snprintf(buf, sizeof buf,
                "cdrheo-incline-point v2; theta=%.17g g=%.17g dt=%.17g mu=%.17g tol=%.17g max_sweeps=%d relax=%.17g "
                "anderson=%d/%d skin=%.17g order=%d; Lx=%.17g H=%.17g fill=%.17g insert=%.17g ke_rest=%.17g max_settle=%.17g "
                "settle_tol=%.17g; seed=%llu settle_dt=%.17g t_max=%.17g t_min=%.17g steady_tol=%.17g accel_tol=%.17g "
                "ke_flow=%.17g t_avg=%.17g block=%.17g series_dt=%.17g sample_every=%d slab=%.17g margin=%.17g; "
                "mean_radius=%.17g relative_width=%.17g; simulation=%s",
                q.theta_deg, q.g, q.dt, q.mu, q.tol, q.max_sweeps, q.relax, q.anderson, q.anderson_period,
                q.skin, q.contact_order, p.Lx_D, p.H_D,
                p.nu_fill, p.insert_fraction, p.ke_rest, p.max_settle_time, p.settle_tol,
                static_cast<unsigned long long>(pt.seed), pt.settle_dt, pt.t_max, pt.t_min, pt.steady_tol,
                pt.accel_tol, pt.ke_flow, pt.t_avg, pt.block_time, pt.series_dt, pt.sample_every, pt.slab_D,
                pt.bulk_margin_D, pt.material.mean_radius, pt.material.relative_width,
                io::simulation_version().c_str());
  return buf;
}

}  // namespace cdrheo::app
