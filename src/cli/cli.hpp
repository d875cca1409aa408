#pragma once
// Command-line front end shared by every figure driver: common options,
// strictly validated typed options, quick/paper presets and run_main, which
// turns every failure into a one-line message and an exit code.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace cdrheo::app {

struct CommonOptions {
  std::string preset = "quick";  // "quick" or "paper": studies/<preset>.toml
  std::string study;             // a study file; empty: the preset's
  std::string out;               // empty = out/<program>
  std::uint64_t seed = 1;
  int threads = 0;               // 0 = all cores, see resolve_threads
  bool quiet = false;
  bool no_plot = false;
};

// Order inside parse(), so that an explicit option always wins over a preset
// wherever it stands on the command line:
//   1. a throw-away pass reads only --preset and --study (all other
//      arguments ignored);
//   2. every on_preset() callback runs with them (study/study.hpp reads the
//      study they name) and writes its defaults into the bound variables
//      (and the common options', e.g. the seed);
//   3. help texts are refreshed so --help shows the preset's defaults;
//   4. the real pass assigns only the options given on the command line,
//      rejects unknown options and handles --help;
//   5. options not given are checked against their own rule, so a preset (or
//      initial) value that breaks it is reported, and a NaN initial value of a
//      real option means "required".
// Register options and callbacks first, then call parse() exactly once.
class Cli {
 public:
  Cli(std::string program, std::string description, int argc, char** argv);
  Cli(const Cli&) = delete;  // option callbacks hold references into *this
  Cli& operator=(const Cli&) = delete;

  // Registers --preset --study --out --seed --threads --quiet --no-plot on first call.
  CommonOptions& common();

  // Real options: finite numbers only ("nan", "inf", "abc", "1x" rejected).
  void add_positive(const std::string& name, double& var, const std::string& help,
                    const std::string& units = "");  // > 0
  void add_nonneg(const std::string& name, double& var, const std::string& help,
                  const std::string& units = "");  // >= 0
  void add_range(const std::string& name, double& var, double lo, double hi,
                 const std::string& help, const std::string& units = "",
                 bool lo_open = false, bool hi_open = false);  // [lo,hi], ends optionally open
  // Integer >= min; "1.5" and "1e3" are rejected.
  void add_count(const std::string& name, long& var, long min, const std::string& help);
  void add_count(const std::string& name, int& var, int min, const std::string& help);
  void add_count(const std::string& name, std::size_t& var, std::size_t min, const std::string& help);
  void add_flag(const std::string& name, bool& var, const std::string& help);
  void add_string(const std::string& name, std::string& var, const std::string& help);
  void add_choice(const std::string& name, std::string& var, std::vector<std::string> choices,
                  const std::string& help);

  // Replaces the help text and units of an option registered earlier (e.g. a
  // common option whose meaning is narrower in one driver).
  void set_help(const std::string& name, const std::string& help, const std::string& units = "");
  // Withdraws an option registered earlier (a shared option set holds one a
  // driver would not honour, e.g. --gamma-dot where the driver sets the rates).
  void remove(const std::string& name);

  // f() runs in parse() when the option is given on the command line (even
  // with its default value): for options whose meaning depends on it.
  void on_given(const std::string& name, std::function<void()> f);

  // apply(common) sets the defaults of the study --preset/--study name; runs
  // in parse() step 2.
  void on_preset(std::function<void(CommonOptions& common)> apply);

  // After parse(): the options given on the command line that can change a
  // result ("--N 900 --tol 0.0001"), i.e. all but --preset, --study, --out,
  // --cache, --threads, --quiet, --no-plot and --help: what overrides the study.
  std::string overrides() const;

  // Throws CLI::ParseError (incl. CallForHelp for --help); run_main handles it.
  void parse();

  bool parsed() const { return parsed_; }
  const std::string& program() const { return program_; }
  std::string help() const { return app_.help(); }
  // prepare_output_dir(common().out, program()).
  std::filesystem::path output_dir();
  CLI::App& app() { return app_; }  // escape hatch for anything not covered here

 private:
  struct Entry {
    CLI::Option* opt;
    std::string help;                    // caller's text, without default/units
    std::string units;
    std::function<std::string()> show;   // current value for "[...]" in help
    std::function<std::string()> check;  // "" if the current value is valid
  };
  void add_real(const std::string& name, double& var, const std::string& help,
                const std::string& units, std::function<std::string(double)> rule);
  template <class T>
  void add_integer(const std::string& name, T& var, T min, const std::string& help,
                   const std::string& units);
  void add_entry(CLI::Option* opt, std::string help, std::string units,
                 std::function<std::string()> show, std::function<std::string()> check);
  void require_not_parsed(const std::string& what) const;
  Entry& entry(const std::string& name, const char* caller);  // throws std::logic_error if absent

  std::string program_;
  int argc_;
  char** argv_;
  CLI::App app_;
  CommonOptions common_;
  bool common_added_ = false;
  bool parsed_ = false;
  std::vector<std::function<void(CommonOptions&)>> preset_hooks_;
  std::deque<Entry> entries_;
};

// Runs body(cli) and never lets an exception escape. Returns body's result,
// 0 after --help, 2 for a command-line error ("<program>: error: <message>"
// plus a hint), 4 (kExitNotDrawn, cli/not_drawn.hpp) for a figure the study
// cannot make ("<program>: not drawn: <why>"), 1 for any other error
// ("<program>: error: <what>").
int run_main(const char* program, int argc, char** argv, std::function<int(Cli&)> body);

// requested > 0 is returned as is; 0 means all cores (at least 1).
unsigned resolve_threads(int requested);

// More threads than this per hardware thread only slow a run down (they
// spin against each other): parse() refuses a --threads beyond it. A small
// oversubscription stays allowed (4 threads on 2 cores give the same bits).
inline constexpr int kMaxThreadsPerCore = 4;

}  // namespace cdrheo::app
