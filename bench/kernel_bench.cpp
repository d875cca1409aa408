// The NLGS sweep alone, in both scenes: from a flowing state of simple shear
// and of the incline (quick sizes by default), the contact set and grains
// after one step are copied and swept a fixed number of times (tolerance 0,
// so every solve runs to --sweeps), best of --reps. The time per contact
// update is then the kernel's, without neighbour lists, geometry, packing,
// deposition or sampling, which whole-run figures (shear_bench's
// cpu_ns_per_update, the paper profile of docs/benchmarks.md) include.
// Usage: kernel_bench [--N 400] [--nu 0.82] [--H 20] [--theta-mu0 12] [--theta-mu 21]
//                     [--anderson 0] (the incline flow's mixing)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <string>

#include "base/format.hpp"
#include "cli/cli.hpp"
#include "contact/nlgs.hpp"
#include "contact/verlet_list.hpp"
#include "core/material.hpp"
#include "scene/incline.hpp"
#include "scene/packing.hpp"
#include "scene/simple_shear.hpp"
#include "study/solver_options.hpp"

using namespace cdrheo;

namespace {

// Wall seconds since t0.
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct KernelTime {
  std::size_t contacts = 0;
  int sweeps = 0;
  double ns_per_update = std::numeric_limits<double>::infinity();
};

// Best of `reps` solves of copies of (c, g), each `sweeps` sweeps long.
KernelTime time_sweeps(const ContactSet& c, const Grains& g, double mu, double relax, int sweeps, int reps) {
  SolverParams p;
  p.tol = 0.0;  // sum|dP| <= 0 never holds on a live state: the solve runs to the cap
  p.max_sweeps = sweeps;
  p.mu = mu;
  p.relax = relax;
  KernelTime k;
  k.contacts = c.size();
  for (int r = 0; r < reps; ++r) {
    ContactSet cc = c;
    Grains gg = g;
    const auto t0 = std::chrono::steady_clock::now();
    const SolveResult res = nlgs_solve(cc, gg, p);
    const double s = seconds_since(t0);
    k.sweeps = res.sweeps;
    k.ns_per_update = std::min(k.ns_per_update, 1e9 * s / (static_cast<double>(res.sweeps) * cc.size()));
  }
  return k;
}

void print(const char* scene, double mu, std::size_t n, const KernelTime& k) {
  std::printf("%s %g %zu %zu %d %.2f\n", scene, mu, n, k.contacts, k.sweeps, k.ns_per_update);
  std::fflush(stdout);
}

// Seconds per Verlet list build over the incline's grains (best of 5 rounds of 100).
double time_list_build(const Incline& incline) {
  VerletList list(incline.params().skin);
  double best = 1e300;
  for (int r = 0; r < 5; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < 100; ++k) list.build(incline.grains(), incline.strip());
    best = std::min(best, seconds_since(t0) / 100);
  }
  return best;
}

// The incline's flow, both cases' common inputs.
struct InclineCase {
  double H, relax, flow_time;
  int anderson, anderson_period;  // the flow's NLGS mixing (the timed sweeps have none)
  Material mat;
  std::uint64_t seed;
};

// Deposition, tilt to theta and flow_time of flow; prints the flow's costs
// (whole steps, and each step to the end of its solve split by whether it
// rebuilt its list) and returns the flowing incline.
Incline flowing_incline(const InclineCase& c, double mu, double theta) {
  InclineParams ip;
  ip.mu = mu;
  ip.dt = 0.004;
  ip.tol = 1e-3;
  ip.relax = c.relax;
  ip.anderson = c.anderson;
  ip.anderson_period = c.anderson_period;
  PileOptions opt;
  opt.H_D = c.H;
  opt.settle_dt = 0.008;
  PileInfo info;
  const auto t0 = std::chrono::steady_clock::now();
  Incline incline = make_settled_pile(opt, ip, c.mat, c.seed, &info);
  const double settle_s = seconds_since(t0);
  const std::int64_t settle_steps = incline.steps();
  const auto t1 = std::chrono::steady_clock::now();
  incline.set_angle_deg(theta);
  const double t_end = incline.time() + c.flow_time;
  double updates = 0;  // sweeps x contacts of the flow's steps
  long rebuilds = 0, sweeps_total = 0;
  // From each step's start to the end of its solve (lists, geometry, warm
  // start, sweeps), split by whether the step rebuilt its list.
  std::chrono::steady_clock::time_point step_start;
  double solve_s[2] = {0, 0}, solve_sweeps[2] = {0, 0}, solve_steps[2] = {0, 0};
  incline.set_observer({.start = [&](const Incline&) { step_start = std::chrono::steady_clock::now(); },
                        .solved = [&](const Incline& s) {
                          const int k = s.last().rebuilt ? 1 : 0;
                          solve_s[k] += seconds_since(step_start);
                          solve_sweeps[k] += s.last().sweeps;
                          solve_steps[k] += 1;
                        }});
  while (incline.time() < t_end) {
    incline.step();
    updates += static_cast<double>(incline.last().sweeps) * static_cast<double>(incline.last().contacts);
    rebuilds += incline.last().rebuilt ? 1 : 0;
    sweeps_total += incline.last().sweeps;
  }
  const double flow_s = seconds_since(t1);
  const auto flow_steps = static_cast<long long>(incline.steps() - settle_steps);
  std::printf("# incline mu = %g: deposition %.2f s (%lld steps); flow %.2f s (%lld steps, %.1f sweeps and a "
              "list rebuild every %.2f steps on average), %.2f ns per contact update counting the whole step\n",
              mu, settle_s, static_cast<long long>(settle_steps), flow_s, flow_steps,
              flow_steps > 0 ? static_cast<double>(sweeps_total) / static_cast<double>(flow_steps) : 0.0,
              rebuilds ? static_cast<double>(flow_steps) / static_cast<double>(rebuilds) : 0.0, 1e9 * flow_s / updates);
  incline.set_observer({});
  // Per step, not per update: the steps that rebuild need other sweep
  // counts than those that do not, so a per-update split would charge the
  // rebuild's fixed cost to fewer or more updates.
  auto per_step = [&](int k) {
    return solve_steps[k] > 0 ? fmt("%.0f us", 1e6 * solve_s[k] / solve_steps[k]) + " and " +
                                    fmt("%.1f sweeps", solve_sweeps[k] / solve_steps[k])
                              : std::string("(no such step)");
  };
  std::printf("# incline mu = %g: start of step to end of solve, per step: %s without a list rebuild, %s with one; "
              "the list build alone on the final state %.0f us\n", mu, per_step(0).c_str(), per_step(1).c_str(),
              1e6 * time_list_build(incline));
  return incline;
}

}  // namespace

