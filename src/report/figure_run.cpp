#include "report/figure_run.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "report/figure_catalog.hpp"

namespace cdrheo::report {
namespace fs = std::filesystem;
namespace {

std::map<std::string, std::string> read_timing(const fs::path& file) {
  std::map<std::string, std::string> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string key, value;
    if (words >> key >> value) out[key] = value;
  }
  return out;
}

// Files of one extension, the one named after the program first.
std::vector<fs::path> files_with(const fs::path& dir, const std::string& ext, const std::string& program) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ext) out.push_back(e.path());
  std::sort(out.begin(), out.end(), [&](const fs::path& a, const fs::path& b) {
    const bool am = a.stem() == program, bm = b.stem() == program;
    return am != bm ? am : a.filename() < b.filename();
  });
  return out;
}

GoldenStatus golden_status(const FigureRun& run, const fs::path& golden_dir) {
  GoldenStatus g;
  if (run.last_failure) {  // the candidate, if any, is an earlier run's
    g.state = GoldenStatus::State::not_compared;
    g.note = "the last run failed";
    return g;
  }
  const fs::path candidate = run.dir / "golden_candidate.golden";
  const fs::path reference = golden_dir / (run.program + ".golden");
  if (!fs::exists(candidate) && !run.not_drawn.empty()) {
    g.state = GoldenStatus::State::not_compared;
    g.note = "the study cannot draw it";
    return g;
  }
  if (!fs::exists(candidate)) {
    g.state = GoldenStatus::State::no_candidate;
    g.note = "the run wrote no golden_candidate.golden";
    return g;
  }
  if (!fs::exists(reference)) {
    g.state = GoldenStatus::State::no_reference;
    g.note = "no reviewed " + reference.filename().string() + " (make golden FIGS=" + run.program + ")";
    return g;
  }
  try {
    const auto ref = io::read_golden(reference.string());
    // The golden files pin one study (tests/golden/study.toml); another study's values are not theirs.
    const std::string pinned = golden_study(ref);
    if (run.preset != pinned) {
      g.state = GoldenStatus::State::not_compared;
      g.note = "study " + (run.preset.empty() ? std::string("unknown") : run.preset) + ": the golden files pin the study " +
               (pinned.empty() ? std::string("(not named)") : "'" + pinned + "'") + " (make test runs it)";
      return g;
    }
    g.keys = ref.entries.size();
    g.mismatches = io::compare_golden(ref, io::read_golden(candidate.string()));
    g.state = g.mismatches.empty() ? GoldenStatus::State::pass : GoldenStatus::State::fail;
  } catch (const std::exception& e) {
    g.state = GoldenStatus::State::error;
    g.note = e.what();
  }
  return g;
}

}  // namespace

std::string golden_study(const io::GoldenFile& f) {
  for (const std::string& h : f.header)
    if (h.rfind("inputs: preset=", 0) == 0) {
      const std::string rest = h.substr(15);
      return rest.substr(0, rest.find(' '));
    }
  return "";
}

std::string golden_summary(const GoldenStatus& g) {
  using S = GoldenStatus::State;
  switch (g.state) {
    case S::pass: return "pass (" + std::to_string(g.keys) + " keys)";
    case S::fail: return "FAIL (" + std::to_string(g.mismatches.size()) + " of " + std::to_string(g.keys) + " keys)";
    case S::no_reference: return "no reference";
    case S::no_candidate: return "no candidate";
    case S::not_compared: return "not compared";
    case S::error: return "error";
  }
  return "?";
}

std::vector<fs::path> find_figure_folders(const fs::path& out_root) {
  std::vector<fs::path> out;
  std::error_code ec;
  if (!fs::is_directory(out_root, ec)) return out;
  for (const auto& e : fs::directory_iterator(out_root)) {
    if (!e.is_directory() || figure_number(e.path().filename().string()) == 0) continue;
    bool has_output = fs::exists(e.path() / "timing.txt") || fs::exists(e.path() / kLastRunFailedFile) ||
                      fs::exists(e.path() / kNotDrawnFile);
    for (const auto& f : fs::directory_iterator(e.path()))
      if (f.path().extension() == ".h5") has_output = true;
    if (has_output) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

FigureRun read_figure_run(const fs::path& dir, const fs::path& golden_dir) {
  FigureRun run;
  run.dir = dir;
  run.folder = dir.filename().string();
  const auto timing = read_timing(dir / "timing.txt");
  run.program = timing.count("program") ? timing.at("program") : "";
  if (timing.count("preset")) run.preset = timing.at("preset");
  if (timing.count("wall_seconds")) {
    try {
      run.wall_seconds = std::stod(timing.at("wall_seconds"));
    } catch (const std::exception&) {
    }
  }
  // The HDF5 file: <program>.h5, else <folder>.h5, else the only one.
  const auto h5s = files_with(dir, ".h5", run.program.empty() ? run.folder : run.program);
  if (!h5s.empty()) run.h5 = h5s.front();
  if (run.h5) {
    try {
      run.summary = summarize_h5(run.h5->string());
      for (const auto& [k, v] : run.summary->root) {
        if (k == "program" && run.program.empty()) run.program = v;
        if (k == "preset" && run.preset.empty()) run.preset = v;
      }
    } catch (const std::exception& e) {
      run.summary_error = e.what();
    }
  }
  if (run.program.empty()) run.program = run.folder;
  run.number = figure_number(run.program);
  run.images = files_with(dir, ".png", run.program);
  run.pdfs = files_with(dir, ".pdf", run.program);
  if (std::ifstream f(dir / kLastRunFailedFile); f) {
    std::string line, all;
    while (std::getline(f, line))
      if (!line.empty()) all += (all.empty() ? "" : " ") + line;
    run.last_failure = all.empty() ? std::string("(no message)") : all;
  }
  if (std::ifstream f(dir / kNotDrawnFile); f)
    for (std::string line; std::getline(f, line);)
      if (!line.empty()) run.not_drawn.push_back(line);
  run.golden = golden_status(run, golden_dir);
  return run;
}

}  // namespace cdrheo::report
