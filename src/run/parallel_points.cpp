#include "run/parallel_points.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "base/error.hpp"

namespace cdrheo::app {

std::vector<std::string> parallel_points(std::size_t n, unsigned threads,
                                         const std::function<void(std::size_t)>& work,
                                         const std::function<void(std::size_t, const std::string&)>& on_done) {
  std::vector<std::string> failed(n);
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex report;
  const unsigned workers = std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(n)));
  auto loop = [&] {
    for (std::size_t k; (k = next++) < n;) {
      try {
        work(k);
        std::lock_guard<std::mutex> lock(report);
        if (on_done) on_done(k, "");
      } catch (const Error& e) {  // this point cannot run: the others go on
        std::lock_guard<std::mutex> lock(report);
        failed[k] = e.what();
        if (on_done) on_done(k, failed[k]);
      } catch (...) {
        std::lock_guard<std::mutex> lock(report);
        if (!failure) failure = std::current_exception();
        next = n;  // stop handing out work
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < workers; ++t) pool.emplace_back(loop);
  loop();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return failed;
}

}  // namespace cdrheo::app
