#pragma once
// The reproduction report: one HTML page (index.html) with every figure
// beside the paper's caption and claim, its golden status, key numbers with
// error bars and provenance, then the STZ fit, the stability table, the
// benchmark results and a provenance table. Images are copied (or, with
// replot, drawn by the figure's plot.gp) into <report_dir>/img/, so the
// folder is self-contained. Figures, folders and bench files are found by
// listing, never from a fixed list; a catalog figure without output is
// shown as "not run".
#include <cstddef>
#include <filesystem>

namespace cdrheo::report {

struct ReportInputs {
  std::filesystem::path out_root;     // holds <driver>/ output folders
  std::filesystem::path golden_dir;   // golden/<driver>.golden
  std::filesystem::path catalog;      // docs/figures.tsv
  std::filesystem::path bench_dir;    // bench/results (may be missing)
  std::filesystem::path figures_src;  // figures/NN_label/plot.gp (for replot)
  std::filesystem::path report_dir;   // index.html goes here
  bool replot = false;                // draw a missing <driver>.png with its plot.gp
};

struct ReportOutcome {
  std::size_t figures = 0;      // catalog figures
  std::size_t runs = 0;         // output folders found
  std::size_t not_run = 0;      // catalog figures without output
  std::size_t golden_pass = 0, golden_fail = 0;
  std::size_t failed_runs = 0;  // folders whose last driver run failed
  std::size_t images = 0;       // <img> elements written
};

// Writes <report_dir>/index.html (atomically) and its img/ folder.
ReportOutcome write_report(const ReportInputs& in);

}  // namespace cdrheo::report
