#include "io/golden.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "base/error.hpp"
#include "test_files.hpp"

namespace {

namespace fs = std::filesystem;
using cdrheo::io::GoldenEntry;
using cdrheo::io::GoldenFile;

// A per-test scratch directory; gtest_discover_tests may run tests in parallel.
fs::path scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return fs::temp_directory_path() / ("cdrheo_golden_" + std::to_string(::getpid()) + "_" + info->name());
}

std::string scratch(const std::string& leaf) {
  fs::create_directories(scratch_dir());
  return (scratch_dir() / leaf).string();
}

std::string write_text(const std::string& leaf, const std::string& text) {
  const std::string path = scratch(leaf);
  std::ofstream(path) << text;
  return path;
}

using cdrheo::test_files::slurp;

GoldenFile one_entry(double value, double rel_tol, double abs_tol) {
  return {"fig_test", {}, {{"x", value, rel_tol, abs_tol, "test entry"}}};
}

// The error message of reading `body` as a golden file ("" if it reads fine).
std::string read_error(const std::string& body) {
  try {
    cdrheo::io::read_golden(write_text("bad.golden", "# cdrheo golden file: bad\n" + body));
  } catch (const cdrheo::Error& e) {
    return e.what();
  }
  return "";
}

class Golden : public ::testing::Test {
 protected:
  void TearDown() override { fs::remove_all(scratch_dir()); }
};

}  // namespace

TEST_F(Golden, RoundTripIsBitExact) {
  GoldenFile f{"fig04_scaledledata", cdrheo::io::golden_header("preset=quick N=400 seed=1"), {}};
  const double specials[] = {0.1, 1.0 / 3.0, -0.0, 1e-300, 4.9406564584124654e-324,
                             std::numeric_limits<double>::max(), -2.5e17, 12.345678901234567};
  for (double v : specials) f.entries.push_back({"s" + std::to_string(f.entries.size()), v, 0.05, 0, "special"});
  std::mt19937_64 rng(42);
  while (f.entries.size() < 200) {
    const double v = std::bit_cast<double>(rng());
    if (std::isfinite(v)) f.entries.push_back({"r:" + std::to_string(f.entries.size()), v, 1e-12, 1e-300, "random bits"});
  }
  const std::string path = scratch("rt.golden");
  cdrheo::io::write_golden(path, f);
  const GoldenFile g = cdrheo::io::read_golden(path);

  EXPECT_EQ(g.name, f.name);
  EXPECT_EQ(g.header, f.header);
  ASSERT_EQ(g.entries.size(), f.entries.size());
  for (std::size_t i = 0; i < f.entries.size(); ++i) {
    EXPECT_EQ(g.entries[i].key, f.entries[i].key);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(g.entries[i].value), std::bit_cast<std::uint64_t>(f.entries[i].value))
        << f.entries[i].key;
    EXPECT_EQ(g.entries[i].rel_tol, f.entries[i].rel_tol);
    EXPECT_EQ(g.entries[i].abs_tol, f.entries[i].abs_tol);
    EXPECT_EQ(g.entries[i].justification, f.entries[i].justification);
  }
  // Writing what was read reproduces the file byte for byte (clean diffs).
  const std::string again = scratch("rt2.golden");
  cdrheo::io::write_golden(again, g);
  EXPECT_EQ(slurp(again), slurp(path));
  EXPECT_TRUE(cdrheo::io::compare_golden(f, g).empty());
}

TEST_F(Golden, ComparatorPassesIdenticalAndFailsJustBeyondTolerance) {
  const GoldenFile ref = one_entry(12.5, 0.05, 0.0);
  EXPECT_TRUE(cdrheo::io::compare_golden(ref, ref).empty());
  EXPECT_TRUE(cdrheo::io::compare_golden(ref, one_entry(12.5 * (1 + 0.05 * 0.999), 0, 0)).empty());
  EXPECT_TRUE(cdrheo::io::compare_golden(ref, one_entry(12.5 * (1 - 0.05 * 0.999), 0, 0)).empty());

  const auto above = cdrheo::io::compare_golden(ref, one_entry(12.5 * (1 + 0.05 * 1.001), 0, 0));
  ASSERT_EQ(above.size(), 1u);
  EXPECT_EQ(above[0].key, "x");
  EXPECT_EQ(above[0].what, "out of tolerance");
  EXPECT_NEAR(above[0].rel_err, 0.05 * 1.001, 1e-12);
  EXPECT_DOUBLE_EQ(above[0].allowed, 0.05);
  EXPECT_NE(cdrheo::io::format_mismatches(above).find("x: out of tolerance"), std::string::npos);
  EXPECT_EQ(cdrheo::io::compare_golden(ref, one_entry(12.5 * (1 - 0.05 * 1.001), 0, 0)).size(), 1u);
}

