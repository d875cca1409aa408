// Solver work-precision on real steps: from steady simple shear, take K
// states; for each, one step with a reference solve (tol 1e-10) and one with
// each (tolerance, over-relaxation) pair, without and (with --anderson D)
// with Anderson mixing of depth D; report sweeps, time per step and the
// impulse error |P - P_ref|_1 / |P_ref|_1 (averaged over the states).
// Usage: nlgs_bench [--N 900] [--nu 0.8] [--mu 0] [--states 20]
//                   [--relaxes 1,...,1.8] [--anderson 0] [--anderson-period 4]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "cli/cli.hpp"
#include "cli/number_list.hpp"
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
    std::string relax_text = "1,1.2,1.4,1.5,1.6,1.7,1.8";
    cli.add_string("--relaxes", relax_text, "over-relaxation factors, comma-separated (default: this list, or --relax alone when given)");
    bool relax_given = false;
    cli.on_given("--relax", [&relax_given] { relax_given = true; });
    cli.on_preset([&pt](app::CommonOptions&) { pt.n = 900; pt.strain = 1.0; });
    cli.parse();
    const auto relaxes = relax_given ? std::vector<double>{pt.shear.relax}
                                     : app::parse_number_list(relax_text, "--relaxes", 0, 2, "an over-relaxation in (0, 2)");
    // Every cell without mixing, and with the depth asked for.
    std::vector<int> depths{0};
    if (pt.shear.anderson > 0) depths.push_back(pt.shear.anderson);
    Packing pk = make_packing(pt.n, pt.nu, pt.material, common.seed);
    // The flow that supplies the states, and the reference solves, use plain
    // NLGS: the states must not depend on the methods compared.
    ShearParams plain = pt.shear;
    plain.anderson = 0;
    SimpleShear sim(plain, pk.grains, pk.cell);
    while (sim.strain() < pt.strain) sim.step();  // to steady state
    const double tols[] = {1e-2, 1e-3, 1e-4, 1e-5, 1e-6};
    struct Acc { double sweeps = 0, seconds = 0, err = 0, overlap = 0; };
    const std::size_t methods = relaxes.size() * depths.size();
    std::vector<Acc> acc(std::size(tols) * methods);
    for (long s = 0; s < states; ++s) {
      for (int k = 0; k < 50; ++k) sim.step();  // decorrelate states
      const ShearState st = sim.save_state();
      ShearParams rp = plain;
      rp.tol = 1e-10;
      rp.max_sweeps = 1000000;
      SimpleShear ref(rp, sim.grains(), sim.cell());
      ref.load_state(st);
      ref.step();
      for (std::size_t a = 0; a < std::size(tols); ++a)
        for (std::size_t b = 0; b < methods; ++b) {
          ShearParams p = pt.shear;
          p.tol = tols[a];
          p.relax = relaxes[b / depths.size()];
          p.anderson = depths[b % depths.size()];
          SimpleShear t(p, sim.grains(), sim.cell());
          // One untimed step first, so that the timed one finds its buffers
          // (lists, contacts, the mixing's history) allocated and touched,
          // as every step of a run but the first does.
          t.load_state(st);
          t.step();
          t.load_state(st);
          const auto t0 = std::chrono::steady_clock::now();
          t.step();
          Acc& x = acc[a * methods + b];
          x.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          x.sweeps += t.last().sweeps;
          x.err += impulse_error(t.contacts(), ref.contacts());
          t.step();  // the overlap the step left shows at the next step
          x.overlap = std::max(x.overlap, -t.last().min_gap / pt.material.mean_diameter());
        }
    }
    std::printf("# nlgs_bench N=%zu nu=%g mu=%g dstrain=%g states=%ld anderson_period=%d\n"
                "# tol relax anderson sweeps ms_per_step impulse_err max_overlap_D\n",
                pt.n, pt.nu, pt.shear.mu, pt.shear.dstrain, states, pt.shear.anderson_period);
    for (std::size_t a = 0; a < std::size(tols); ++a)
      for (std::size_t b = 0; b < methods; ++b) {
        const Acc& x = acc[a * methods + b];
        std::printf("%g %g %d %.1f %.3f %.3g %.3g\n", tols[a], relaxes[b / depths.size()], depths[b % depths.size()],
                    x.sweeps / states, 1e3 * x.seconds / states, x.err / states, x.overlap);
      }
    return 0;
  });
}
