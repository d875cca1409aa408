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

}  // namespace

// ---- Simple shear ------------------------------------------------------------

void apply_shear_numerics(const std::string& preset, ShearParams& shear) {
  // tol 1e-3 gives the errors of 1e-4 (they agree to 0.1% down to 1e-7 at
  // fixed dt; the error is set by dt) for 0.6-0.8x the CPU. The paper preset
  // halves dt: its integrator bias (sigma/p +0.45%, T -1% at 1e-3) would
  // otherwise be the size of its statistical errors; 1.2x the CPU.
  shear.tol = 1e-3;
  shear.dstrain = preset == "paper" ? 5e-4 : 1e-3;
}

void apply_shear_preset(const std::string& preset, ShearPoint& pt) {
  apply_shear_numerics(preset, pt.shear);
  if (preset == "paper") {
    pt.n = 2500;
    pt.strain = 10.0;
    pt.avg_from = 2.0;
  } else {
    pt.n = 900;
    pt.strain = 6.0;
    pt.avg_from = 1.0;
  }
}

void apply_sweep_preset(const std::string& preset, SweepSettings& s) {
  s.base.snapshots = 4;
  s.base.energy = false;  // the sweeps need stresses and T, not the energy ledger
  s.base.sample_every = 10;
  apply_shear_numerics(preset, s.base.shear);
  if (preset == "paper") {
    s.base.n = 2500;
    s.base.strain = 10.0;
    s.base.avg_from = 2.0;
    s.nu_frictionless = {0.60, 0.64, 0.68, 0.70, 0.72, 0.74, 0.75, 0.76, 0.77, 0.78,
                         0.79, 0.80, 0.81, 0.82, 0.825, 0.83};
    s.nu_frictional = {0.60, 0.64, 0.68, 0.70, 0.72, 0.74, 0.76, 0.77, 0.78, 0.79, 0.80};
  } else {
    s.base.n = 400;
    s.base.strain = 4.0;
    s.base.avg_from = 1.0;
    s.nu_frictionless = {0.60, 0.66, 0.70, 0.73, 0.75, 0.77, 0.79, 0.80, 0.81, 0.82};
    s.nu_frictional = {0.60, 0.66, 0.70, 0.73, 0.75, 0.77, 0.79};
  }
}

// ---- Incline -----------------------------------------------------------------

void apply_incline_preset(const std::string& preset, InclinePoint& pt) {
  pt.incline.theta_deg = 12.0;
  pt.incline.mu = 0.0;
  pt.pile.Lx_D = 20.0;
  // Work-precision (README): tol 1e-3 costs 0.62x the CPU of 1e-4 and the
  // incline grid resolves no bias from it; the dt are kept (local dt*gd of the
  // profile about 1.9e-3 quick, 1e-3 paper).
  pt.incline.tol = 1e-3;
  // As the shear runs: about 2x fewer sweeps than plain Gauss-Seidel here too.
  pt.incline.relax = 1.5;
  if (preset == "paper") {
    pt.pile.H_D = 50.0;
    pt.incline.dt = 2e-3;
    pt.t_avg = 400.0;
    pt.t_max = 4000.0;
    pt.block_time = 4.0;
    pt.bulk_margin_D = 10.0;
  } else {
    pt.pile.H_D = 20.0;
    pt.incline.dt = 4e-3;
    pt.t_avg = 100.0;
    pt.t_max = 1000.0;
    pt.block_time = 2.0;
    pt.bulk_margin_D = 5.0;
  }
}

void apply_incline_sweep_preset(const std::string& preset, InclineSweepSettings& s) {
  apply_incline_preset(preset, s.base);
  s.mu_frictional = 0.4;
  if (preset == "paper") {
    // The paper does not list its angles: 2-degree steps over the steady
    // range with one angle that stops below it (and, for mu = 0, one that
    // accelerates above it). Left out because they add nothing to any
    // figure (CPU s, this machine, 2026-12-16): mu = 0 4 deg (6 deg already
    // stops; 77) and 24 deg (22 deg already accelerates; 1788 to t_max,
    // about 600 estimated with the early verdict), and mu = 0.4 16 deg
    // (steady but untrusted at H = 50: 1.5% of its steps at the sweep cap,
    // so never drawn or fitted; 1802). --thetas-mu0 and --thetas-mu add
    // them back.
    s.theta_frictionless = {6, 8, 10, 12, 14, 16, 18, 20, 22};
    s.theta_frictional = {14, 18, 20, 22, 24, 26, 28, 30};
  } else {
    // One angle that stops and one that accelerates on each side of the
    // steady range (first-pass scan: mu = 0 steady 8-20 deg, mu = 0.4 20-26).
    // Not 10 deg for mu = 0: at the edge of the range, it is steady or
    // drifting depending on the deposited pile (it changed with the
    // deposition's tolerance); 12 deg is steady in both.
    s.base.t_avg = 60.0;
    s.base.t_max = 400.0;
    s.theta_frictionless = {4, 12, 14, 18, 26};
    s.theta_frictional = {14, 21, 24, 32};
  }
  s.thetas_mu0_text = join_angles(s.theta_frictionless);
  s.thetas_mu_text = join_angles(s.theta_frictional);
}

}  // namespace cdrheo::app
