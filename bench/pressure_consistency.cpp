// Pressure-controlled shear against fixed volume, in replica errors: for
// each (mu, nu), R fixed-volume replicas give the mean pressure; R
// pressure-controlled replicas per feedback strain, at that pressure and
// started 0.03 looser from other seeds, must settle at nu, sigma/p, T/p and
// gamma_dot/sqrt(T) within the combined replica errors, and the feedback
// strains must agree with each other. The points are cached like sweep
// points, with the study's windows and numerics (--preset / --study).
//   pressure_consistency --points 0:0.70,0:0.78,0.4:0.70,0.4:0.75 --replicas 12
//       --feedback-strains 20,40 --feedback-strains-I 2,4 --table bench/results/pressure_consistency.txt
// The k-th feedback runs the sweeps' rule (study pressure_strain and
// pressure_strain_I): a point of target inertial number I has the strain
// constant max(tau_k, c_k / I).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "base/error.hpp"
#include "cli/cli.hpp"
#include "cli/number_list.hpp"
#include "measure/block_average.hpp"
#include "run/relaxation_window.hpp"
#include "study/density_sweeps.hpp"
#include "study/pressure_sweeps.hpp"

using namespace cdrheo;

namespace {

constexpr std::uint64_t kSeedOffset = 1000;  // the controlled replicas' seeds: independent packings
constexpr double kLooserStart = 0.03;

// "mu:nu,mu:nu,...", every value checked.
std::vector<std::pair<double, double>> parse_points(const std::string& text) {
  std::vector<std::pair<double, double>> out;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t end = std::min(text.find(',', at), text.size());
    const std::string item = text.substr(at, end - at);
    const std::size_t colon = item.find(':');
    if (colon == std::string::npos) throw Error("--points: '" + item + "' is not mu:nu");
    const auto mu = app::parse_number_list(item.substr(0, colon), "--points (mu)", -1, 10, "a friction coefficient");
    const auto nu = app::parse_number_list(item.substr(colon + 1), "--points (nu)", 0.1, 0.9, "a packing fraction in (0.1, 0.9)");
    if (mu.size() != 1 || nu.size() != 1) throw Error("--points: '" + item + "' is not mu:nu");
    if (mu[0] < 0) throw Error("--points: friction coefficient " + item.substr(0, colon) + " is negative");
    out.push_back({mu[0], nu[0]});
    at = end + 1;
  }
  return out;
}

// A point's steady value of q over its trusted replicas (an untrusted
// replica is left out and named in the table's footer), NaN where none is.
measure::MeanError steady(const app::SweepOutcome& o, std::size_t k, const char* q) {
  const measure::MeanError none{NAN, NAN, 0, 0};
  if (!o.failed[k].empty()) return none;
  if (o.replicas[k].empty()) {  // run once
    const auto it = o.results[k].steady.find(q);
    return !app::distrust_reason(o.results[k]).empty() || it == o.results[k].steady.end() ? none : it->second;
  }
  std::vector<measure::ReplicaValues> trusted;
  for (const auto& r : o.replicas[k])
    if (r.verdict.empty() && r.values.count(q)) trusted.push_back(r);
  return trusted.empty() ? none : measure::combine_replicas(trusted, q).value;
}

// The error a fixed-volume point's pressure error gives the density the
// controlled runs settle at: (err p / p) / (dln p / dnu), the slope the
// secant to the nearest other point of the same friction (NaN if none).
double nu_error_from_pressure(const std::vector<app::ShearPoint>& fixed, const app::SweepOutcome& f, std::size_t k) {
  const measure::MeanError p = steady(f, k, "p_over_gd2");
  double slope = NAN, gap = INFINITY;
  for (std::size_t j = 0; j < fixed.size(); ++j) {
    const measure::MeanError q = steady(f, j, "p_over_gd2");
    const double d = std::abs(fixed[j].nu - fixed[k].nu);
    if (j == k || fixed[j].shear.mu != fixed[k].shear.mu || std::isnan(q.mean) || !(d < gap)) continue;
    gap = d;
    slope = std::log(q.mean / p.mean) / (fixed[j].nu - fixed[k].nu);
  }
  return p.error / p.mean / std::abs(slope);
}

