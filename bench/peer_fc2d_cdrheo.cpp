// cdrheo's NLGS on a Siconos peer problem ("fc2d_disks v1", bench/peers/README.md),
// driven to the same full natural-map error that Siconos' fc2d NSGS reached.
//
//   peer_fc2d_cdrheo --problem P.txt --mu 0.4 --target-error 6.8e-5
//                    [--siconos-solution sol.txt --siconos-sweeps 834 --siconos-seconds 0.088
//                     --siconos-cpu 0.088] [--relax 1] [--repeats 5] [--label disks400]
//
// 1. Calibrate: from a cold start (r = 0, v = v_free, like Siconos), sweep one at
//    a time and evaluate Siconos' error after each sweep; S = first sweep at which
//    it is <= the target.
// 2. Time: cold start, exactly S sweeps with no error evaluation, best of
//    --repeats (wall and thread CPU seconds); check the error is the same.
// 3. Own stopping rule: the largest tolerance of the ladder 10^(-k/2) whose
//    stopping rule (sum|dP| <= tol sum|P|) ends at or below the target, timed.
// 4. With Siconos' solution: differences (max and 2-norm) of the contact velocities
//    u, on the scale of q, and of the body velocities v = v_free + M^-1 H^T r, on
//    the scale of v_free.
// Prints one table row (header with --header).
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "cli/cli.hpp"
#include "fc2d/fc2d_system.hpp"
#include "contact/natural_map_error.hpp"
#include "contact/nlgs.hpp"
#include "base/error.hpp"
#include "fc2d/fc2d_problem.hpp"

using namespace cdrheo;

namespace {

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

double error_of(const Fc2dSystem& s, const io::Fc2dProblem& p, double mu) {
  std::vector<double> un, ut;
  contact_velocities(s, un, ut);
  return natural_map_error({s.contacts.pn, s.contacts.pt}, {un, ut}, {p.qn, p.qt}, mu);
}

SolverParams sweep_params(double mu, double relax, double tol, int max_sweeps) {
  SolverParams sp;
  sp.mu = mu;
  sp.relax = relax;
  sp.tol = tol;
  sp.max_sweeps = max_sweeps;
  return sp;
}

// Exactly `sweeps` sweeps from a cold start. Plain Gauss-Seidel in one call;
// over-relaxed one call per sweep, because a single over-relaxed call switches
// to plain sweeps after a quarter of its cap (contact/nlgs.cpp).
void run_sweeps(Fc2dSystem& s, const io::Fc2dProblem& p, double mu, double relax, long sweeps) {
  reset_fc2d_system(s, p);
  if (relax == 1.0) {
    nlgs_solve(s.contacts, s.grains, sweep_params(mu, 1.0, 0.0, static_cast<int>(sweeps)));
    return;
  }
  const SolverParams one = sweep_params(mu, relax, 0.0, 1);
  for (long k = 0; k < sweeps; ++k) nlgs_solve(s.contacts, s.grains, one);
}

struct Timing {
  double wall = 1e300, cpu = 1e300;
};

template <class F>
Timing best_of(long repeats, F&& f) {
  Timing t;
  for (long r = 0; r < repeats; ++r) {
    const double c0 = thread_cpu_seconds();
    const auto w0 = std::chrono::steady_clock::now();
    f();
    t.wall = std::min(t.wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count());
    t.cpu = std::min(t.cpu, thread_cpu_seconds() - c0);
  }
  return t;
}

struct Solution {
  std::vector<double> rn, rt, un, ut;
};

// Siconos' solution file: "k rn rt un ut" per contact after a '#' header.
Solution read_solution(const std::string& path, std::size_t nc) {
  std::ifstream in(path);
  if (!in) throw Error("cannot open Siconos solution '" + path + "'");
  Solution s;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::size_t k = 0;
    double v[4];
    if (!(ls >> k >> v[0] >> v[1] >> v[2] >> v[3]) || k != s.rn.size())
      throw Error("Siconos solution '" + path + "': bad row " + std::to_string(s.rn.size()));
    s.rn.push_back(v[0]);
    s.rt.push_back(v[1]);
    s.un.push_back(v[2]);
    s.ut.push_back(v[3]);
  }
  if (s.rn.size() != nc) throw Error("Siconos solution '" + path + "' has " + std::to_string(s.rn.size()) +
                                     " contacts, the problem " + std::to_string(nc));
  return s;
}

