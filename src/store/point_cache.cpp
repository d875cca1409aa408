#include "store/point_cache.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include "base/error.hpp"
#include "io/h5file.hpp"

namespace cdrheo::app {

std::uint64_t key_hash(const std::string& key) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : key) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

std::string cache_file(const std::string& cache_dir, const std::string& key) {
  char name[32];
  std::snprintf(name, sizeof name, "%016llx.h5", static_cast<unsigned long long>(key_hash(key)));
  return (std::filesystem::path(cache_dir) / name).string();
}

std::mutex& h5_mutex() {
  static std::mutex m;
  return m;
}

bool cache_key_matches(const std::string& path, const std::string& key) {
  if (!std::filesystem::exists(path)) return false;
  try {
    io::H5Reader h5(path);
    return h5.has_attr("/", "cache_key") && h5.attr_string("/", "cache_key") == key;
  } catch (const Error& e) {
    std::fprintf(stderr, "warning: ignoring unreadable cache file: %s\n", e.what());
    return false;
  }
}

namespace {

// Exclusive advisory lock on one file for the lifetime of the object; the
// kernel drops it if the process dies, so a killed run leaves no stale lock.
class FileLock {
 public:
  FileLock(const std::string& path, bool quiet) {
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw Error("cannot open the lock file '" + path + "': " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
    if (!quiet) std::fprintf(stderr, "waiting for '%s': another process is computing this point\n", path.c_str());
    while (::flock(fd_, LOCK_EX) != 0)
      if (errno != EINTR) {
        ::close(fd_);
        throw Error("cannot lock '" + path + "': " + std::strerror(errno));
      }
  }
  ~FileLock() { ::close(fd_); }  // closing the descriptor releases the lock
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace

bool load_or_compute(const std::string& path, const std::string& key, const std::function<void()>& load,
                     const std::function<void()>& compute, const std::function<void()>& save, bool quiet) {
  {
    std::lock_guard<std::mutex> lock(h5_mutex());
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  }
  const FileLock point_lock(path + ".lock", quiet);
  {
    std::lock_guard<std::mutex> lock(h5_mutex());
    if (cache_key_matches(path, key)) {
      try {
        load();
        return true;
      } catch (const Error& e) {  // the key matched but the contents did not read: redo the point
        std::fprintf(stderr, "warning: ignoring unreadable cache file: %s\n", e.what());
      }
    }
  }
  compute();
  std::lock_guard<std::mutex> lock(h5_mutex());
  save();
  return false;
}

}  // namespace cdrheo::app
