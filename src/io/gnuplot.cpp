#include "io/gnuplot.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

#include "base/error.hpp"

extern char** environ;

namespace cdrheo::io {
namespace {

namespace fs = std::filesystem;

// Gnuplot single-quoted string literal: no escapes, '' stands for one quote.
std::string gnuplot_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? "''" : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string find_gnuplot() {
  const char* env = std::getenv("PATH");
  const std::string path = env ? env : "";
  for (std::size_t start = 0; !path.empty() && start <= path.size();) {
    std::size_t end = path.find(':', start);
    if (end == std::string::npos) end = path.size();
    std::string dir = path.substr(start, end - start);
    if (dir.empty()) dir = ".";  // POSIX: an empty PATH entry means the current directory
    const fs::path candidate = fs::path(dir) / "gnuplot";
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate.string();
    start = end + 1;
  }
  throw Error("gnuplot not found in PATH: install gnuplot-nox (make deps) or pass --no-plot");
}

void run_gnuplot(const std::string& script, const std::string& data_dir,
                 const std::string& out_stem) {
  std::error_code ec;
  if (!fs::is_regular_file(script, ec)) throw Error("gnuplot script '" + script + "' not found");
  const std::string exe = find_gnuplot();

  std::vector<std::string> args = {
      exe, "-e", "datadir=" + gnuplot_quote(data_dir) + "; outstem=" + gnuplot_quote(out_stem),
      script.front() == '-' ? "./" + script : script};  // never mistaken for an option
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  // posix_spawn rather than std::system: no shell, so no quoting pitfalls.
  pid_t pid = 0;
  const int rc = ::posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ);
  if (rc != 0) throw Error("cannot start gnuplot '" + exe + "': " + std::strerror(rc));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR)
      throw Error(std::string("waiting for gnuplot failed: ") + std::strerror(errno));
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  const std::string why = WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status))
                                            : "signal " + std::to_string(WTERMSIG(status));
  throw Error("gnuplot failed on " + script + " (" + why + ")");
}

}  // namespace cdrheo::io
