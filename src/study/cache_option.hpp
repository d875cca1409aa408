#pragma once
// The one --cache option every driver and tool shares.
#include <string>

#include "cli/cli.hpp"

namespace cdrheo::app {

// Registers --cache (the folder of cached state points) bound to `dir`.
void add_cache_option(Cli& cli, std::string& dir);

}  // namespace cdrheo::app
