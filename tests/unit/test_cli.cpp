// Command-line front end: presets, strict validation, error reporting and
// exit codes of run_main, output directory checks, quiet progress.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "cli/cli.hpp"
#include "cli/output_dir.hpp"
#include "io/progress.hpp"
#include "base/error.hpp"

namespace {

using cdrheo::app::Cli;
using cdrheo::app::CommonOptions;
namespace fs = std::filesystem;

// Owns a mutable argv; argv[0] is "prog". Pointers are rebuilt on use, so copies are safe.
struct Args {
  std::vector<std::string> strs{"prog"};
  std::vector<char*> ptrs;
  Args(std::initializer_list<const char*> args) { strs.insert(strs.end(), args.begin(), args.end()); }
  explicit Args(const std::vector<const char*>& args) { strs.insert(strs.end(), args.begin(), args.end()); }
  int argc() const { return static_cast<int>(strs.size()); }
  char** argv() {
    ptrs.clear();
    for (auto& s : strs) ptrs.push_back(s.data());
    ptrs.push_back(nullptr);
    return ptrs.data();
  }
};

struct Params {
  double nu = 0.8, dt = 1e-3, strain = 0, mu = 0.3;
  long N = 0;
  bool flag = false;
  std::string name = "abc", mode = "a";
  CommonOptions common;
};

struct Result {
  int rc;
  std::string out, err;
};

// A typical driver: common options, one of each option kind, preset defaults.
Result run(Args args, Params& p) {
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  int rc = cdrheo::app::run_main("prog", args.argc(), args.argv(), [&](Cli& cli) {
    auto& o = cli.common();
    cli.add_range("--nu", p.nu, 0, 0.9, "packing fraction", "dimensionless", true, true);
    cli.add_positive("--dt", p.dt, "time step", "s");
    cli.add_positive("--strain", p.strain, "total shear strain", "1");
    cli.add_nonneg("--mu", p.mu, "friction coefficient");
    cli.add_count("--N", p.N, 1, "number of grains");
    cli.add_flag("--flag", p.flag, "a switch");
    cli.add_string("--name", p.name, "a name");
    cli.add_choice("--mode", p.mode, {"a", "b"}, "a mode");
    cli.on_preset([&](CommonOptions& c) {
      p.strain = c.preset == "paper" ? 10 : 1;
      p.N = c.preset == "paper" ? 10000 : 100;
    });
    cli.parse();
    p.common = o;
    return 0;
  });
  std::string out = testing::internal::GetCapturedStdout();
  std::string err = testing::internal::GetCapturedStderr();
  return {rc, out, err};
}

Result run(Args args) {
  Params p;
  return run(std::move(args), p);
}

Result run_body(std::function<int(Cli&)> body, Args args = {}) {
  testing::internal::CaptureStderr();
  int rc = cdrheo::app::run_main("prog", args.argc(), args.argv(), std::move(body));
  return {rc, "", testing::internal::GetCapturedStderr()};
}

std::size_t lines(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

// A fresh directory under /tmp, removed at the end of the test.
struct TempDir {
  fs::path path = fs::temp_directory_path() /
                  ("cdrheo-test-cli-" + std::to_string(::getpid()) + "-" +
                   testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() { fs::create_directories(path); }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

TEST(Cli, Defaults) {
  Params p;
  Result r = run({}, p);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(p.common.preset, "quick");
  EXPECT_EQ(p.common.out, "");
  EXPECT_EQ(p.common.seed, 1u);
  EXPECT_EQ(p.common.threads, 0);
  EXPECT_FALSE(p.common.quiet);
  EXPECT_FALSE(p.common.no_plot);
  EXPECT_EQ(p.nu, 0.8);
  EXPECT_EQ(p.dt, 1e-3);
  EXPECT_EQ(p.strain, 1);  // quick preset
  EXPECT_EQ(p.N, 100);
  EXPECT_EQ(p.mode, "a");
}

TEST(Cli, CommonOptionsAndValuesParsed) {
  Params p;
  Result r = run({"--out", "d", "--seed", "18446744073709551615", "--threads", "3", "--quiet",
                  "--no-plot", "--nu", "0.5", "--dt=2e-4", "--N", "+7", "--mu", "0", "--flag",
                  "--name", "x y", "--mode", "b"},
                 p);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(p.common.out, "d");
  EXPECT_EQ(p.common.seed, std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(p.common.threads, 3);
  EXPECT_TRUE(p.common.quiet);
  EXPECT_TRUE(p.common.no_plot);
  EXPECT_EQ(p.nu, 0.5);
  EXPECT_EQ(p.dt, 2e-4);  // correctly rounded, same bits as the literal
  EXPECT_EQ(p.N, 7);
  EXPECT_EQ(p.mu, 0);
  EXPECT_TRUE(p.flag);
  EXPECT_EQ(p.name, "x y");
  EXPECT_EQ(p.mode, "b");
}

TEST(Cli, PresetPaperAppliesPaperDefaults) {
  for (Args a : {Args{"--preset", "paper"}, Args{"--preset=paper"}}) {
    Params p;
    Result r = run(a, p);
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_EQ(p.common.preset, "paper");
    EXPECT_EQ(p.strain, 10);
    EXPECT_EQ(p.N, 10000);
  }
}

TEST(Cli, ExplicitOptionBeatsPresetInEitherOrder) {
  for (Args a : {Args{"--preset", "paper", "--strain", "3"}, Args{"--strain", "3", "--preset", "paper"}}) {
    Params p;
    Result r = run(a, p);
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_EQ(p.strain, 3);
    EXPECT_EQ(p.N, 10000);  // options not given keep the preset value
  }
}

TEST(Cli, UnknownOptionIsOneLineError) {
  Result r = run({"--bogus", "1"});
  EXPECT_EQ(r.rc, 2);
  ASSERT_EQ(lines(r.err), 2u) << r.err;  // the message, then the --help hint
  std::string first = r.err.substr(0, r.err.find('\n'));
  EXPECT_EQ(first.rfind("prog: error: ", 0), 0u) << first;
  EXPECT_NE(first.find("--bogus"), std::string::npos) << first;
  EXPECT_NE(r.err.find("Run with --help"), std::string::npos);
}

TEST(Cli, BadValuesRejectedNamingTheOption) {
  const std::vector<std::vector<const char*>> cases = {
      {"--nu", "nan"},  {"--nu", "abc"},  {"--nu", "inf"},   {"--nu", "0"},    {"--nu", "0.9"},
      {"--nu", "0.5x"}, {"--nu", ""},     {"--dt", "-1"},    {"--dt", "0"},    {"--dt", "1e400"},
      {"--dt", "-inf"}, {"--N", "0"},     {"--N", "1.5"},    {"--N", "abc"},   {"--N", "1e3"},
      {"--mu", "-0.1"}, {"--mode", "c"},  {"--threads", "-1"}, {"--seed", "-1"},
      {"--seed", "99999999999999999999"}, {"--dt"}};
  for (const auto& c : cases) {
    std::string what = std::string(c[0]) + (c.size() > 1 ? std::string(" ") + c[1] : "");
    Result r = run(Args(c));
    EXPECT_EQ(r.rc, 2) << what;
    EXPECT_NE(r.err.find("prog: error: "), std::string::npos) << what << ": " << r.err;
    EXPECT_NE(r.err.find(c[0]), std::string::npos) << what << ": " << r.err;
    EXPECT_EQ(lines(r.err), 2u) << what << ": " << r.err;
  }
}

TEST(Cli, RepeatedOptionIsError) { EXPECT_EQ(run({"--dt", "1", "--dt", "2"}).rc, 2); }

TEST(Cli, BogusPresetNamesAllowedValues) {
  Result r = run({"--preset", "bogus"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("--preset"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("quick"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("paper"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bogus"), std::string::npos) << r.err;
}

TEST(Cli, HelpListsEveryOptionWithDefaultAndUnit) {
  Result r = run({"--help"});
  EXPECT_EQ(r.rc, 0);
  EXPECT_EQ(r.err, "");
  for (const char* s : {"--preset {quick,paper}", "[quick]", "--out DIR", "[out/prog]", "--seed INT",
                        "random seed [1]", "--threads INT", "[0] (0 = all cores for a sweep, 1 for a single run)", "--quiet", "--no-plot",
                        "--nu FLOAT", "packing fraction in (0, 0.9) [0.8] (dimensionless)", "--dt FLOAT",
                        "time step [0.001] (s)", "--strain FLOAT", "total shear strain [1] (1)",
                        "--mu FLOAT", "[0.3]", "--N INT", "number of grains [100]", "--flag",
                        "a switch [off]", "--name TEXT", "a name [abc]", "--mode {a,b}", "a mode [a]"})
    EXPECT_NE(r.out.find(s), std::string::npos) << "missing '" << s << "' in\n" << r.out;
}

TEST(Cli, SetHelpRewritesAnOptionsTextAndRejectsUnknownNames) {
  testing::internal::CaptureStdout();
  Args args{"--help"};
  const int rc = cdrheo::app::run_main("prog", args.argc(), args.argv(), [](Cli& cli) {
    cli.common();
    cli.set_help("--threads", "unused here", "none");
    EXPECT_THROW(cli.set_help("--no-such-option", "x"), std::logic_error);
    cli.parse();
    return 0;
  });
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(rc, 0);
  EXPECT_NE(out.find("unused here [0] (none)"), std::string::npos) << out;
  EXPECT_EQ(out.find("all cores"), std::string::npos) << out;
}

TEST(Cli, HelpShowsPresetDefaults) {
  Result r = run({"--help", "--preset", "paper"});
  EXPECT_EQ(r.rc, 0);
  EXPECT_NE(r.out.find("total shear strain [10]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("number of grains [10000]"), std::string::npos) << r.out;
}

TEST(Cli, InvalidOrMissingDefaultIsReported) {
  auto driver = [](double initial) {
    return [initial](Cli& cli) {
      double h = initial;
      cli.add_positive("--h", h, "step");
      cli.parse();
      return h == 2 ? 0 : 7;
    };
  };
  Result r = run_body(driver(0));
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("--h: default 0 is invalid"), std::string::npos) << r.err;
  r = run_body(driver(std::nan("")));
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("--h: required"), std::string::npos) << r.err;
  EXPECT_EQ(run_body(driver(std::nan("")), {"--h", "2"}).rc, 0);
}

TEST(Cli, BodyErrorsBecomeMessagesAndExitCodes) {
  Result r = run_body([](Cli&) -> int { throw cdrheo::Error("x"); });
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.err, "prog: error: x\n");
  r = run_body([](Cli&) -> int { throw std::out_of_range("y"); });
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.err, "prog: error: y\n");
  r = run_body([](Cli&) -> int { throw 42; });
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.err, "prog: error: unknown error\n");
  r = run_body([](Cli& cli) { cli.parse(); return 5; });
  EXPECT_EQ(r.rc, 5);
  EXPECT_EQ(r.err, "");
}

TEST(Cli, DriverMustCallParseOnceAndRegisterBefore) {
  EXPECT_EQ(run_body([](Cli&) { return 0; }).rc, 1);
  Result r = run_body([](Cli& cli) {
    cli.parse();
    double x = 1;
    cli.add_positive("--x", x, "late");
    return 0;
  });
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("after parse()"), std::string::npos) << r.err;
}

TEST(Cli, ResolveThreads) {
  EXPECT_GE(cdrheo::app::resolve_threads(0), 1u);
  EXPECT_EQ(cdrheo::app::resolve_threads(3), 3u);
}

TEST(Cli, OutputDirCreatedAndDefaultsToOutProgram) {
  TempDir tmp;
  fs::path nested = tmp.path / "a" / "b";
  EXPECT_EQ(cdrheo::app::prepare_output_dir(nested.string(), "ignored"), nested);
  EXPECT_TRUE(fs::is_directory(nested));
  EXPECT_TRUE(fs::is_empty(nested));  // the probe file is gone

  fs::path old = fs::current_path();
  fs::current_path(tmp.path);
  fs::path dir = cdrheo::app::prepare_output_dir("", "fig99_test");
  fs::current_path(old);
  EXPECT_EQ(dir, fs::path("out") / "fig99_test");
  EXPECT_TRUE(fs::is_directory(tmp.path / "out" / "fig99_test"));
}

TEST(Cli, OutputDirUnwritableThrows) {
  TempDir tmp;
  fs::path file = tmp.path / "plain";
  std::ofstream(file) << "x";
  for (fs::path bad : {fs::path("/proc/cdrheo-unwritable"), file, file / "sub"}) {
    try {
      cdrheo::app::prepare_output_dir(bad.string(), "x");
      ADD_FAILURE() << "no error for " << bad;
    } catch (const cdrheo::Error& e) {
      EXPECT_NE(std::string(e.what()).find("output directory '" + bad.string() + "' is not writable: "),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(Cli, ProgressSilentWhenQuietOrShort) {
  for (bool quiet : {true, false}) {
    testing::internal::CaptureStderr();
    {
      cdrheo::app::Progress p("label", 10, quiet);
      for (int i = 0; i <= 10; ++i) p.update(i);
      p.finish();
    }
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "") << "quiet=" << quiet;
  }
}

TEST(Cli, FormatDuration) {
  using cdrheo::app::format_duration;
  EXPECT_EQ(format_duration(19.2), "19 s");
  EXPECT_EQ(format_duration(22.14, true), "22.1 s");
  EXPECT_EQ(format_duration(252), "4.2 min");
  EXPECT_EQ(format_duration(4680), "1.3 h");
}

}  // namespace
