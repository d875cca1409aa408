// Figure 17 (moneywithpressure, beyond the paper; figure 14 stays as it
// is): sigma/p against gd/sqrt(T) for every friction of the study, the
// STZ relation fitted to the fixed-volume simple-shear points only
// (src/theory/stz.hpp, as in figure 14), and the pressure-controlled points
// as its predictions: their distance from the curve in error bars, and the
// yield-stress verdict (src/analysis/stz_controlled.hpp): does sigma/p tend
// to a finite value as gd/sqrt(T) -> 0, and is it the STZ one (zeta finite)?
// Where the STZ fit finds no minimum, its iteration walking to the family's
// edge kappa -> 0, that edge (src/theory/stz_linear_limit.hpp) is the curve
// drawn and tested.
#include <chrono>
#include <cstdio>
#include <optional>

#include "analysis/alpha_fit.hpp"
#include "analysis/stz_controlled.hpp"
#include "cli/not_drawn.hpp"
#include "figkit/density_sweep_output.hpp"
#include "figkit/stz_output.hpp"
#include "figkit/sweep_figure.hpp"
#include "io/table.hpp"
#include "study/pressure_sweeps.hpp"

using namespace cdrheo;

namespace {

void write_prediction(app::FigureOutput& out, io::H5Writer& h5, const std::string& tag,
                      const app::StzControlledPrediction& p, const std::string& verdict) {
  const std::string g = "/controlled_prediction_" + tag;
  for (const auto& [name, v] : {std::pair{"I", &p.I}, {"nu", &p.nu}, {"sigma_over_p", &p.s}, {"sigma_over_p_err", &p.s_err},
                                {"gd_over_sqrtT", &p.y}, {"gd_over_sqrtT_err", &p.y_err}, {"residual", &p.residual},
                                {"sigma_over_p_on_curve", &p.s_on_curve}})
    h5.dataset(g + "/" + name, *v);
  h5.attr(g, "curve", p.on_edge ? "the STZ family's edge kappa -> 0, fitted to the fixed-volume points (/stz_edge_" +
                                      tag + ")"
                                : "the STZ fit to the fixed-volume points (/stz_" + tag + ")");
  h5.attr(g, "rms_residual", p.rms_residual);
  h5.attr(g, "chi2", p.chi2);
  h5.attr(g, "p_value", p.p_value);
  h5.attr(g, "largest_residual", p.worst_residual);
  h5.attr(g, "largest_residual_I", p.worst_I);
  h5.attr(g, "sigma_over_p_on_curve_at_lowest_rate", p.s_on_curve_at_lowest);
  h5.attr(g, "lowest_rate_fixed", p.lowest_rate_fixed);
  h5.attr(g, "lowest_rate_controlled", p.lowest_rate_controlled);
  h5.attr(g, "s_star", p.s_star);
  h5.attr(g, "s_star_err", p.s_star_err);
  if (!p.on_edge) {
    h5.attr(g, "s_star_lo95", p.s_star_lo95);
    h5.attr(g, "s_star_hi95", p.s_star_hi95);
    h5.attr(g, "delta_chi2_no_yield", p.delta_chi2_no_yield);
  }
  h5.attr(g, "no_yield_allowed95", p.no_yield_allowed95 ? 1 : 0);
  h5.attr(g, "verdict", verdict);
  io::write_table(out.file("prediction_" + tag + ".dat"),
                  {"I", "nu", "sigma_over_p", "sigma_over_p_err", "gd_over_sqrtT", "gd_over_sqrtT_err", "residual",
                   "sigma_over_p_on_curve"},
                  {p.I, p.nu, p.s, p.s_err, p.y, p.y_err, p.residual, p.s_on_curve}, out.header_lines());
}

// One friction: the fixed-volume fit (or, where the STZ fit finds no
// minimum, the family's edge), its tables, and the controlled points against it.
void analyse(app::FigureOutput& out, io::H5Writer& h5, double mu, const app::SweepOutcome* fixed,
             const app::SweepOutcome* controlled, double alpha_max_nu) {
  const std::string tag = app::friction_tag(mu), name = "mu = " + tag.substr(2) + ": ";
  if (!fixed) {
    out.not_drawn(name + "pressure-controlled points without a fixed-volume sweep to fit");
    return;
  }
  std::optional<app::StzShearAnalysis> a;
  std::optional<app::StzEdgeAnalysis> edge;
  try {
    a = app::analyse_stz_sweep(*fixed, mu, alpha_max_nu);
  } catch (const theory::StzFitFailed& e) {
    if (!e.no_convergence()) {
      out.not_drawn(name + e.what() + ", so no fit to test");
      return;
    }
    try {
      edge = app::analyse_stz_edge(*fixed, mu, e.what());
    } catch (const Error& edge_failed) {
      out.not_drawn(name + e.what() + ", and its edge kappa -> 0 does not fit either (" + edge_failed.what() +
                    "), so no fit to test");
      return;
    }
  }
  if (a) {
    app::write_stz_h5(h5, "/stz_" + tag, *a);
    app::write_stz_tables(out, tag, *a);
  } else {
    app::write_stz_edge(out, h5, "/stz_edge_" + tag, tag, *edge);
  }
  if (!controlled) {
    out.not_drawn(name + "no pressure-controlled sweep, so no prediction to test");
    return;
  }
  app::write_sweep_h5(h5, "/controlled_" + tag, *controlled);
  const app::StzControlledPrediction p = a ? app::predict_controlled(*a, *controlled) : app::predict_controlled(*edge, *controlled);
  const std::string verdict = app::yield_stress_verdict(p);
  write_prediction(out, h5, tag, p, verdict);
  app::golden_sweep_points(out, *controlled, {"gd_over_sqrtT", "T_over_p"}, tag);
  std::fprintf(stderr, "%s\n", verdict.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  return app::run_main("fig17_moneywithpressure", argc, argv, [](app::Cli& cli) {
    auto& common = cli.common();
    app::BothShearSweeps s;
    app::add_both_shear_sweep_options(cli, s);
    double alpha_max_nu = app::kAlphaFitMaxNu;
    cli.add_range("--alpha-fit-max-nu", alpha_max_nu, 0.0, 0.9,
                  "largest packing fraction in the alpha(nu) fit of the STZ analysis", "dimensionless", true, true);
    cli.parse();
    app::finish_both_shear_sweep_options(common, s);
    if (s.fixed.frictions.empty()) throw app::NotDrawn("the study gives this figure no shear densities to fit");
    const auto t0 = std::chrono::steady_clock::now();
    app::FigureOutput out(cli, "fig17_moneywithpressure", app::both_shear_sweeps_text(s), CDRHEO_FIGURE_DIR);
    const app::BothShearOutcomes o = app::run_both_shear_sweeps(s, app::sweep_run_options(s.fixed.cache_dir, common, "fig17"));
    io::H5Writer h5(out.file("fig17_moneywithpressure.h5"));
    io::write_provenance(h5, out.provenance());
    for (double mu : o.mus) analyse(out, h5, mu, o.fixed.at(mu), o.controlled.at(mu), alpha_max_nu);
    h5.commit();
    return out.finish(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  });
}
