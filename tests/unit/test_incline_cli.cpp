// Bad input to the incline drivers (figures 2 and 8): every new option is
// validated through app::Cli (one line "<program>: error: ...", exit 2 for a
// command-line error, 1 for an impossible run), and an angle with no steady
// flow ends with a message that says so. Runs the built drivers; skipped if
// they are not built.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <sys/wait.h>

namespace {

struct DriverRun {
  int rc = -1;
  std::string err;
};

std::string driver(const std::string& name) { return std::string(CDRHEO_BINARY_DIR) + "/" + name; }

DriverRun run_driver(const std::string& name, const std::string& args) {
  const auto out = std::filesystem::temp_directory_path() / ("incline_cli_" + std::to_string(::getpid()));
  std::filesystem::create_directories(out);
  const std::string cmd =
      driver(name) + " --no-plot --quiet --out " + out.string() + " " + args + " 2>&1 >/dev/null";
  DriverRun r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 512> buf;
  while (std::fgets(buf.data(), buf.size(), p)) r.err += buf.data();
  const int status = ::pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::filesystem::remove_all(out);
  return r;
}

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

class InclineCli : public testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(driver(GetParam()))) GTEST_SKIP() << GetParam() << " not built";
  }
};

// A tiny valid run (H = 6 <D>, Lx = 8 <D>) that options below replace.
const std::string kSmall = "--H 6 --Lx 8 --bulk-margin 1 --t-avg 16 --t-min 5 --dt 0.004";

}  // namespace

TEST_P(InclineCli, OutOfRangeOptionsAreOneLineErrors) {
  const char* cases[][2] = {
      {"--theta 90", "--theta"},          {"--theta -1", "--theta"},       {"--theta nan", "--theta"},
      {"--dt 0", "--dt"},                 {"--dt -0.001", "--dt"},         {"--dt 1e", "--dt"},
      {"--H 0", "--H"},                   {"--Lx -3", "--Lx"},             {"--mu -0.1", "--mu"},
      {"--skin 0", "--skin"},             {"--relax 2", "--relax"},        {"--steady-tol 0", "--steady-tol"},
      {"--accel-tol 1.5", "--accel-tol"}, {"--sample-every 0", "--sample-every"}, {"--max-sweeps 1.5", "--max-sweeps"},
      {"--slab 0", "--slab"},             {"--fill 0.95", "--fill"},       {"--t-avg inf", "--t-avg"},
      {"--bulk-margin -1", "--bulk-margin"}, {"--ke-rest 0", "--ke-rest"}, {"--settle-dt 0", "--settle-dt"},
      {"--settle-tol -1e-4", "--settle-tol"}, {"--settle-tol nan", "--settle-tol"},
      {"--anderson -1", "--anderson"},    {"--anderson 51", "--anderson"}, {"--anderson-period 0", "--anderson-period"}};
  for (const auto& c : cases) {
    const DriverRun r = run_driver(GetParam(), kSmall + " " + c[0]);
    EXPECT_EQ(r.rc, 2) << c[0] << ": " << r.err;
    EXPECT_NE(r.err.find(c[1]), std::string::npos) << c[0] << ": " << r.err;
    EXPECT_NE(r.err.find("error"), std::string::npos) << c[0] << ": " << r.err;
    EXPECT_LE(lines(r.err), 2) << c[0] << ": " << r.err;  // the message, maybe the --help hint
  }
}

TEST_P(InclineCli, InconsistentCombinationsAreOneLineErrors) {
  // No bulk between the margins; fewer than 8 blocks; a block shorter than a sample.
  for (const char* a : {"--H 6 --bulk-margin 3", "--H 6 --bulk-margin 1 --t-avg 10 --block-time 2",
                        "--H 6 --bulk-margin 1 --block-time 0.001"}) {
    const DriverRun r = run_driver(GetParam(), std::string("--Lx 8 --dt 0.004 ") + a);
    EXPECT_EQ(r.rc, 1) << a << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << a << ": " << r.err;
    EXPECT_NE(r.err.find(": error: "), std::string::npos) << a << ": " << r.err;
  }
}

TEST_P(InclineCli, NoSteadyFlowIsAClearMessage) {
  // Far above the steady range: the layer keeps accelerating.
  DriverRun r = run_driver(GetParam(), kSmall + " --theta 40 --t-max 25");
  EXPECT_EQ(r.rc, 1) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("no steady flow"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("accelerating"), std::string::npos) << r.err;
  // Below the angle of repose: the pile stops.
  r = run_driver(GetParam(), kSmall + " --theta 4 --mu 0.4 --t-max 40");
  EXPECT_EQ(r.rc, 1) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("came to rest"), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(Drivers, InclineCli, testing::Values("fig08_inclineprofs", "fig02_toruspic"));
