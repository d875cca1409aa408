#pragma once
// The cache of independent state points, shared by the shear and incline
// sweeps: one HDF5 file per point in a cache folder, named by a hash of the
// point's canonical key (its inputs and the code version, stored in the file
// as the attribute /cache_key). A file whose key differs, or that cannot be
// read, is ignored and recomputed.
#include <functional>
#include <mutex>
#include <cstdint>
#include <string>

namespace cdrheo::app {

// Where every driver, cache_points and the sweeps look for cached points
// (relative to the working directory; run_figures.sh runs from the top).
inline constexpr const char* kDefaultCacheDir = "out/cache";

// How a list of cached points is run: from which cache folder, on how many
// threads (points in parallel), with or without progress lines.
struct SweepOptions {
  std::string cache_dir = kDefaultCacheDir;
  unsigned threads = 1;
  bool quiet = false;
  std::string label = "sweep";
};

// 64-bit FNV-1a of a key (the cache file names).
std::uint64_t key_hash(const std::string& key);

// <cache_dir>/<16 hex digits of key_hash(key)>.h5
std::string cache_file(const std::string& cache_dir, const std::string& key);

// The Debian HDF5 build is not thread-safe: every HDF5 file operation of a
// sweep (reading or writing a cache file) holds this lock.
std::mutex& h5_mutex();

// True if `path` exists, is readable and holds exactly `key` in /cache_key
// (caller holds h5_mutex). An unreadable file prints a warning.
bool cache_key_matches(const std::string& path, const std::string& key);

// Reads the point back with load() if its file holds `key` (under the
// lock); else runs compute() (without the lock; the cache folder is created
// first) and save() (under the lock). A file whose key matches but whose
// contents do not read is recomputed. Returns true if it was read back.
// The whole call holds an exclusive lock on <path>.lock (flock), so two
// processes that need the same point (two drivers run at once, cluster
// jobs) compute it once: the second waits, says so unless `quiet`, and
// then reads the first one's file.
bool load_or_compute(const std::string& path, const std::string& key, const std::function<void()>& load,
                     const std::function<void()>& compute, const std::function<void()>& save, bool quiet = true);

}  // namespace cdrheo::app
