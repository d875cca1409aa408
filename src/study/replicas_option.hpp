#pragma once
// The one --replicas option of every driver that runs sweeps.
#include "cli/cli.hpp"

namespace cdrheo::app {

// Registers --replicas (independent runs of every sweep point; the study's
// `replicas` is the default) bound to `replicas`.
void add_replicas_option(Cli& cli, int& replicas);

}  // namespace cdrheo::app
