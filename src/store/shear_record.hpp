#pragma once
// A shear state point on disk: one HDF5 file per point holding its inputs
// (as a canonical key), the series, steady values, diagnostics and a few
// configurations. A point whose key (inputs + code version) is unchanged is
// read back instead of recomputed.
// Its fields (a figure's layout and the cache file) are described once, in
// store/shear_schema.hpp, which the writers and the reader below walk.
#include <optional>
#include <string>
#include <vector>

#include "io/h5file.hpp"
#include "run/point_keys.hpp"
#include "run/shear_point.hpp"

namespace cdrheo::app {

// The steady quantities of a shear point (ShearPointResult::steady), in the
// order the tables list them: the names its record stores and reads back.
// Under pressure control the packing fraction is measured too ("nu").
const std::vector<std::string>& shear_steady_names(bool pressure_control = false);

// Writes params, series (raw and invariant), steady values and diagnostics
// under `group` ("/" or e.g. "/gd_1e-2").
void write_shear_point(io::H5Writer& h5, const std::string& group, const ShearPointResult& r);

// File name in `cache_dir` for a point: <16 hex digits of a hash of the key>.h5.
std::string point_file(const std::string& cache_dir, const ShearPoint& pt);

// Writes the point file atomically (key, point, snapshots).
void save_point(const std::string& path, const ShearPointResult& r);

// Reads a point file back; throws cdrheo::Error naming the file on failure.
ShearPointResult load_point(const std::string& path);
// The same for the file of point pt, whose key it holds: with pt's
// start_from (a continued point's predecessor, named by the key, not stored).
ShearPointResult load_point(const std::string& path, const ShearPoint& pt);

// The cached result if `path` exists and holds exactly this key; nullopt if
// absent, stale (other key) or unreadable (a warning is printed: it is redone).
std::optional<ShearPointResult> load_cached(const std::string& path, const ShearPoint& pt);

}  // namespace cdrheo::app
