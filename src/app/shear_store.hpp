#pragma once
// A shear state point on disk: one HDF5 file per point holding its inputs
// (as a canonical key), the series, steady values, diagnostics and a few
// configurations. A point whose key (inputs + code version) is unchanged is
// read back instead of recomputed.
#include <optional>
#include <string>

#include "app/shear_point.hpp"
#include "io/h5file.hpp"

namespace cdrheo::app {

// Pieces shared with checkpoints.
void write_grains(io::H5Writer& h5, const std::string& group, const Grains& g);
Grains read_grains(const io::H5Reader& h5, const std::string& group);
void write_series(io::H5Writer& h5, const std::string& group, const ShearSeries& s);
ShearSeries read_series(const io::H5Reader& h5, const std::string& group);
void write_snapshots(io::H5Writer& h5, const std::string& group, const std::vector<Snapshot>& snaps);
std::vector<Snapshot> read_snapshots(const io::H5Reader& h5, const std::string& group);

// Canonical text of every input that changes the result, plus the code version.
std::string point_key(const ShearPoint& pt);

// File name in `cache_dir` for a point: <16 hex digits of a hash of the key>.h5.
std::string point_file(const std::string& cache_dir, const ShearPoint& pt);

// Writes the point file atomically (key, point, snapshots).
void save_point(const std::string& path, const ShearPointResult& r);

// Reads a point file back; throws cdrheo::Error naming the file on failure.
ShearPointResult load_point(const std::string& path);

// The cached result if `path` exists and holds exactly this key; nullopt if
// absent, stale (other key) or unreadable (a warning is printed: it is redone).
std::optional<ShearPointResult> load_cached(const std::string& path, const ShearPoint& pt);

}  // namespace cdrheo::app
