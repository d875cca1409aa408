#pragma once
// One figure driver's output folder (out/<driver>/ or build/golden_out/<driver>/)
// as the report sees it: timing, images, HDF5 summary and golden status.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/golden.hpp"
#include "report/h5_summary.hpp"

namespace cdrheo::report {

struct GoldenStatus {
  enum class State { pass, fail, no_reference, no_candidate, not_compared, error };
  State state = State::no_candidate;
  std::size_t keys = 0;                   // reference keys compared
  std::vector<io::Mismatch> mismatches;   // for State::fail
  std::string note;                       // why not compared, or the error
};

// The study a golden file pins: NAME of its "inputs: preset=NAME" header
// line ("" if it has none).
std::string golden_study(const io::GoldenFile& f);

// "pass (12 keys)", "FAIL (2 of 12 keys)", "no reference", ...
std::string golden_summary(const GoldenStatus& status);

struct FigureRun {
  std::filesystem::path dir;
  std::string folder;          // folder name, e.g. fig04_scaledledata
  std::string program;         // driver that wrote it (timing.txt or HDF5 "program")
  int number = 0;              // figure number from the program name
  std::string preset;          // from timing.txt or HDF5
  std::optional<double> wall_seconds;  // timing.txt
  std::vector<std::filesystem::path> images, pdfs;  // <program>.png first
  std::optional<std::filesystem::path> h5;
  std::optional<H5Summary> summary;
  std::string summary_error;   // set if the HDF5 file could not be read
  GoldenStatus golden;
  // The driver's last run failed (make figures writes last_run_failed.txt
  // with its error line): what the folder holds is from an earlier run.
  std::optional<std::string> last_failure;
  // What the study's points cannot make (not_drawn.txt: the whole figure,
  // written by make figures, or a part, written by the driver), one line each.
  std::vector<std::string> not_drawn;
};

// The marker file a failed driver run leaves in its output folder.
inline constexpr const char* kLastRunFailedFile = "last_run_failed.txt";
inline constexpr const char* kNotDrawnFile = "not_drawn.txt";

// Folders of out_root whose name starts with figNN_ and that hold a
// timing.txt, an .h5 file, a failure or a not-drawn note, by name.
std::vector<std::filesystem::path> find_figure_folders(const std::filesystem::path& out_root);

// Reads one folder. golden_dir holds <program>.golden; the comparison is the
// one golden_compare makes (io::compare_golden), done only for a run of the
// study the golden files pin (golden_study: tests/golden/study.toml).
FigureRun read_figure_run(const std::filesystem::path& dir, const std::filesystem::path& golden_dir);

}  // namespace cdrheo::report
