#pragma once
// Golden files: reviewed reference values for one figure, one key per line
// (LAMMPS style). See tests/golden/README.md for the workflow.
//
//   # cdrheo golden file: fig04_scaledledata
//   # code_version: ...   generated: YYYY-MM-DD   by: make golden
//   # inputs: preset=quick N=400 seed=1
//   # columns: key value rel_tol abs_tol justification...
//   p_over_gd2_mean  12.345678901234567  0.05  0  steady mean, tol = 4 x SE
#include <string>
#include <vector>

namespace cdrheo::io {

struct GoldenEntry {
  std::string key;            // [A-Za-z0-9_.:+-]+
  double value;               // written with %.17g: round-trips bit-exactly
  double rel_tol;             // written with %.3g
  double abs_tol;             // written with %.3g
  std::string justification;  // why this tolerance; required, one line
};

struct GoldenFile {
  std::string name;                 // from "# cdrheo golden file: NAME"
  std::vector<std::string> header;  // other comment lines, without the leading "# "
  std::vector<GoldenEntry> entries;
};

// Throws cdrheo::Error naming the file (and line) if it is missing or malformed:
// bad key or number, NaN/inf value, negative tolerance, duplicate key, missing
// justification, or no "# cdrheo golden file: NAME" line.
GoldenFile read_golden(const std::string& path);

// Writes via a temporary file and rename, so readers never see half a file.
// Refuses (cdrheo::Error) entries read_golden would reject. A "columns:" header
// line is added if the header has none.
void write_golden(const std::string& path, const GoldenFile& file);

// Fresh provenance header: code version, today's date (UTC), who generated it,
// the inputs, and the columns line.
std::vector<std::string> golden_header(const std::string& inputs,
                                       const std::string& by = "make golden");

struct Mismatch {
  std::string key;
  double expected, actual;
  double rel_err;  // |actual - expected| / |expected|; absolute when expected == 0
  double allowed;  // max(rel_tol*|expected|, abs_tol) in the same units as rel_err
  std::string what;  // "out of tolerance", "not finite", "missing"
};

// Every reference key must be in the candidate and satisfy
// |actual - expected| <= max(rel_tol*|expected|, abs_tol), with the reference's
// tolerances. Extra candidate keys are ignored. Empty result = pass.
std::vector<Mismatch> compare_golden(const GoldenFile& reference, const GoldenFile& candidate);

// One line per mismatch: key, expected, actual, relative error, allowed.
std::string format_mismatches(const std::vector<Mismatch>& mismatches);

}  // namespace cdrheo::io
