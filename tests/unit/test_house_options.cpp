// Options are honoured or not offered: a thread count far above the
// hardware is refused (a small oversubscription is not), a withdrawn option
// is unknown, the cross-geometry figures run one frictional mu in both
// geometries and name it from the value run, and the incline verdicts name
// only inputs that can change them, under options the drivers offer.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "cli/cli.hpp"
#include "figkit/figure_output.hpp"
#include "run/incline_messages.hpp"
#include "study/cross_geometry_sweeps.hpp"
#include "study/incline_options.hpp"
#include "study/study.hpp"
#include "test_files.hpp"

namespace {

using cdrheo::app::Cli;

struct Argv {
  std::vector<std::string> s;
  std::vector<char*> p;
  explicit Argv(std::vector<std::string> words) : s(std::move(words)) {
    s.insert(s.begin(), "prog");
    for (auto& w : s) p.push_back(w.data());
    p.push_back(nullptr);
  }
  int argc() const { return static_cast<int>(s.size()); }
  char** argv() { return p.data(); }
};

int parse_threads(const std::string& n) {
  Argv a({"--threads", n});
  Cli cli("prog", "", a.argc(), a.argv());
  cli.common();
  cli.parse();
  return cli.common().threads;
}

// Every option name ("--x-y") a text mentions.
std::set<std::string> options_named(const std::string& text) {
  std::set<std::string> out;
  const std::regex re("--[a-z][a-z0-9-]*");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    out.insert(it->str());
  return out;
}

bool offers(Cli& cli, const std::string& name) { return cli.app().get_option_no_throw(name) != nullptr; }

}  // namespace

TEST(HouseOptions, ThreadsFarAboveTheHardwareAreRefused) {
  const int hw = static_cast<int>(cdrheo::app::resolve_threads(0));
  EXPECT_EQ(parse_threads("4"), 4);  // the determinism test's oversubscription
  EXPECT_EQ(parse_threads(std::to_string(cdrheo::app::kMaxThreadsPerCore * hw)),
            cdrheo::app::kMaxThreadsPerCore * hw);
  EXPECT_THROW(parse_threads(std::to_string(cdrheo::app::kMaxThreadsPerCore * hw + 1)), CLI::ValidationError);
  EXPECT_THROW(parse_threads("1000"), CLI::ValidationError);
}

TEST(HouseOptions, ARemovedOptionIsUnknownAndLeavesTheOthersIntact) {
  double a = 1, b = 2;
  Argv ok({"--b", "3"});
  Cli cli("prog", "", ok.argc(), ok.argv());
  cli.add_positive("--a", a, "first");
  cli.add_positive("--b", b, "second");
  cli.remove("--a");
  cli.parse();
  EXPECT_EQ(b, 3.0);
  EXPECT_EQ(cli.help().find("--a"), std::string::npos);
  Argv bad({"--a", "3"});
  Cli cli2("prog", "", bad.argc(), bad.argv());
  cli2.add_positive("--a", a, "first");
  cli2.remove("--a");
  EXPECT_THROW(cli2.parse(), CLI::ParseError);
  EXPECT_THROW(cli2.remove("--nothing"), std::logic_error);
}

namespace {
// The settings of a cross-geometry driver given these arguments.
cdrheo::app::CrossGeometrySettings cross_geometry(std::vector<std::string> args) {
  Argv a(std::move(args));
  Cli cli("prog", "", a.argc(), a.argv());
  auto& common = cli.common();
  cdrheo::app::CrossGeometrySettings s;
  cdrheo::app::add_cross_geometry_options(cli, s);
  cli.parse();
  cdrheo::app::finish_cross_geometry_options(common, s);
  return s;
}
}  // namespace

TEST(HouseOptions, OneFrictionalMuForBothGeometries) {
  const auto s = cross_geometry({"--mu-frictional", "0.3"});
  EXPECT_TRUE(cdrheo::app::density_sweep(s.shear, 0.4).empty());
  EXPECT_TRUE(cdrheo::app::angle_sweep(s.incline, 0.4).empty());
  ASSERT_FALSE(cdrheo::app::density_sweep(s.shear, 0.3).empty());
  ASSERT_FALSE(cdrheo::app::angle_sweep(s.incline, 0.3).empty());
  for (const auto& p : cdrheo::app::density_sweep(s.shear, 0.3)) EXPECT_EQ(p.shear.mu, 0.3);
  for (const auto& p : cdrheo::app::angle_sweep(s.incline, 0.3)) EXPECT_EQ(p.incline.mu, 0.3);
  for (const auto& p : cdrheo::app::density_sweep(s.shear, 0.0)) EXPECT_EQ(p.shear.mu, 0.0);
  EXPECT_EQ(cdrheo::app::friction_tag(s.incline.frictions.back().mu), "mu0.3");
  EXPECT_EQ(cdrheo::app::friction_tag(0.4), "mu0.4");
  EXPECT_EQ(cdrheo::app::friction_tag(0.0), "mu0");
}

