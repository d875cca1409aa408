#include "study/solver_options.hpp"

#include <string>

#include "contact/nlgs.hpp"

namespace cdrheo::app {

void add_anderson_options(Cli& cli, int& depth, int& period) {
  cli.add_count("--anderson", depth, 0,
                "Anderson mixing depth of the NLGS impulses, 0 = off, at most " + std::to_string(kMaxAndersonDepth) +
                    " (docs/benchmarks.md: when it pays)");
  cli.app().get_option("--anderson")->check(CLI::Range(0, kMaxAndersonDepth));
  cli.add_count("--anderson-period", period, 1, "NLGS sweeps between Anderson mixes");
}

}  // namespace cdrheo::app
