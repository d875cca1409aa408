#pragma once
// The NLGS acceleration options shared by the shear and incline drivers.
#include "cli/cli.hpp"

namespace cdrheo::app {

// Registers --anderson (mixing depth of the NLGS impulses, 0 = off) and
// --anderson-period (sweeps between mixes), bound to the scene's fields.
void add_anderson_options(Cli& cli, int& depth, int& period);

}  // namespace cdrheo::app