// --mu-frictional and --thetas-mu name the study's one frictional entry: a
// study with two (or none) refuses them instead of guessing.
TEST(HouseOptions, FrictionOptionsNeedOneFrictionalEntry) {
  const std::string file = cdrheo::test_files::fresh_temp_dir("two-frictions").string() + "/two.toml";
  {
    std::ofstream f(file);
    f << "extends = \"quick\"\nname = \"two\"\n[[friction]]\nmu = 0.2\ndensities = [0.7]\nangles = [22]\n"
         "[[friction]]\nmu = 0.8\ndensities = [0.7]\nangles = [30]\n";
  }
  for (const char* opt : {"--mu-frictional", "--thetas-mu"})
    EXPECT_THROW(cross_geometry({"--study", file, opt, "0.3"}), cdrheo::Error) << opt;
  // Given, even with the value shown as its default (0 here), it is refused, never ignored.
  EXPECT_ANY_THROW(cross_geometry({"--study", file, "--mu-frictional", "0"}));
  // On a study with one frictional entry, its own value is a no-op.
  EXPECT_EQ(cross_geometry({"--mu-frictional", "0.4"}).incline.frictions.back().mu, 0.4);
  const auto s = cross_geometry({"--study", file});
  ASSERT_EQ(s.shear.frictions.size(), 2u);
  EXPECT_EQ(s.shear.frictions[1].mu, 0.8);
  EXPECT_EQ(cdrheo::app::angle_sweep(s.incline, 0.8).at(0).incline.theta_deg, 30);
}

// Each geometry runs its study's replicas; a given --replicas sets both.
TEST(HouseOptions, ReplicasPerGeometryAndOneOptionForBoth) {
  const std::string file = cdrheo::test_files::fresh_temp_dir("replicas").string() + "/r.toml";
  {
    std::ofstream f(file);
    f << "extends = \"quick\"\n[density_sweep]\nreplicas = 2\n[angle_sweep]\nreplicas = 3\n";
  }
  const auto study = cross_geometry({"--study", file});
  EXPECT_EQ(study.shear.replicas, 2);
  EXPECT_EQ(study.incline.replicas, 3);
  const auto given = cross_geometry({"--study", file, "--replicas", "5"});
  EXPECT_EQ(given.shear.replicas, 5);
  EXPECT_EQ(given.incline.replicas, 5);
  // The shipped quick study's own counts when nothing is given.
  const auto quick = cross_geometry({});
  const cdrheo::app::Study& q = cdrheo::app::load_study(cdrheo::app::studies_dir() + "/quick.toml");
  EXPECT_EQ(quick.shear.replicas, q.density.replicas);
  EXPECT_EQ(quick.incline.replicas, q.angle.replicas);
}

// A drifting verdict is taken over [t_steady, t_steady + t_avg]: t_max
// cannot change it. Its advice names t_min and t_avg, in the single-run
// spelling and the sweep drivers' one, and both drivers offer what it names.
TEST(HouseOptions, InclineVerdictsNameOptionsThatExistAndCanChangeThem) {
  cdrheo::app::PlateauDetector::Verdict v;
  v.q_change = 0.2;
  const std::string where = cdrheo::app::incline_where(10, 0, 50);
  const std::vector<std::string> drifting = {
      cdrheo::app::drifting_momentum_message(where, 272, 0.05, 0.03, v),
      cdrheo::app::drifting_halves_message(where, 272, v)};
  for (const auto& m : drifting) {
    EXPECT_EQ(m.find("t-max"), std::string::npos) << m;
    for (const char* o : {"--t-min", "--t-avg", "--incline-t-min", "--incline-t-avg"})
      EXPECT_NE(m.find(o), std::string::npos) << o << " missing from: " << m;
  }
  std::string all = drifting[0] + drifting[1] + cdrheo::app::creeping_message(where, 4000, 1e-3, 1e-6, 1e-2) +
                    cdrheo::app::no_plateau_message(where, 4000, v, false);
  v.q_change = -0.2;
  all += cdrheo::app::no_plateau_message(where, 4000, v, true);
  // The single-run incline drivers and the sweep drivers.
  Argv a1({}), a2({});
  Cli single("prog", "", a1.argc(), a1.argv()), sweep("prog", "", a2.argc(), a2.argv());
  cdrheo::app::InclinePoint pt;
  cdrheo::app::add_incline_options(single, pt);
  cdrheo::app::CrossGeometrySettings s;
  cdrheo::app::add_cross_geometry_options(sweep, s);
  for (const auto& o : options_named(all)) {
    const bool sweep_spelling = o.rfind("--incline-", 0) == 0;
    EXPECT_TRUE(offers(sweep_spelling ? sweep : single, o)) << o << " is named but not offered";
  }
}

