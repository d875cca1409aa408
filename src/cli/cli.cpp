#include "cli/cli.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <thread>
#include <type_traits>
#include <utility>

#include "base/error.hpp"
#include "cli/not_drawn.hpp"
#include "cli/output_dir.hpp"

namespace cdrheo::app {
namespace {

// Shortest text that reads back to the same double, so help shows 0.8, not 0.800000.
std::string fmt_real(double v) {
  char buf[32];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

// Strict parsers: the whole text must be one number. Return "" or an error.
std::string parse_real(std::string_view s, double& out) {
  if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  double v = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || end != s.data() + s.size() || ec == std::errc::invalid_argument)
    return "expected a number, got '" + std::string(s) + "'";
  if (ec != std::errc() || !std::isfinite(v))  // from_chars accepts "nan" and "inf"
    return "expected a finite number, got '" + std::string(s) + "'";
  out = v;
  return "";
}

template <class T>
std::string parse_int(std::string_view s, T& out) {
  if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  T v = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || end != s.data() + s.size() || ec == std::errc::invalid_argument)
    return std::string(std::is_signed_v<T> ? "expected an integer" : "expected a non-negative integer") +
           ", got '" + std::string(s) + "'";
  if (ec != std::errc()) return "integer out of range: '" + std::string(s) + "'";
  out = v;
  return "";
}

std::string join(const std::vector<std::string>& items, const char* sep) {
  std::string s;
  for (const auto& it : items) s += (s.empty() ? "" : sep) + it;
  return s;
}

std::string choice_error(const std::string& v, const std::vector<std::string>& choices) {
  for (const auto& c : choices)
    if (v == c) return "";
  return "must be one of {" + join(choices, ", ") + "}, got '" + v + "'";
}

// CLI11 prefixes a validator's message with the option name.
CLI::Validator choice_validator(std::vector<std::string> choices) {
  return CLI::Validator([choices](std::string& s) { return choice_error(s, choices); }, "");
}

// "packing fraction [0.8] (dimensionless)"
std::string describe(const std::string& help, const std::string& value, const std::string& units) {
  return help + " [" + value + "]" + (units.empty() ? "" : " (" + units + ")");
}

void print_error(const char* program, const char* what) {
  std::fflush(stdout);  // keep the driver's own output ahead of the error
  std::fprintf(stderr, "%s: error: %s\n", program, what);
}

}  // namespace

Cli::Cli(std::string program, std::string description, int argc, char** argv)
    : program_(std::move(program)), argc_(argc), argv_(argv), app_(std::move(description), program_) {}

void Cli::require_not_parsed(const std::string& what) const {
  if (parsed_) throw std::logic_error("Cli: " + what + " registered after parse()");
}

void Cli::add_entry(CLI::Option* opt, std::string help, std::string units,
                    std::function<std::string()> show, std::function<std::string()> check) {
  entries_.push_back({opt, std::move(help), std::move(units), std::move(show), std::move(check)});
  const Entry& e = entries_.back();
  e.opt->description(describe(e.help, e.show(), e.units));
}

CommonOptions& Cli::common() {
  if (common_added_) return common_;
  require_not_parsed("common()");
  common_added_ = true;
  add_choice("--preset", common_.preset, {"quick", "paper"},
             "the shipped study studies/<preset>.toml: quick check or paper quality");
  add_string("--study", common_.study, "study file (TOML) declaring every point; replaces --preset");
  entries_.back().opt->type_name("FILE");
  entries_.back().show = [this] { return common_.study.empty() ? "studies/" + common_.preset + ".toml" : common_.study; };
  add_string("--out", common_.out, "output directory");
  entries_.back().opt->type_name("DIR");
  entries_.back().show = [this] { return common_.out.empty() ? "out/" + program_ : common_.out; };
  add_integer<std::uint64_t>("--seed", common_.seed, 0, "random seed", "");
  add_integer<int>("--threads", common_.threads, 0,
                   "worker threads: a sweep runs its points in parallel, a single run splits its solver",
                   "0 = all cores for a sweep, 1 for a single run");
  add_flag("--quiet", common_.quiet, "no progress output");
  add_flag("--no-plot", common_.no_plot, "skip plotting");
  return common_;
}

Cli::Entry& Cli::entry(const std::string& name, const char* caller) {
  const std::string lname = name.substr(name.find_first_not_of('-'));
  for (auto& e : entries_)
    if (e.opt->check_lname(lname)) return e;
  throw std::logic_error(std::string("Cli::") + caller + ": no option " + name);
}

