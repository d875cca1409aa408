// Tests for src/io: HDF5 wrapper, gnuplot tables, gnuplot runner.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "base/error.hpp"
#include "io/gnuplot.hpp"
#include "io/h5file.hpp"
#include "io/table.hpp"
#include "test_files.hpp"

namespace fs = std::filesystem;
using cdrheo::Error;
using namespace cdrheo::io;

namespace {

// A fresh directory per test, removed afterwards.
class Io : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("cdrheo-io-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  std::vector<std::string> listing() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_)) out.push_back(e.path().filename().string());
    return out;
  }
  fs::path dir_;
};

using cdrheo::test_files::slurp;

// Expects f() to throw cdrheo::Error whose message contains `needle`.
template <class F>
void expect_error(F f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no cdrheo::Error thrown, expected one containing: " << needle;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

void write_sample(const std::string& path) {
  H5Writer w(path);
  w.attr("/", "code_version", "v1.2-3-gabc");
  w.attr("/params", "mu", 0.3);
  w.attr("/params", "n", 1000);
  w.dataset("series/p", std::vector<double>{1.0, 2.5, -3.25}, "Pa");
  w.dataset("series/step", std::vector<std::int64_t>{0, 10, 20});
  w.commit();
}

}  // namespace

TEST_F(Io, AttributesRoundTrip) {
  const std::string path = file("a.h5");
  {
    H5Writer w(path);
    w.attr("/", "name", std::string("shear \"run\" é"));
    w.attr("/", "empty", "");
    w.attr("/params", "mu", 0.1);
    w.attr("/params/deep/er", "seed", std::int64_t{-9007199254740993});
    w.attr("params", "count", 42);
    w.attr("/params", "mu", 0.2);  // replaces
    w.commit();
  }
  H5Reader r(path);
  EXPECT_EQ(r.attr_string("/", "name"), "shear \"run\" é");
  EXPECT_EQ(r.attr_string("/", "empty"), "");
  EXPECT_EQ(r.attr_double("/params", "mu"), 0.2);
  EXPECT_EQ(r.attr_int("/params/deep/er", "seed"), -9007199254740993);
  EXPECT_EQ(r.attr_int("/params", "count"), 42);
  EXPECT_EQ(r.attr_double("/params", "count"), 42.0);  // integers convert to double
  EXPECT_TRUE(r.has("/params/deep"));
  EXPECT_TRUE(r.has_attr("/params", "mu"));
  EXPECT_FALSE(r.has_attr("/params", "nu"));
  EXPECT_FALSE(r.has_attr("/nowhere", "mu"));
  expect_error([&] { r.attr_double("/params", "nu"); }, "has no attribute 'nu' on '/params'");
  expect_error([&] { r.attr_int("/params", "mu"); }, "is not an integer");
  expect_error([&] { r.attr_string("/params", "mu"); }, "is not a string");
}

TEST_F(Io, DatasetsRoundTripWithUnits) {
  const std::string path = file("d.h5");
  const std::vector<double> p = {0.1, 1e-300, -2.0, std::numeric_limits<double>::max()};
  const std::vector<std::int64_t> steps = {0, 1, -5, std::numeric_limits<std::int64_t>::max()};
  const std::vector<double> m = {1, 2, 3, 4, 5, 6};  // 2 x 3
  {
    H5Writer w(path);
    w.dataset("series/p", p, "Pa");
    w.dataset("/series/step", steps);
    w.dataset2d("/fields/m", m, 2, 3, "m/s");
    w.dataset_attr("/series/p", "description", "mean pressure");
    expect_error([&] { w.dataset("series/p", p); }, "already has '/series/p'");
    expect_error([&] { w.dataset2d("/bad", m, 4, 4); }, "do not fill 4x4");
    expect_error([&] { w.dataset_attr("/none", "x", "y"); }, "has no dataset '/none'");
    w.commit();
  }
  H5Reader r(path);
  EXPECT_TRUE(r.has("series/p"));
  EXPECT_FALSE(r.has("/series/q"));
  EXPECT_FALSE(r.has("/no/such/deep/path"));
  EXPECT_EQ(r.read_doubles("/series/p"), p);
  EXPECT_EQ(r.read_ints("/series/step"), steps);
  EXPECT_EQ(r.read_doubles("/fields/m"), m);
  EXPECT_EQ(r.shape2d("/fields/m"), (std::pair<std::size_t, std::size_t>{2, 3}));
  EXPECT_EQ(r.attr_string("/series/p", "units"), "Pa");
  EXPECT_EQ(r.attr_string("/fields/m", "units"), "m/s");
  EXPECT_EQ(r.attr_string("/series/p", "description"), "mean pressure");
  EXPECT_FALSE(r.has_attr("/series/step", "units"));
  expect_error([&] { r.shape2d("/series/p"); }, "is not 2-D");
  expect_error([&] { r.read_ints("/series/p"); }, "cannot be read as integers");
  expect_error([&] { r.read_doubles("/series"); }, "is not a dataset");
}

