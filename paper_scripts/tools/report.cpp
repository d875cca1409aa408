// report: writes the reproduction report (index.html and img/) from the
// figure outputs, the golden files, the paper's figure catalog and the
// benchmark results. `make report` runs it through paper_scripts/make_report.sh,
// which also prints the page to PDF; the report CTest runs it on the golden
// test outputs with --replot.
#include <cstdio>
#include <string>

#include "cli/cli.hpp"
#include "report/report_page.hpp"

int main(int argc, char** argv) {
  return cdrheo::app::run_main("report", argc, argv, [](cdrheo::app::Cli& cli) {
    cli.app().description("Writes the reproduction report: every figure beside the paper's caption, golden status, "
                          "key numbers with errors, stability and benchmark tables, provenance.");
    std::string out = "out/report", outputs = "out", golden = "golden", catalog = "docs/figures.tsv",
                bench = "bench/results", figures = "figures";
    bool replot = false, quiet = false;
    cli.add_string("--out", out, "report folder (index.html, img/)");
    cli.add_string("--outputs", outputs, "folder holding the figure outputs <driver>/");
    cli.add_string("--golden", golden, "folder of reviewed golden files <driver>.golden");
    cli.add_string("--catalog", catalog, "the paper's figures: number, label, caption, claim (tab-separated)");
    cli.add_string("--bench", bench, "benchmark and stress results (text tables, images)");
    cli.add_string("--figures", figures, "figure sources figures/NN_label/plot.gp, used by --replot");
    cli.add_flag("--replot", replot, "draw a figure whose output has no PNG with its plot.gp (e.g. --no-plot runs)");
    cli.add_flag("--quiet", quiet, "no summary line");
    cli.parse();
    const auto r = cdrheo::report::write_report({outputs, golden, catalog, bench, figures, out, replot});
    if (!quiet)
      std::printf("report: %s/index.html: %zu of %zu figures run (%zu output folders), golden %zu pass %zu fail, "
                  "%zu last runs failed, %zu images\n",
                  out.c_str(), r.figures - r.not_run, r.figures, r.runs, r.golden_pass, r.golden_fail, r.failed_runs,
                  r.images);
    return 0;
  });
}