void Cli::set_help(const std::string& name, const std::string& help, const std::string& units) {
  require_not_parsed(name);
  Entry& e = entry(name, "set_help");
  e.help = help;
  e.units = units;
  e.opt->description(describe(e.help, e.show(), e.units));
}

void Cli::remove(const std::string& name) {
  require_not_parsed(name);
  Entry& e = entry(name, "remove");
  app_.remove_option(e.opt);  // destroys the option: drop its entry with it
  entries_.erase(std::find_if(entries_.begin(), entries_.end(), [&e](const Entry& x) { return &x == &e; }));
}

void Cli::on_given(const std::string& name, std::function<void()> f) {
  require_not_parsed(name);
  entry(name, "on_given").opt->each([f = std::move(f)](const std::string&) { f(); });
}

void Cli::add_real(const std::string& name, double& var, const std::string& help,
                   const std::string& units, std::function<std::string(double)> rule) {
  require_not_parsed(name);
  // The validator rejects bad text with a message; the callback then only converts.
  auto validate = [rule](std::string& s) {
    double v = 0;
    std::string err = parse_real(s, v);
    if (err.empty() && !(err = rule(v)).empty()) err += ", got " + s;
    return err;
  };
  CLI::Option* opt = app_.add_option(
      name, [&var](const CLI::results_t& r) { return parse_real(r.back(), var).empty(); });
  opt->type_name("FLOAT")->check(CLI::Validator(validate, ""));
  add_entry(
      opt, help, units, [&var] { return std::isnan(var) ? std::string("required") : fmt_real(var); },
      [&var, rule]() -> std::string {
        if (std::isnan(var)) return "required, no default";
        std::string err = rule(var);
        return err.empty() ? err : "default " + fmt_real(var) + " is invalid (" + err + ")";
      });
}

void Cli::add_positive(const std::string& name, double& var, const std::string& help,
                       const std::string& units) {
  add_real(name, var, help, units, [](double v) { return v > 0 ? "" : "must be > 0"; });
}

void Cli::add_nonneg(const std::string& name, double& var, const std::string& help,
                     const std::string& units) {
  add_real(name, var, help, units, [](double v) { return v >= 0 ? "" : "must be >= 0"; });
}