TEST_F(Io, ZeroLengthDatasets) {
  const std::string path = file("z.h5");
  {
    H5Writer w(path);
    w.dataset("/empty/d", std::vector<double>{}, "s");
    w.dataset("/empty/i", std::vector<std::int64_t>{});
    w.dataset2d("/empty/m", {}, 0, 4);
    w.commit();
  }
  H5Reader r(path);
  EXPECT_TRUE(r.read_doubles("/empty/d").empty());
  EXPECT_TRUE(r.read_ints("/empty/i").empty());
  EXPECT_EQ(r.shape2d("/empty/m"), (std::pair<std::size_t, std::size_t>{0, 4}));
  EXPECT_EQ(r.attr_string("/empty/d", "units"), "s");
}

TEST_F(Io, IdenticalContentGivesIdenticalBytes) {
  write_sample(file("one.h5"));
  // HDF5 time stamps have one-second resolution: make sure they would differ.
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  write_sample(file("two.h5"));
  const std::string one = slurp(file("one.h5"));
  EXPECT_FALSE(one.empty());
  EXPECT_TRUE(one == slurp(file("two.h5")));
}

TEST_F(Io, UncommittedWriterLeavesNothing) {
  {
    H5Writer w(file("never.h5"));
    w.dataset("/x", std::vector<double>{1, 2, 3});
    EXPECT_EQ(listing().size(), 1u);  // the temporary, not the final name
    EXPECT_FALSE(fs::exists(file("never.h5")));
  }
  EXPECT_TRUE(listing().empty());
}

TEST_F(Io, CommitReplacesExistingFileAtomically) {
  const std::string path = file("out.h5");
  write_sample(path);
  {
    H5Writer w(path);
    w.attr("/", "generation", 2);
    w.dataset("/series/p", std::vector<double>{7});
    // Before commit the old file is still complete under the final name.
    H5Reader old(path);
    EXPECT_EQ(old.read_doubles("/series/p"), (std::vector<double>{1.0, 2.5, -3.25}));
    EXPECT_FALSE(old.has_attr("/", "generation"));
    w.commit();
    expect_error([&] { w.commit(); }, "already committed");
  }
  H5Reader r(path);
  EXPECT_EQ(r.attr_int("/", "generation"), 2);
  EXPECT_EQ(r.read_doubles("/series/p"), (std::vector<double>{7}));
  EXPECT_EQ(listing(), (std::vector<std::string>{"out.h5"}));
}

TEST_F(Io, ReaderErrorsNameTheFile) {
  const std::string missing = file("missing.h5");
  expect_error([&] { H5Reader r(missing); }, "'" + missing + "'");
  const std::string text = file("notes.txt");
  std::ofstream(text) << "not hdf5\n";
  expect_error([&] { H5Reader r(text); }, "'" + text + "' is not an HDF5 file");
  const std::string good = file("good.h5");
  write_sample(good);
  H5Reader r(good);
  expect_error([&] { r.read_doubles("/series/q"); }, "'" + good + "' has no dataset '/series/q'");
  expect_error([&] { r.read_doubles("/nope/q"); }, "'" + good + "' has no dataset '/nope/q'");
  expect_error([&] { r.attr_string("/nope", "x"); }, "'" + good + "' has no group or dataset");
}

