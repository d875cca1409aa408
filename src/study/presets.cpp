#include "study/presets.hpp"

#include <cstdio>

namespace cdrheo::app {

namespace {

std::string join_angles(const std::vector<double>& v) {
  std::string s;
  for (double x : v) {
    char b[32];
    std::snprintf(b, sizeof b, "%s%g", s.empty() ? "" : ",", x);
    s += b;
  }
  return s;
}

const std::vector<double> kNone;

const std::vector<double>& densities(const StudyFriction* f) { return f ? f->densities : kNone; }
const std::vector<double>& angles(const StudyFriction* f) { return f ? f->angles : kNone; }

}  // namespace

// ---- Simple shear ------------------------------------------------------------

void apply_shear_numerics(const Study& s, ShearParams& shear) {
  shear.dstrain = s.shear.dstrain;
  shear.tol = s.shear.tol;
  shear.relax = s.shear.relax;
  shear.max_sweeps = s.shear.max_sweeps;
  shear.skin = s.shear.skin;
}

void apply_shear_preset(const Study& s, ShearPoint& pt) {
  apply_shear_numerics(s, pt.shear);
  pt.material = s.material;
  pt.n = s.single.n;
  pt.nu = s.single.nu;
  pt.shear.mu = s.single.mu;
  pt.strain = s.single.strain;
  pt.avg_from = s.single.avg_from;
}

void apply_sweep_preset(const Study& s, SweepSettings& sw) {
  apply_shear_numerics(s, sw.base.shear);
  sw.base.material = s.material;
  sw.base.energy = false;  // the sweeps need stresses and T, not the energy ledger
  sw.base.n = s.density.n;
  sw.base.strain = s.density.strain;
  sw.base.avg_from = s.density.avg_from;
  sw.base.sample_every = s.density.sample_every;
  sw.base.snapshots = s.density.snapshots;
  sw.nu_frictionless = densities(s.frictionless());
  sw.nu_frictional = densities(s.frictional());
  if (s.frictional()) sw.mu_frictional = s.frictional()->mu;
}

// ---- Incline -----------------------------------------------------------------

void apply_incline_preset(const Study& s, InclinePoint& pt) {
  pt = s.incline;
  pt.material = s.material;
}

void apply_incline_sweep_preset(const Study& s, InclineSweepSettings& sw) {
  apply_incline_preset(s, sw.base);
  sw.base.t_avg = s.angle.t_avg;
  sw.base.t_max = s.angle.t_max;
  sw.theta_frictionless = angles(s.frictionless());
  sw.theta_frictional = angles(s.frictional());
  if (s.frictional()) sw.mu_frictional = s.frictional()->mu;
  sw.thetas_mu0_text = join_angles(sw.theta_frictionless);
  sw.thetas_mu_text = join_angles(sw.theta_frictional);
}

}  // namespace cdrheo::app
