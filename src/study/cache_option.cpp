#include "study/cache_option.hpp"

namespace cdrheo::app {

void add_cache_option(Cli& cli, std::string& dir) {
  cli.add_string("--cache", dir, "folder of cached state points (shared by all figure drivers and cache_points)");
}

}  // namespace cdrheo::app