// The table: per point and quantity the fixed-volume value and, per
// feedback strain, the controlled one and its z; untrusted points named.
void write_table(std::ofstream& out, const app::SweepSettings& s, const std::vector<app::ShearPoint>& fixed,
                 const app::SweepOutcome& f, const app::SweepOutcome& c, const std::vector<double>& taus,
                 const std::vector<double>& constants) {
  out << "# pressure-controlled against fixed-volume shear, " << s.replicas << " replicas each (errors: the replica "
      << "scatter, measure/replica_mean.hpp); N = " << s.base.n << ", " << app::window_text(s.base)
      << ", dstrain = " << s.base.shear.dstrain << ", tol = " << s.base.shear.tol << ", filter strain "
      << s.base.shear.pressure_filter_strain << "; fixed seeds " << s.base.seed << "+, controlled "
      << s.base.seed + kSeedOffset << "+\n"
      << "# z = (controlled - fixed) / combined error; the fixed nu's error is its pressure's, "
         "(err p / p) / (dln p / dnu), the slope the secant to the nearest point of the same friction; "
         "z_tau: the last feedback (strain constant max(tau, c / I)) against the first\n"
      << "# mu nu quantity fixed err";
  for (std::size_t k = 0; k < taus.size(); ++k) out << "  tau" << taus[k] << "|" << constants[k] << "/I err z";
  out << "  z_tau\n";
  for (std::size_t k = 0; k < fixed.size(); ++k)
    for (const char* q : {"nu", "p_over_gd2", "sigma_over_p", "T_over_p", "gd_over_sqrtT", "inertial_number"}) {
      const measure::MeanError a = std::string(q) == "nu"
                                       ? measure::MeanError{fixed[k].nu, nu_error_from_pressure(fixed, f, k), 0, 0}
                                       : steady(f, k, q);
      char buf[160];
      std::snprintf(buf, sizeof buf, "%g %.3f %-16s %.5g %.2g", fixed[k].shear.mu, fixed[k].nu, q, a.mean, a.error);
      out << buf;
      for (std::size_t t = 0; t < constants.size(); ++t) {
        const measure::MeanError b = steady(c, k * constants.size() + t, q);
        std::snprintf(buf, sizeof buf, "  %.5g %.2g %+.2f", b.mean, b.error,
                      (b.mean - a.mean) / std::hypot(a.error, b.error));
        out << buf;
      }
      const measure::MeanError first = steady(c, k * constants.size(), q), last = steady(c, (k + 1) * constants.size() - 1, q);
      std::snprintf(buf, sizeof buf, "  %+.2f", (last.mean - first.mean) / std::hypot(first.error, last.error));
      out << buf << "\n";
    }
  for (std::size_t k = 0; k < c.results.size(); ++k) {
    if (!c.failed[k].empty()) out << "# controlled point " << k << ": " << c.failed[k] << "\n";
    for (const auto& r : c.replicas[k])
      if (!r.verdict.empty())
        out << "# controlled point " << k << ", replica seed " << r.seed << " left out: " << r.verdict << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  return app::run_main("pressure_consistency", argc, argv, [](app::Cli& cli) {
    auto& common = cli.common();
    app::SweepSettings s;
    app::add_sweep_options(cli, s);
    std::string points = "0:0.70,0:0.78,0.4:0.70,0.4:0.75", strains = "20,40", strains_I = "2,4";
    std::string table = "bench/results/pressure_consistency.txt";
    cli.add_string("--points", points, "state points mu:nu, comma-separated");
    cli.add_string("--feedback-strains", strains, "pressure feedback strain constants tau, comma-separated");
    cli.add_string("--feedback-strains-I", strains_I,
                   "their parts in 1 / I, c, one per tau (a point of target I runs with max(tau, c / I))");
    cli.add_string("--table", table, "output table");
    cli.parse();
    const auto pts = parse_points(points);
    const auto taus = app::parse_number_list(strains, "--feedback-strains", 1e-3, 1e6, "a feedback strain constant");
    const auto constants = app::parse_number_list(strains_I, "--feedback-strains-I", 0, 1e6, "a feedback constant");
    if (constants.size() != taus.size())
      throw Error("--feedback-strains-I: " + std::to_string(constants.size()) + " values for " +
                  std::to_string(taus.size()) + " feedback strains");
    if (s.replicas < 2) throw Error("--replicas: at least 2, the errors here are the replica scatter's");
    s.base.seed = common.seed;
    std::ofstream out(table);  // opened before the runs: an unwritable path fails at once
    if (!out) throw Error("cannot write the table '" + table + "'");
    const app::SweepOptions opt = app::sweep_run_options(s, common, "pressure");

    std::vector<app::ShearPoint> fixed;
    for (const auto& [mu, nu] : pts) {
      app::ShearPoint p = s.base;
      p.nu = nu;
      p.shear.mu = mu;
      fixed.push_back(p);
    }
    const app::SweepOutcome f = app::run_sweep(fixed, opt, s.replicas);
    std::vector<app::ShearPoint> controlled;
    for (std::size_t k = 0; k < fixed.size(); ++k) {
      const measure::MeanError p = steady(f, k, "p_over_gd2");
      if (std::isnan(p.mean)) throw Error("fixed-volume point " + std::to_string(k) + " did not run or is untrusted");
      for (std::size_t t = 0; t < taus.size(); ++t) {
        app::ShearPoint c = fixed[k];
        c.nu -= kLooserStart;
        c.seed += kSeedOffset;
        c.shear.pressure = p.mean * c.shear.gamma_dot * c.shear.gamma_dot;
        c.shear.pressure_strain = app::feedback_strain_at(taus[t], constants[t], app::prescribed_inertial_number(c));
        controlled.push_back(c);
      }
    }
    const app::SweepOutcome c = app::run_sweep(controlled, opt, s.replicas);

    write_table(out, s, fixed, f, c, taus, constants);
    out.close();
    std::fprintf(stderr, "wrote %s\n", table.c_str());
    return 0;
  });
}
