#pragma once
// Provenance written into every output: program, code version (git describe
// at build time), compiler and floating-point flags, the study (its name,
// file, full text and hash) with the options that override it, and the seed. No
// timestamps or wall times go into the HDF5 file, so identical inputs give
// identical bytes; run times are written to a separate timing.txt.
#include <string>
#include <vector>

#include "io/h5file.hpp"

namespace cdrheo::io {

struct Provenance {
  std::string program;
  std::string preset;      // the study's name ("quick", "paper", a user's)
  unsigned long long seed = 0;
  std::string study_file, study_text, study_hash;  // empty: not written
  std::string overrides;   // the command-line options that override the study
};

void write_provenance(H5Writer& h5, const Provenance& p);

// The same facts as "# key: value" lines for a table header.
std::vector<std::string> provenance_lines(const Provenance& p);

// Code version of this build.
std::string code_version();

// Hash of the sources that compute a state point, the compiler and flags
// (paper_scripts/version.cmake): the key of cached sweep points, unchanged
// by edits to analysis code, drivers, scripts or docs.
std::string simulation_version();

}  // namespace cdrheo::io
