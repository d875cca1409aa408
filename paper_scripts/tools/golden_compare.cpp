// golden_compare REFERENCE CANDIDATE      exit 0 all within tolerance, 1 mismatch
// golden_compare --promote CANDIDATE REFERENCE   (what `make golden` calls)
// Exit 2 on bad usage or unreadable files.
#include <cstdio>
#include <exception>
#include <string>

#include "base/error.hpp"
#include "io/golden.hpp"

namespace {

using cdrheo::io::GoldenFile;

int compare(const std::string& reference_path, const std::string& candidate_path) {
  const GoldenFile ref = cdrheo::io::read_golden(reference_path);
  const GoldenFile cand = cdrheo::io::read_golden(candidate_path);
  if (cand.name != ref.name)
    std::printf("golden %s: note: candidate is named '%s'\n", ref.name.c_str(), cand.name.c_str());
  const auto mismatches = cdrheo::io::compare_golden(ref, cand);
  if (mismatches.empty()) {
    std::printf("golden %s: %zu keys, all within tolerance\n", ref.name.c_str(), ref.entries.size());
    return 0;
  }
  std::printf("golden %s: %zu of %zu keys FAILED (reference %s, candidate %s)\n%s", ref.name.c_str(),
              mismatches.size(), ref.entries.size(), reference_path.c_str(), candidate_path.c_str(),
              cdrheo::io::format_mismatches(mismatches).c_str());
  return 1;
}

// Regeneration is deliberate: the candidate's values and tolerances become the
// reference, with a fresh provenance header (its inputs line kept).
int promote(const std::string& candidate_path, const std::string& reference_path) {
  GoldenFile file = cdrheo::io::read_golden(candidate_path);
  std::string inputs = "unknown";
  for (const auto& h : file.header) {
    if (h.rfind("inputs:", 0) != 0) continue;
    const auto start = h.find_first_not_of(' ', 7);
    inputs = start == std::string::npos ? "" : h.substr(start);
  }
  file.header = cdrheo::io::golden_header(inputs);
  cdrheo::io::write_golden(reference_path, file);
  std::printf("golden %s: promoted %zu keys to %s\n", file.name.c_str(), file.entries.size(),
              reference_path.c_str());
  return 0;
}

}  // namespace

constexpr const char* kUsage =
    "Usage: golden_compare REFERENCE CANDIDATE\n"
    "       golden_compare --promote CANDIDATE REFERENCE\n"
    "Compares a golden candidate with the reviewed reference (exit 0 all keys within the\n"
    "reference's tolerances, 1 a mismatch, 2 bad usage or unreadable files), or makes the\n"
    "candidate the reference with a fresh header (what `make golden` calls).\n"
    "Options:\n"
    "  -h,--help                   Print this help message and exit\n"
    "  --promote CANDIDATE REFERENCE   write CANDIDATE's keys to REFERENCE [off]\n";

int main(int argc, char** argv) {
  try {
    const std::string first = argc > 1 ? argv[1] : "";
    if (argc == 2 && (first == "--help" || first == "-h")) {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (argc == 4 && first == "--promote") return promote(argv[2], argv[3]);
    if (argc == 3 && first.rfind("--", 0) != 0) return compare(argv[1], argv[2]);
    throw cdrheo::Error("usage: golden_compare REFERENCE CANDIDATE | golden_compare --promote CANDIDATE REFERENCE");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "golden_compare: error: %s\n", e.what());
    return 2;
  }
}
