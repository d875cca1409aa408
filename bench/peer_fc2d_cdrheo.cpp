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
#include "base/cpu_clock.hpp"
#include "base/error.hpp"
#include "fc2d/fc2d_problem.hpp"

using namespace cdrheo;

namespace {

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

struct Options {
  std::string problem, solution, label = "problem";
  double mu = 0.0, target = NAN, relax = 1.0;
  double sic_seconds = 0, sic_cpu = 0;
  long sic_sweeps = 0, repeats = 5, cap = 10000000;
  bool header = false;
};

void add_options(app::Cli& cli, Options& o) {
  cli.add_string("--problem", o.problem, "fc2d_disks v1 problem file");
  cli.add_nonneg("--mu", o.mu, "Coulomb friction coefficient (not stored in the file)");
  cli.add_positive("--target-error", o.target, "Siconos full error to reach");
  cli.add_range("--relax", o.relax, 0.0, 2.0, "NLGS over-relaxation (1 = plain Gauss-Seidel, as Siconos)", "", true,
                true);
  cli.add_count("--repeats", o.repeats, 1, "timed repetitions (best is reported)");
  cli.add_count("--max-sweeps", o.cap, 1, "give up calibrating after this many sweeps");
  cli.add_string("--siconos-solution", o.solution, "Siconos solution file (k rn rt un ut) to compare velocities");
  cli.add_count("--siconos-sweeps", o.sic_sweeps, 0, "Siconos NSGS iterations (for the ratio columns)");
  cli.add_nonneg("--siconos-seconds", o.sic_seconds, "Siconos NSGS wall seconds", "s");
  cli.add_nonneg("--siconos-cpu", o.sic_cpu, "Siconos NSGS CPU seconds", "s");
  cli.add_string("--label", o.label, "first column of the row");
  cli.add_flag("--header", o.header, "print the column header first");
}

void print_header() {
  std::printf("# label nc mu relax target_err | cdrheo: sweeps wall_s cpu_s ns_per_update err | own rule: tol sweeps "
              "wall_s err | siconos: sweeps wall_s cpu_s ns_per_update(cpu) err_recomputed | cpu_ratio wall_ratio "
              "du_max du_rms dv_max dv_rms\n");
}

// 1. Calibration: the first sweep count S of a cold start at which Siconos'
// error is at most the target; `err` is that error.
long calibrate(Fc2dSystem& s, const io::Fc2dProblem& p, const Options& o, double& err) {
  long sweeps = 0;
  reset_fc2d_system(s, p);
  const SolverParams one = sweep_params(o.mu, o.relax, 0.0, 1);
  err = error_of(s, p, o.mu);
  while (err > o.target) {
    if (++sweeps > o.cap) throw Error("NLGS did not reach error " + std::to_string(o.target) + " in " +
                                      std::to_string(o.cap) + " sweeps");
    nlgs_solve(s.contacts, s.grains, one);
    err = error_of(s, p, o.mu);
  }
  return sweeps;
}

// The adapter's u = H v must be the problem's u = W r + q.
void check_adapter(const Fc2dSystem& s, const io::Fc2dProblem& p) {
  std::vector<double> un, ut, wun, wut;
  contact_velocities(s, un, ut);
  io::fc2d_apply_w(p, s.contacts.pn, s.contacts.pt, wun, wut);
  const double d = rel_diff({&un, &ut}, {&wun, &wut}, {&wun, &wut}).max;
  if (d > 1e-10) throw Error("u = H v differs from u = W r + q by " + std::to_string(d) + " (relative)");
}

// 2. The timed run of exactly S sweeps and the velocities it ends with.
struct Timed {
  Timing t;
  std::vector<double> vx, vy, rw, un, ut;  // body velocities (rw = R w) and contact velocities
};

Timed time_sweeps(Fc2dSystem& s, const io::Fc2dProblem& p, const Options& o, long sweeps, double err) {
  Timed r;
  r.t = best_of(o.repeats, [&] { run_sweeps(s, p, o.mu, o.relax, sweeps); });
  const double err_timed = error_of(s, p, o.mu);
  if (err_timed != err) throw Error("timed run ended at a different error than the calibration");
  r.vx = s.grains.vx;
  r.vy = s.grains.vy;
  r.rw.resize(s.grains.size());
  for (std::size_t a = 0; a < r.rw.size(); ++a) r.rw[a] = s.grains.r[a] * s.grains.w[a];
  contact_velocities(s, r.un, r.ut);
  return r;
}

// 3. Own stopping rule: the first tolerance of the ladder whose run ends at
// or below the target, timed (the last one tried if none does).
struct OwnRule {
  double tol = 0, err = 0;
  int sweeps = 0;
  Timing t;
};

OwnRule own_rule(Fc2dSystem& s, const io::Fc2dProblem& p, const Options& o) {
  OwnRule own;
  for (int k = 2; k <= 40; ++k) {
    own.tol = std::pow(10.0, -0.5 * k);
    reset_fc2d_system(s, p);
    const SolverParams sp = sweep_params(o.mu, o.relax, own.tol, static_cast<int>(o.cap));
    const SolveResult r = nlgs_solve(s.contacts, s.grains, sp);
    own.err = error_of(s, p, o.mu);
    own.sweeps = r.sweeps;
    if (own.err <= o.target) {
      own.t = best_of(o.repeats, [&] {
        reset_fc2d_system(s, p);
        nlgs_solve(s.contacts, s.grains, sp);
      });
      break;
    }
  }
  return own;
}

// 4. Against Siconos' solution: its recomputed error and the differences of
// the contact velocities (scale q) and the body velocities (scale v_free).
struct VsSiconos {
  Diff du{NAN, NAN}, dv{NAN, NAN};
  double err = NAN;
};

VsSiconos against_siconos(const io::Fc2dProblem& p, const Options& o, const Timed& timed) {
  VsSiconos r;
  if (o.solution.empty()) return r;
  const Solution sol = read_solution(o.solution, p.contacts.size());
  r.err = natural_map_error({sol.rn, sol.rt}, {sol.un, sol.ut}, {p.qn, p.qt}, o.mu);
  r.du = rel_diff({&timed.un, &timed.ut}, {&sol.un, &sol.ut}, {&p.qn, &p.qt});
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
  r.dv = rel_diff({&timed.vx, &timed.vy, &timed.rw}, {&ss.grains.vx, &ss.grains.vy, &srw}, {&fvx, &fvy, &frw});
  return r;
}

void print_row(const Options& o, std::size_t nc, long sweeps, double err, const Timing& t, const OwnRule& own,
               const VsSiconos& sic) {
  const double ns = 1e9 * t.cpu / (static_cast<double>(sweeps) * nc);
  const double sic_ns = o.sic_sweeps > 0 ? 1e9 * o.sic_cpu / (static_cast<double>(o.sic_sweeps) * nc) : NAN;
  std::printf("%s %zu %g %g %.3e | %ld %.4g %.4g %.2f %.3e | %.3g %d %.4g %.3e | %ld %.4g %.4g %.1f %.3e | %.1f %.1f "
              "%.2e %.2e %.2e %.2e\n",
              o.label.c_str(), nc, o.mu, o.relax, o.target, sweeps, t.wall, t.cpu, ns, err, own.tol, own.sweeps,
              own.t.wall, own.err, o.sic_sweeps, o.sic_seconds, o.sic_cpu, sic_ns, sic.err,
              o.sic_cpu > 0 ? o.sic_cpu / t.cpu : NAN, o.sic_seconds > 0 ? o.sic_seconds / t.wall : NAN, sic.du.max,
              sic.du.rms, sic.dv.max, sic.dv.rms);
}

}  // namespace

int main(int argc, char** argv) {
  return app::run_main("peer_fc2d_cdrheo", argc, argv, [](app::Cli& cli) {
    Options o;
    add_options(cli, o);
    cli.parse();
    if (o.problem.empty()) throw Error("--problem is required");
    if (o.header) print_header();
    const io::Fc2dProblem p = io::read_fc2d_problem(o.problem);
    Fc2dSystem s = make_fc2d_system(p, o.mu > 0);
    double err = 0;
    const long sweeps = calibrate(s, p, o, err);
    check_adapter(s, p);
    const Timed timed = time_sweeps(s, p, o, sweeps, err);
    const OwnRule own = own_rule(s, p, o);
    print_row(o, p.contacts.size(), sweeps, err, timed.t, own, against_siconos(p, o, timed));
    return 0;
  });
}
