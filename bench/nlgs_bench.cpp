// Solver work-precision on real steps: from steady simple shear, take K
// states; for each, one step with a reference solve (tol 1e-10) and one with
// each (tolerance, over-relaxation) pair; report sweeps, time per step and
// the impulse error |P - P_ref|_1 / |P_ref|_1 (averaged over the states).
// Usage: nlgs_bench [--N 900] [--nu 0.8] [--mu 0] [--states 20]
#include <chrono>
#include <cmath>
#include <cstdio>

#include "cli/cli.hpp"
#include "study/shear_options.hpp"
#include "scene/packing.hpp"
#include "scene/simple_shear.hpp"

using namespace cdrheo;

namespace {

double impulse_error(const ContactSet& a, const ContactSet& ref) {
  double num = 0, den = 0;
  for (std::size_t k = 0; k < ref.size(); ++k) {
    num += std::abs(a.pn[k] - ref.pn[k]) + std::abs(a.pt[k] - ref.pt[k]);
    den += std::abs(ref.pn[k]) + std::abs(ref.pt[k]);
  }
  return den > 0 ? num / den : 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  return app::run_main("nlgs_bench", argc, argv, [](app::Cli& cli) {
    auto& common = cli.common();
    app::ShearPoint pt;
    app::add_shear_options(cli, pt);
    long states = 20;
    cli.add_count("--states", states, 1, "number of sampled states");
    cli.on_preset([&pt](app::CommonOptions&) { pt.n = 900; pt.strain = 1.0; });
    cli.parse();
    Packing pk = make_packing(pt.n, pt.nu, pt.material, common.seed);
    SimpleShear sim(pt.shear, pk.grains, pk.cell);
    while (sim.strain() < pt.strain) sim.step();  // to steady state
    const double tols[] = {1e-2, 1e-3, 1e-4, 1e-5, 1e-6};
    const double relaxes[] = {1.0, 1.2, 1.4, 1.5, 1.6, 1.7, 1.8};
    struct Acc { double sweeps = 0, seconds = 0, err = 0, overlap = 0; };
    std::vector<Acc> acc(std::size(tols) * std::size(relaxes));
    for (long s = 0; s < states; ++s) {
      for (int k = 0; k < 50; ++k) sim.step();  // decorrelate states
      const ShearState st = sim.save_state();
      ShearParams rp = pt.shear;
      rp.tol = 1e-10;
      rp.max_sweeps = 1000000;
      SimpleShear ref(rp, sim.grains(), sim.cell());
      ref.load_state(st);
      ref.step();
      for (std::size_t a = 0; a < std::size(tols); ++a)
        for (std::size_t b = 0; b < std::size(relaxes); ++b) {
          ShearParams p = pt.shear;
          p.tol = tols[a];
          p.relax = relaxes[b];
          SimpleShear t(p, sim.grains(), sim.cell());
          t.load_state(st);
          const auto t0 = std::chrono::steady_clock::now();
          t.step();
          Acc& x = acc[a * std::size(relaxes) + b];
          x.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          x.sweeps += t.last().sweeps;
          x.err += impulse_error(t.contacts(), ref.contacts());
          t.step();  // the overlap the step left shows at the next step
          x.overlap = std::max(x.overlap, -t.last().min_gap / pt.material.mean_diameter());
        }
    }
    std::printf("# nlgs_bench N=%zu nu=%g mu=%g dstrain=%g states=%ld\n# tol relax sweeps ms_per_step impulse_err max_overlap_D\n",
                pt.n, pt.nu, pt.shear.mu, pt.shear.dstrain, states);
    for (std::size_t a = 0; a < std::size(tols); ++a)
      for (std::size_t b = 0; b < std::size(relaxes); ++b) {
        const Acc& x = acc[a * std::size(relaxes) + b];
        std::printf("%g %g %.1f %.3f %.3g %.3g\n", tols[a], relaxes[b], x.sweeps / states, 1e3 * x.seconds / states,
                    x.err / states, x.overlap);
      }
    return 0;
  });
}