TEST_F(Golden, ReferenceToleranceIsUsedNotCandidate) {
  const GoldenFile ref = one_entry(1.0, 1e-12, 0.0);
  EXPECT_EQ(cdrheo::io::compare_golden(ref, one_entry(1.001, 0.5, 0.5)).size(), 1u);
}

TEST_F(Golden, AbsoluteFallBackNearZero) {
  const GoldenFile ref = one_entry(0.0, 0.1, 1e-12);
  EXPECT_TRUE(cdrheo::io::compare_golden(ref, one_entry(0.9e-12, 0, 0)).empty());
  EXPECT_TRUE(cdrheo::io::compare_golden(ref, one_entry(-0.9e-12, 0, 0)).empty());
  const auto m = cdrheo::io::compare_golden(ref, one_entry(1.1e-12, 0, 0));
  ASSERT_EQ(m.size(), 1u);
  EXPECT_DOUBLE_EQ(m[0].rel_err, 1.1e-12);  // absolute, since expected == 0
  EXPECT_DOUBLE_EQ(m[0].allowed, 1e-12);
  // Tiny nonzero expected: abs_tol still dominates the relative one.
  EXPECT_TRUE(cdrheo::io::compare_golden(one_entry(1e-15, 0.1, 1e-12), one_entry(5e-13, 0, 0)).empty());
}

TEST_F(Golden, MissingKeyIsMismatch) {
  GoldenFile ref = one_entry(1.0, 0.1, 0);
  ref.entries.push_back({"y", 2.0, 0.1, 0, "second"});
  GoldenFile cand = one_entry(1.0, 0, 0);
  cand.entries.push_back({"extra", 3.0, 0, 0, "ignored"});
  const auto m = cdrheo::io::compare_golden(ref, cand);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].key, "y");
  EXPECT_EQ(m[0].what, "missing");
  EXPECT_NE(cdrheo::io::format_mismatches(m).find("missing"), std::string::npos);
}

TEST_F(Golden, NonFiniteActualIsMismatch) {
  const GoldenFile ref = one_entry(1.0, 1e9, 1e9);  // huge tolerance must not hide it
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    const auto m = cdrheo::io::compare_golden(ref, one_entry(bad, 0, 0));
    ASSERT_EQ(m.size(), 1u);
    EXPECT_EQ(m[0].what, "not finite");
  }
}

TEST_F(Golden, MalformedLinesThrowWithLineNumber) {
  const std::string ok = "# columns: key value rel_tol abs_tol justification...\n\na 1.5 0.1 0 fine\n";
  EXPECT_EQ(read_error(ok), "");
  const std::pair<std::string, std::string> cases[] = {
      {"b 2.0 0.1 0\n", "justification"},
      {"b 2.0 0.1 0   \n", "justification"},
      {"b 2.0.1 0.1 0 why\n", "value"},
      {"b abc 0.1 0 why\n", "value"},
      {"b 2.0 -0.1 0 why\n", "rel_tol"},
      {"b 2.0 0.1 -1e-9 why\n", "abs_tol"},
      {"a 2.0 0.1 0 duplicate\n", "duplicate"},
      {"b nan 0.1 0 why\n", "not finite"},
      {"b/c 2.0 0.1 0 why\n", "key"},
      {"b\n", "expected"},
  };
  for (const auto& [line, word] : cases) {
    const std::string msg = read_error(ok + line);  // the bad line is line 5
    EXPECT_NE(msg.find("line 5"), std::string::npos) << line << " -> " << msg;
    EXPECT_NE(msg.find(word), std::string::npos) << line << " -> " << msg;
    EXPECT_NE(msg.find("bad.golden"), std::string::npos) << msg;
  }
}

TEST_F(Golden, MissingFileAndMissingNameThrow) {
  try {
    cdrheo::io::read_golden("/nonexistent/dir/x.golden");
    FAIL() << "no throw";
  } catch (const cdrheo::Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/x.golden"), std::string::npos);
  }
  EXPECT_THROW(cdrheo::io::read_golden(write_text("noname.golden", "a 1 0 0 why\n")), cdrheo::Error);
}

TEST_F(Golden, WriteRefusesWhatReadWouldReject) {
  const std::string path = scratch("w.golden");
  EXPECT_THROW(cdrheo::io::write_golden(path, one_entry(std::nan(""), 0, 0)), cdrheo::Error);
  EXPECT_THROW(cdrheo::io::write_golden(path, one_entry(1.0, -1, 0)), cdrheo::Error);
  GoldenFile f = one_entry(1.0, 0, 0);
  f.entries[0].justification = " ";
  EXPECT_THROW(cdrheo::io::write_golden(path, f), cdrheo::Error);
  EXPECT_FALSE(fs::exists(path));
}