using Components = std::vector<const std::vector<double>*>;

struct Diff {
  double max = 0, rms = 0;  // max|a - b| / max|s| and |a - b|_2 / |s|_2 over all components
};
// Difference of a and b on the scale of s (b itself, or the free velocities:
// a settled pile's solution velocities are near zero, so the free ones set the scale).
Diff rel_diff(const Components& a, const Components& b, const Components& s) {
  double d = 0, m = 0, d2 = 0, s2 = 0;
  for (std::size_t c = 0; c < a.size(); ++c)
    for (std::size_t k = 0; k < b[c]->size(); ++k) {
      const double e = (*a[c])[k] - (*b[c])[k], v = (*s[c])[k];
      d = std::max(d, std::abs(e));
      m = std::max(m, std::abs(v));
      d2 += e * e;
      s2 += v * v;
    }
  return {m > 0 ? d / m : d, s2 > 0 ? std::sqrt(d2 / s2) : std::sqrt(d2)};
}

}  // namespace

int main(int argc, char** argv) {
  return app::run_main("peer_fc2d_cdrheo", argc, argv, [](app::Cli& cli) {
    std::string problem, solution, label = "problem";
    double mu = 0.0, target = NAN, relax = 1.0;
    double sic_seconds = 0, sic_cpu = 0;
    long sic_sweeps = 0, repeats = 5, cap = 10000000;
    bool header = false;
    cli.add_string("--problem", problem, "fc2d_disks v1 problem file");
    cli.add_nonneg("--mu", mu, "Coulomb friction coefficient (not stored in the file)");
    cli.add_positive("--target-error", target, "Siconos full error to reach");
    cli.add_range("--relax", relax, 0.0, 2.0, "NLGS over-relaxation (1 = plain Gauss-Seidel, as Siconos)", "", true,
                  true);
    cli.add_count("--repeats", repeats, 1, "timed repetitions (best is reported)");
    cli.add_count("--max-sweeps", cap, 1, "give up calibrating after this many sweeps");
    cli.add_string("--siconos-solution", solution, "Siconos solution file (k rn rt un ut) to compare velocities");
    cli.add_count("--siconos-sweeps", sic_sweeps, 0, "Siconos NSGS iterations (for the ratio columns)");
    cli.add_nonneg("--siconos-seconds", sic_seconds, "Siconos NSGS wall seconds", "s");
    cli.add_nonneg("--siconos-cpu", sic_cpu, "Siconos NSGS CPU seconds", "s");
    cli.add_string("--label", label, "first column of the row");
    cli.add_flag("--header", header, "print the column header first");
    cli.parse();
    if (problem.empty()) throw Error("--problem is required");
    if (header)
      std::printf("# label nc mu relax target_err | cdrheo: sweeps wall_s cpu_s ns_per_update err | own rule: tol sweeps "
                  "wall_s err | siconos: sweeps wall_s cpu_s ns_per_update(cpu) err_recomputed | cpu_ratio wall_ratio "
                  "du_max du_rms dv_max dv_rms\n");
    const io::Fc2dProblem p = io::read_fc2d_problem(problem);
    const std::size_t nc = p.contacts.size();
    Fc2dSystem s = make_fc2d_system(p, mu > 0);

    // 1. calibration
    long sweeps = 0;
    reset_fc2d_system(s, p);
    const SolverParams one = sweep_params(mu, relax, 0.0, 1);
    double err = error_of(s, p, mu);
    while (err > target) {
      if (++sweeps > cap) throw Error("NLGS did not reach error " + std::to_string(target) + " in " +
                                      std::to_string(cap) + " sweeps");
      nlgs_solve(s.contacts, s.grains, one);
      err = error_of(s, p, mu);
    }
    // The adapter's u = H v must be the problem's u = W r + q.
    {
      std::vector<double> un, ut, wun, wut;
      contact_velocities(s, un, ut);
      io::fc2d_apply_w(p, s.contacts.pn, s.contacts.pt, wun, wut);
      const double d = rel_diff({&un, &ut}, {&wun, &wut}, {&wun, &wut}).max;
      if (d > 1e-10) throw Error("u = H v differs from u = W r + q by " + std::to_string(d) + " (relative)");
    }

    // 2. timing of exactly that many sweeps
    const Timing t = best_of(repeats, [&] { run_sweeps(s, p, mu, relax, sweeps); });
    const double err_timed = error_of(s, p, mu);
    if (err_timed != err) throw Error("timed run ended at a different error than the calibration");
    std::vector<double> vx = s.grains.vx, vy = s.grains.vy, rw(s.grains.size());
    for (std::size_t a = 0; a < rw.size(); ++a) rw[a] = s.grains.r[a] * s.grains.w[a];
    std::vector<double> un, ut;
    contact_velocities(s, un, ut);

    // 3. own stopping rule
    double own_tol = 0, own_err = 0;
    int own_sweeps = 0;
    Timing own;
    for (int k = 2; k <= 40; ++k) {
      own_tol = std::pow(10.0, -0.5 * k);
      reset_fc2d_system(s, p);
      const SolveResult r = nlgs_solve(s.contacts, s.grains, sweep_params(mu, relax, own_tol, static_cast<int>(cap)));
      own_err = error_of(s, p, mu);
      own_sweeps = r.sweeps;
      if (own_err <= target) {
        own = best_of(repeats, [&] {
          reset_fc2d_system(s, p);
          nlgs_solve(s.contacts, s.grains, sweep_params(mu, relax, own_tol, static_cast<int>(cap)));
        });
        break;
      }
    }

    // 4. against Siconos' solution
    Diff du{NAN, NAN}, dv{NAN, NAN};
    double sic_err = NAN;
    if (!solution.empty()) {
      const Solution sol = read_solution(solution, nc);
      sic_err = natural_map_error({sol.rn, sol.rt}, {sol.un, sol.ut}, {p.qn, p.qt}, mu);
      du = rel_diff({&un, &ut}, {&sol.un, &sol.ut}, {&p.qn, &p.qt});
      Fc2dSystem ss = make_fc2d_system(p, true);  // friction path: applies r_t (zero when mu = 0)
      ss.contacts.pn = sol.rn;
      ss.contacts.pt = sol.rt;
      apply_impulses(ss.contacts, ss.grains, true);
      std::vector<double> srw(ss.grains.size()), fvx(ss.grains.size()), fvy(fvx), frw(fvx);
      for (std::size_t a = 0; a < srw.size(); ++a) srw[a] = ss.grains.r[a] * ss.grains.w[a];
      for (std::size_t a = 0; a < p.bodies.size(); ++a) {
        fvx[a] = p.bodies[a].vx;
        fvy[a] = p.bodies[a].vy;
        frw[a] = p.bodies[a].r * p.bodies[a].w;
      }
      dv = rel_diff({&vx, &vy, &rw}, {&ss.grains.vx, &ss.grains.vy, &srw}, {&fvx, &fvy, &frw});
    }
    const double ns = 1e9 * t.cpu / (static_cast<double>(sweeps) * nc);
    const double sic_ns = sic_sweeps > 0 ? 1e9 * sic_cpu / (static_cast<double>(sic_sweeps) * nc) : NAN;
    std::printf("%s %zu %g %g %.3e | %ld %.4g %.4g %.2f %.3e | %.3g %d %.4g %.3e | %ld %.4g %.4g %.1f %.3e | %.1f %.1f "
                "%.2e %.2e %.2e %.2e\n",
                label.c_str(), nc, mu, relax, target, sweeps, t.wall, t.cpu, ns, err, own_tol, own_sweeps, own.wall,
                own_err, sic_sweeps, sic_seconds, sic_cpu, sic_ns, sic_err, sic_cpu > 0 ? sic_cpu / t.cpu : NAN,
                sic_seconds > 0 ? sic_seconds / t.wall : NAN, du.max, du.rms, dv.max, dv.rms);
    return 0;
  });
}