void Cli::add_range(const std::string& name, double& var, double lo, double hi,
                    const std::string& help, const std::string& units, bool lo_open, bool hi_open) {
  std::string interval = (lo_open ? "(" : "[") + fmt_real(lo) + ", " + fmt_real(hi) + (hi_open ? ")" : "]");
  add_real(name, var, help + " in " + interval, units,
           [=](double v) {
             bool ok = (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
             return ok ? std::string() : "must be in " + interval;
           });
}

template <class T>
void Cli::add_integer(const std::string& name, T& var, T min, const std::string& help,
                      const std::string& units) {
  require_not_parsed(name);
  auto rule = [min](T v) { return v >= min ? std::string() : "must be >= " + std::to_string(min); };
  auto validate = [rule](std::string& s) {
    T v = 0;
    std::string err = parse_int(s, v);
    if (err.empty() && !(err = rule(v)).empty()) err += ", got " + s;
    return err;
  };
  CLI::Option* opt = app_.add_option(
      name, [&var](const CLI::results_t& r) { return parse_int(r.back(), var).empty(); });
  opt->type_name("INT")->check(CLI::Validator(validate, ""));
  add_entry(opt, help, units, [&var] { return std::to_string(var); },
            [&var, rule]() -> std::string {
              std::string err = rule(var);
              return err.empty() ? err : "default " + std::to_string(var) + " is invalid (" + err + ")";
            });
}

void Cli::add_count(const std::string& name, long& var, long min, const std::string& help) {
  add_integer<long>(name, var, min, help, "");
}

void Cli::add_count(const std::string& name, int& var, int min, const std::string& help) {
  add_integer<int>(name, var, min, help, "");
}

void Cli::add_count(const std::string& name, std::size_t& var, std::size_t min, const std::string& help) {
  add_integer<std::size_t>(name, var, min, help, "");
}

void Cli::add_flag(const std::string& name, bool& var, const std::string& help) {
  require_not_parsed(name);
  add_entry(app_.add_flag(name, var), help, "", [&var] { return var ? "on" : "off"; },
            [] { return std::string(); });
}

void Cli::add_string(const std::string& name, std::string& var, const std::string& help) {
  require_not_parsed(name);
  add_entry(app_.add_option(name, var), help, "", [&var] { return var; },
            [] { return std::string(); });
}

void Cli::add_choice(const std::string& name, std::string& var, std::vector<std::string> choices,
                     const std::string& help) {
  require_not_parsed(name);
  CLI::Option* opt = app_.add_option(name, var);
  opt->type_name("{" + join(choices, ",") + "}")->check(choice_validator(choices));
  add_entry(opt, help, "", [&var] { return var; },
            [&var, choices]() -> std::string {
              std::string err = choice_error(var, choices);
              return err.empty() ? err : "default is invalid (" + err + ")";
            });
}

void Cli::on_preset(std::function<void(CommonOptions&)> apply) {
  require_not_parsed("on_preset()");
  preset_hooks_.push_back(std::move(apply));
}

void Cli::parse() {
  require_not_parsed("parse()");
  parsed_ = true;
  // Step numbers as in the header comment.
  if (common_added_) {  // 1. read --preset and --study alone; everything else is someone else's
    CLI::App pre;
    pre.set_help_flag();
    pre.allow_extras();
    auto* p = pre.add_option("--preset", common_.preset)->check(choice_validator({"quick", "paper"}));
    auto* s = pre.add_option("--study", common_.study);
    pre.parse(argc_, argv_);
    if (p->count() > 0 && s->count() > 0)
      throw CLI::ValidationError("--study", "--preset and --study both name a study: give one");
  }
  for (const auto& hook : preset_hooks_) hook(common_);  // 2.
  for (auto& e : entries_)                                      // 3.
    e.opt->description(describe(e.help, e.show(), e.units));
  app_.parse(argc_, argv_);  // 4.
  for (const auto& e : entries_)  // 5.
    if (e.opt->count() == 0)
      if (std::string err = e.check(); !err.empty()) throw CLI::ValidationError(e.opt->get_name(), err);
  if (const CLI::Option* t = app_.get_option_no_throw("--threads"); t && t->count() > 0) {
    const unsigned hw = resolve_threads(0);
    if (common_.threads > kMaxThreadsPerCore * static_cast<long>(hw))
      throw CLI::ValidationError("--threads", std::to_string(common_.threads) + " is far above this machine's " +
                                                  std::to_string(hw) + " hardware threads: more than " +
                                                  std::to_string(kMaxThreadsPerCore) +
                                                  " per core only slow the solver down (0 = all cores)");
  }
}

std::string Cli::overrides() const {
  static const char* const kNoEffect[] = {"--preset", "--study", "--out", "--cache", "--threads", "--quiet", "--no-plot",
                                          "--help"};
  std::string out;
  for (const auto& e : entries_) {
    if (e.opt->count() == 0) continue;
    const std::string name = "--" + e.opt->get_lnames().front();
    if (std::find(std::begin(kNoEffect), std::end(kNoEffect), name) != std::end(kNoEffect)) continue;
    out += (out.empty() ? "" : " ") + name;
    for (const auto& r : e.opt->results()) out += " " + r;
  }
  return out;
}

std::filesystem::path Cli::output_dir() {
  return prepare_output_dir(common_added_ ? common_.out : "", program_);
}

int run_main(const char* program, int argc, char** argv, std::function<int(Cli&)> body) {
  try {
    Cli cli(program, "", argc, argv);
    try {
      int rc = body(cli);
      if (!cli.parsed()) {  // --help and unknown options would have been ignored
        print_error(program, "internal: the driver never called Cli::parse()");
        return 1;
      }
      return rc;
    } catch (const CLI::ParseError& e) {
      if (e.get_exit_code() == 0) return cli.app().exit(e);  // --help: print it, exit 0
      std::string msg = e.what();
      for (char& c : msg)
        if (c == '\n') c = ' ';
      print_error(program, msg.c_str());
      std::fprintf(stderr, "Run with --help for options.\n");
      return 2;
    }
  } catch (const NotDrawn& e) {
    std::fprintf(stderr, "%s: not drawn: %s\n", program, e.what());
    return kExitNotDrawn;
  } catch (const std::exception& e) {  // cdrheo::Error and everything else with a what()
    print_error(program, e.what());
    return 1;
  } catch (...) {
    print_error(program, "unknown error");
    return 1;
  }
}

unsigned resolve_threads(int requested) {
  if (requested > 0) return static_cast<unsigned>(requested);
  unsigned n = std::thread::hardware_concurrency();  // may be 0 if unknown
  return n > 0 ? n : 1;
}

}  // namespace cdrheo::app