int main(int argc, char** argv) {
  return app::run_main("kernel_bench", argc, argv, [](app::Cli& cli) {
    auto& common = cli.common();
    for (const char* name : {"--preset", "--study", "--out", "--no-plot", "--threads", "--quiet"}) cli.remove(name);
    long n = 400;
    double nu = 0.82, H = 20, theta0 = 12, theta_mu = 21, mu_f = 0.4, relax = 1.5, flow_time = 40;
    int sweeps = 100, reps = 5, anderson = 0, anderson_period = 4;
    cli.add_count("--N", n, 2, "grains of the sheared cell");
    cli.add_range("--nu", nu, 0.0, 0.9, "packing fraction of the sheared cell", "dimensionless", true, true);
    cli.add_range("--H", H, 2.0, 1000.0, "incline pile height", "mean diameters", true, true);
    cli.add_range("--theta-mu0", theta0, 0.0, 89.0, "incline angle at mu = 0", "degrees", true, true);
    cli.add_range("--theta-mu", theta_mu, 0.0, 89.0, "incline angle at the frictional mu", "degrees", true, true);
    cli.add_range("--mu", mu_f, 0.0, 10.0, "the frictional case's friction coefficient", "dimensionless", true, false);
    cli.add_range("--flow-time", flow_time, 0.0, 1e5, "incline flow before the timed state, after the tilt",
                  "sqrt(length/g)", true, false);
    cli.add_count("--sweeps", sweeps, 1, "sweeps per timed solve");
    cli.add_count("--reps", reps, 1, "timed solves per case (the best is reported)");
    app::add_anderson_options(cli, anderson, anderson_period);
    cli.set_help("--anderson", "Anderson mixing depth of the incline flow's NLGS (the timed sweeps have none), 0 = off");
    cli.parse();
    const Material mat;
    const auto seed = static_cast<std::uint64_t>(common.seed);
    std::printf("# kernel_bench: NLGS sweeps alone, %d per solve, best of %d, relax %g, one thread\n", sweeps, reps, relax);
    std::printf("# shear: N = %ld, nu = %g, dt*gd = 1e-3, tol 1e-3, after strain 1; incline: H = %g <D>, Lx = 20 <D>, "
                "dt 0.004, tol 1e-3, %g time units after the tilt\n", n, nu, H, flow_time);
    std::printf("# scene mu grains contacts sweeps ns_per_contact_update\n");
    for (const double mu : {0.0, mu_f}) {
      ShearParams sp;
      sp.mu = mu;
      sp.dstrain = 1e-3;
      sp.tol = 1e-3;
      sp.relax = relax;
      const Packing pk = make_packing(static_cast<std::size_t>(n), nu, mat, seed);
      SimpleShear shear(sp, pk.grains, pk.cell);
      while (shear.strain() < 1.0) shear.step();
      print("shear", mu, shear.grains().size(), time_sweeps(shear.contacts(), shear.grains(), mu, relax, sweeps, reps));

      Incline incline = flowing_incline({H, relax, flow_time, anderson, anderson_period, mat, seed}, mu, mu > 0 ? theta_mu : theta0);
      print("incline", mu, incline.grains().size(),
            time_sweeps(incline.contacts(), incline.grains(), mu, relax, sweeps, reps));
    }
    return 0;
  });
}