TEST_F(Io, UnwritableDirectoryThrows) {
  expect_error([] { H5Writer w("/nonexistent-dir/x.h5"); },
               "cannot create HDF5 file '/nonexistent-dir/x.h5'");
  expect_error([] { write_table("/nonexistent-dir/x.dat", {"a"}, {{1.0}}); },
               "cannot write table '/nonexistent-dir/x.dat'");
}

TEST_F(Io, TableRoundTripIsExact) {
  const std::string path = file("t.dat");
  const std::vector<double> x = {0.1, 1.0 / 3.0, -1e-310, 6.02214076e23, 0.0};
  const std::vector<double> y = {std::nextafter(1.0, 2.0), -0.0, 123456789.123456789, 2e-5,
                                 std::numeric_limits<double>::infinity()};
  write_table(path, {"x", "y"}, {x, y}, {"code v1.2", "", "two\nlines"});
  const std::string text = slurp(path);
  EXPECT_EQ(text.rfind("# code v1.2\n#\n# two\n# lines\n# x y\n", 0), 0u) << text;
  const Table t = read_table(path);
  EXPECT_EQ(t.names, (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(t.column("x"), x);
  EXPECT_EQ(t.column("y"), y);
  EXPECT_TRUE(std::signbit(t.column("y")[1]));
  expect_error([&] { t.column("z"); }, "no column 'z'");
  EXPECT_EQ(listing(), (std::vector<std::string>{"t.dat"}));

  write_table(path, {"a", "b"}, {{}, {}});  // header only
  const Table empty = read_table(path);
  EXPECT_EQ(empty.names, (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(empty.column("b").empty());
}

TEST_F(Io, TableRejectsBadColumns) {
  const std::string path = file("bad.dat");
  expect_error([&] { write_table(path, {"a", "b"}, {{1, 2}, {3}}); }, "column 'b' has 1 rows");
  expect_error([&] { write_table(path, {"a"}, {{1}, {2}}); }, "1 names for 2 columns");
  expect_error([&] { write_table(path, {"a b"}, {{1}}); }, "invalid column name");
  EXPECT_TRUE(listing().empty());
  expect_error([&] { read_table(path); }, "cannot read table");
}

TEST_F(Io, FindGnuplotWithEmptyPathThrows) {
  const char* old = std::getenv("PATH");
  const std::optional<std::string> saved = old ? std::optional<std::string>(old) : std::nullopt;
  ::setenv("PATH", dir_.c_str(), 1);
  expect_error([] { find_gnuplot(); }, "gnuplot not found");
  if (saved)
    ::setenv("PATH", saved->c_str(), 1);
  else
    ::unsetenv("PATH");
}

TEST_F(Io, RunGnuplotPassesPathsSafely) {
  try {
    find_gnuplot();
  } catch (const Error& e) {
    GTEST_SKIP() << e.what();
  }
  const fs::path data = dir_ / "data dir with 'quotes'";
  fs::create_directories(data);
  const std::string script = file("print.gp");
  std::ofstream(script) << "set print datadir.'/out.txt'\nprint outstem\nunset print\n";
  run_gnuplot(script, data.string(), "it's a stem");
  EXPECT_EQ(slurp((data / "out.txt").string()), "it's a stem\n");

  const std::string bad = file("bad.gp");
  std::ofstream(bad) << "this is not gnuplot\n";
  expect_error([&] { run_gnuplot(bad, data.string(), "x"); },
               "gnuplot failed on " + bad + " (exit");
  expect_error([&] { run_gnuplot(file("none.gp"), data.string(), "x"); }, "none.gp");
}
