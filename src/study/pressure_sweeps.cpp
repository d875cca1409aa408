#include "study/pressure_sweeps.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "base/error.hpp"
#include "base/format.hpp"
#include "study/cache_option.hpp"
#include "study/presets.hpp"
#include "study/replicas_option.hpp"

namespace cdrheo::app {

void apply_pressure_sweep_preset(const Study& s, PressureSweepSettings& sw, const std::string& figure) {
  apply_shear_numerics(s, sw.base.shear);
  sw.base.material = s.material;
  sw.base.energy = false;  // stresses, T and nu; not the energy ledger
  sw.base.n = s.pressure.n;
  sw.base.strain = s.pressure.strain;
  sw.base.avg_from = s.pressure.avg_from;
  sw.base.sample_every = s.pressure.sample_every;
  sw.base.snapshots = 0;
  sw.base.shear.pressure_strain = s.pressure.pressure_strain;
  sw.base.shear.pressure_filter_strain = s.pressure.filter_strain;
  sw.base.shear.pressure_hold_strain = s.pressure.hold_strain;
  sw.dstrain_per_I = s.pressure.dstrain_per_I;
  sw.pressure_strain_I = s.pressure.pressure_strain_I;
  sw.filter_below_I = s.pressure.filter_below_I;
  sw.continue_below_I = s.pressure.continue_below_I;
  sw.replicas = s.pressure.replicas;
  sw.frictions.clear();
  for (const StudyFriction* f : s.frictions_for(figure))
    if (!f->inertial_numbers.empty()) sw.frictions.push_back({f->mu, f->inertial_numbers, f->start_densities});
}

void add_pressure_sweep_options(Cli& cli, PressureSweepSettings& s) {
  cli.add_count("--N", s.base.n, std::size_t{2}, "grains per point");
  cli.add_positive("--strain", s.base.strain, "total shear strain per point", "strain");
  cli.add_nonneg("--avg-from", s.base.avg_from, "start of the steady-state window", "strain");
  add_replicas_option(cli, s.replicas);
  add_cache_option(cli, s.cache_dir);
  on_study(cli, [&s, figure = figure_key(cli.program())](const Study& st) { apply_pressure_sweep_preset(st, s, figure); });
}

ShearPoint pressure_point(const PressureSweepSettings& s, double mu, double I, double start_nu) {
  if (!(I > 0) || !std::isfinite(I)) throw Error("inertial number " + fmt("%g", I) + " must be positive");
  ShearPoint p = s.base;
  p.nu = start_nu;
  p.shear.mu = mu;
  p.shear.pressure = pressure_at_inertial_number(I, p.shear.gamma_dot, p.material.mean_diameter());
  const double h = std::min(s.base.shear.dstrain, s.dstrain_per_I * I);
  p.sample_every = std::max(1, static_cast<int>(std::lround(s.base.sample_every * s.base.shear.dstrain / h)));
  p.shear.dstrain = h;
  p.shear.pressure_strain = feedback_strain_at(s.base.shear.pressure_strain, s.pressure_strain_I, I);
  p.shear.pressure_filter_strain = filter_strain_at(s.base.shear.pressure_filter_strain, s.filter_below_I, I);
  if (p.avg_from >= p.strain) throw Error("--avg-from must be below --strain");
  return p;
}

std::vector<ShearPoint> pressure_sweep(const PressureSweepSettings& s, double mu) {
  std::vector<ShearPoint> pts;
  for (const InertialPoints& f : s.frictions) {
    if (f.mu != mu) continue;
    std::size_t start = 0;  // the next packing start
    for (std::size_t k = 0; k < f.inertial_numbers.size(); ++k) {
      if (!continues_previous(f.inertial_numbers, k, s.continue_below_I)) {
        pts.push_back(pressure_point(s, mu, f.inertial_numbers[k], f.start_densities.at(start++)));
        continue;
      }
      // From the final configuration of the point before: it keeps one, and
      // this point's nu is the chain's first start (unused, the key names the start).
      pts[k - 1].snapshots = std::max(pts[k - 1].snapshots, 1);
      ShearPoint p = pressure_point(s, mu, f.inertial_numbers[k], pts[k - 1].nu);
      p.start_from = std::make_shared<const ShearPoint>(pts[k - 1]);
      pts.push_back(std::move(p));
    }
  }
  return pts;
}

DensitySweeps run_pressure_sweeps(const PressureSweepSettings& s, const SweepOptions& opt) {
  std::vector<std::pair<double, std::vector<ShearPoint>>> per_friction;
  for (const InertialPoints& f : s.frictions) per_friction.emplace_back(f.mu, pressure_sweep(s, f.mu));
  return run_friction_sweeps(per_friction, opt, s.replicas);
}

std::string pressure_sweep_text(const PressureSweepSettings& s) {
  std::string counts, range;
  double lo = 1e300, hi = 0;
  for (const InertialPoints& f : s.frictions) {
    counts += (counts.empty() ? "" : "+") + std::to_string(f.inertial_numbers.size());
    for (double I : f.inertial_numbers) lo = std::min(lo, I), hi = std::max(hi, I);
  }
  if (counts.empty()) return "no points";
  return "I=" + fmt("%g", hi) + "-" + fmt("%g", lo) + " (" + counts + " points)";
}

void add_both_shear_sweep_options(Cli& cli, BothShearSweeps& s) {
  add_sweep_options(cli, s.fixed);
  on_study(cli, [&s, figure = figure_key(cli.program())](const Study& st) {
    apply_pressure_sweep_preset(st, s.controlled, figure);
  });
  cli.on_given("--replicas", [&s] { s.replicas_given = true; });
  cli.set_help("--replicas", "independent runs of every fixed-volume and pressure-controlled point; default: the "
               "study's, per kind", "");
  // The numerics and windows of the controlled points are the study's [pressure_sweep].
  cli.set_help("--N", "grains per fixed-volume point", "");
  cli.set_help("--strain", "total shear strain per fixed-volume point", "strain");
  cli.set_help("--avg-from", "start of the fixed-volume points' steady window", "strain");
}

void finish_both_shear_sweep_options(const CommonOptions& common, BothShearSweeps& s) {
  s.fixed.base.seed = s.controlled.base.seed = common.seed;
  s.controlled.cache_dir = s.fixed.cache_dir;
  if (s.replicas_given) s.controlled.replicas = s.fixed.replicas;
}

BothShearOutcomes run_both_shear_sweeps(const BothShearSweeps& s, const SweepOptions& opt) {
  BothShearOutcomes o{run_density_sweeps(s.fixed, opt), run_pressure_sweeps(s.controlled, opt), {}};
  for (const auto* all : {&o.fixed, &o.controlled})
    for (const auto& f : all->sweeps)
      if (std::find(o.mus.begin(), o.mus.end(), f.mu) == o.mus.end()) o.mus.push_back(f.mu);
  return o;
}

std::string both_shear_sweeps_text(const BothShearSweeps& s) {
  char b[400];
  std::snprintf(b, sizeof b, "fixed volume: N=%zu points=%s replicas=%d; controlled: N=%zu %s replicas=%d",
                s.fixed.base.n, point_counts_text(s.fixed.frictions).c_str(), s.fixed.replicas, s.controlled.base.n,
                pressure_sweep_text(s.controlled).c_str(), s.controlled.replicas);
  return b;
}

}  // namespace cdrheo::app
