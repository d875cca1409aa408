#include "study/replicas_option.hpp"

namespace cdrheo::app {

void add_replicas_option(Cli& cli, int& replicas) {
  cli.add_count("--replicas", replicas, 1,
                "independent runs of every sweep point (seeds --seed, --seed + 1, ...), combined into its value and error");
}

}  // namespace cdrheo::app
