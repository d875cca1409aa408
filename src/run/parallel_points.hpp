#pragma once
// Runs independent points on a few threads (the sweeps' parallel map). Each
// point writes only its own result slot, so the outcome does not depend on
// the thread count or on which thread ran which point.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace cdrheo::app {

// Calls work(k) for every k in [0, n) on min(threads, n) threads (at least
// one, the caller's). A cdrheo::Error thrown by a point is that point's
// failure: its message goes to the returned vector (empty for points that
// ran) and the others go on. Any other exception stops handing out points
// and is rethrown after the threads joined. on_done(k, failure) is called
// under a lock after each point (progress lines).
std::vector<std::string> parallel_points(std::size_t n, unsigned threads,
                                         const std::function<void(std::size_t)>& work,
                                         const std::function<void(std::size_t, const std::string&)>& on_done);

}  // namespace cdrheo::app
