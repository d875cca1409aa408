#pragma once
// An incline point on disk: the whole InclineResult (series, profiles, bulk
// means, diagnostics and the final configuration) in one HDF5 file of the
// point cache, keyed by every input and the simulation version. One run of
// a point serves every consumer: the angle sweeps (figures 9, 10, 14) read
// its summary, the single-run figures (2, 8) the full result, so the
// paper's 12 degree frictionless point is computed once for all five.
// Its fields (a figure's layout and the cache file) are described once, in
// store/incline_schema.hpp, which the writers and the reader below walk.
#include <string>
#include <utility>
#include <vector>

#include "io/h5file.hpp"

#include "run/incline_point.hpp"
#include "run/point_keys.hpp"

namespace cdrheo::app {

// The result under `group` ("/" or a figure's group): params, deposition,
// steady verdict, series, profiles and bulk means of a steady flow, diagnostics.
void write_incline_point(io::H5Writer& h5, const std::string& group, const InclineResult& r);
// The measure::Profiles columns write_incline_point stores under
// <group>/profiles, by dataset name, in the order it writes them (the point
// store reads them back by the same list).
const std::vector<std::pair<const char*, std::vector<double> measure::Profiles::*>>& profile_datasets();

// Writes write_incline_point's layout plus what a reload needs beyond it
// (/restore: snapshot, bulk slab indices, plateau tests), with the key in
// /cache_key. No timings: the same inputs give the same bytes.
void save_incline_result(const std::string& path, const InclineResult& r);

// Reads a file of save_incline_result back, bit-exact: every field but the
// timings (0), with r.point = pt (the caller's point, whose key the file
// holds) and r.from_cache set. Throws
// cdrheo::Error naming the file and the missing item on failure.
InclineResult load_incline_result(const std::string& path, const InclinePoint& pt);

// The point's result from `cache_dir` if cached under its key, else
// computed (progress on stderr unless quiet) and saved. *cached (if given)
// tells which. The file is locked while it is computed (store/point_cache.hpp).
InclineResult run_or_load_incline_result(const InclinePoint& pt, const std::string& cache_dir, bool quiet,
                                         bool* cached = nullptr, std::string* file = nullptr);

}  // namespace cdrheo::app