// A run killed before its output was moved in leaves its staging folder: the
// next run in the folder removes those of dead processes of this host (and,
// on a shared disk, other hosts' once a day old), never a live one's; a run
// makes its own only when it writes its first file.
TEST(HouseOutput, AbandonedStagingFoldersAreRemoved) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("cdrheo-staging-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  char host[256] = {};
  ASSERT_EQ(::gethostname(host, sizeof host), 0);
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  int status = 0;
  ::waitpid(child, &status, 0);  // now a pid of no process
  const fs::path dead = dir / (".staging-" + std::string(host) + "-" + std::to_string(child));
  const fs::path alive = dir / (".staging-" + std::string(host) + "-" + std::to_string(::getppid()));
  const fs::path other_host = dir / ".staging-elsewhere-12345";
  for (const auto& d : {dead, alive, other_host}) {
    fs::create_directories(d);
    std::ofstream(d / "half_written.h5") << "x";
  }
  Argv a({"--out", dir.string(), "--no-plot", "--quiet"});
  Cli cli("prog", "", a.argc(), a.argv());
  cli.common();
  cli.parse();
  {
    cdrheo::app::FigureOutput out(cli, "prog", "", "/nonexistent");
    EXPECT_FALSE(fs::exists(dead));
    EXPECT_TRUE(fs::exists(alive));       // its process runs
    EXPECT_TRUE(fs::exists(other_host));  // fresh: may belong to a live job elsewhere
    std::size_t staging = 0;
    for (const auto& e : fs::directory_iterator(dir)) staging += e.path().filename().string().rfind(".staging-", 0) == 0;
    EXPECT_EQ(staging, 2u);  // none of its own before the first file
    std::ofstream(out.file("result.dat")) << "1\n";
    out.finish(0.0);
  }
  EXPECT_TRUE(fs::exists(dir / "result.dat"));
  fs::last_write_time(other_host, fs::file_time_type::clock::now() - std::chrono::hours(25));
  {
    cdrheo::app::FigureOutput again(cli, "prog", "", "/nonexistent");
    EXPECT_FALSE(fs::exists(other_host));  // a day old
  }
  fs::remove_all(dir);
}

// A second run that writes other files (another study's frictions) leaves
// only its own: the first run's sweep_mu0.4.dat is gone, a file cdrheo did
// not write stays.
TEST(HouseOutput, FolderDropsFilesOfTheEarlierRunOnly) {
  namespace fs = std::filesystem;
  const fs::path dir = cdrheo::test_files::fresh_temp_dir("outputs-replaced");
  std::ofstream(dir / "notes_of_the_user.txt") << "mine\n";
  Argv a(std::vector<std::string>{"--out", dir.string(), "--no-plot", "--quiet"});
  Cli cli("prog", "", a.argc(), a.argv());
  cli.common();
  cli.parse();
  auto run = [&](std::vector<std::string> leaves) {
    cdrheo::app::FigureOutput out(cli, "prog", "", "/nonexistent");
    for (const auto& leaf : leaves) std::ofstream(out.file(leaf)) << leaf << "\n";
    out.finish(0.0);
  };
  run({"sweep_mu0.dat", "sweep_mu0.4.dat"});
  EXPECT_TRUE(fs::exists(dir / "sweep_mu0.4.dat"));
  run({"sweep_mu0.2.dat"});
  EXPECT_FALSE(fs::exists(dir / "sweep_mu0.dat"));
  EXPECT_FALSE(fs::exists(dir / "sweep_mu0.4.dat"));
  EXPECT_TRUE(fs::exists(dir / "sweep_mu0.2.dat"));
  EXPECT_TRUE(fs::exists(dir / "golden_candidate.golden"));
  EXPECT_TRUE(fs::exists(dir / "notes_of_the_user.txt"));
  fs::remove_all(dir);
}
