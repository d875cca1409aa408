#include "cli/output_dir.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

#include "base/error.hpp"

namespace cdrheo::app {

std::filesystem::path prepare_output_dir(const std::string& out, const std::string& default_name) {
  namespace fs = std::filesystem;
  const fs::path dir = out.empty() ? fs::path("out") / default_name : fs::path(out);
  auto fail = [&](const std::string& reason) {
    throw Error("output directory '" + dir.string() + "' is not writable: " + reason);
  };

  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) fail(ec.message());
  if (!fs::is_directory(dir, ec)) fail("not a directory");

  // Permissions bits do not tell the whole story (read-only mounts, ACLs,
  // root), so actually create a file. The pid keeps concurrent runs apart.
  const fs::path probe = dir / (".cdrheo-write-probe-" + std::to_string(::getpid()));
  std::FILE* f = std::fopen(probe.c_str(), "w");
  if (!f) fail(std::strerror(errno));
  std::fclose(f);
  fs::remove(probe, ec);
  return dir;
}

}  // namespace cdrheo::app
