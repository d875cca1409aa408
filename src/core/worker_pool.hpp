#pragma once
// A few persistent threads that run one job together (fork-join) and a
// barrier for lockstep phases inside it. Used by the parallel NLGS, where a
// step needs a barrier per sweep and thread start-up per step would
// cost more than the work.
#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace cdrheo {

class WorkerPool {
 public:
  explicit WorkerPool(unsigned threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  unsigned size() const { return n_; }
  // Runs job(thread_index) on every thread (the caller is thread 0) and waits.
  void run(const std::function<void(unsigned)>& job);
  // All threads of the running job meet here.
  void barrier();
  // Waits until `v` (set by another thread of the job) reaches `at_least`;
  // spins, then gives the core away as the barrier does.
  static void wait_until(const std::atomic<int>& v, int at_least);

 private:
  void worker(unsigned tid);
  unsigned n_;
  std::vector<std::thread> threads_;
  std::mutex m_;
  std::condition_variable cv_;
  const std::function<void(unsigned)>* job_ = nullptr;
  long generation_ = 0;
  unsigned running_ = 0;
  std::condition_variable done_cv_;
  bool stop_ = false;
  // Sense-reversing spin barrier.
  std::atomic<unsigned> arrived_{0};
  std::atomic<unsigned> sense_{0};
};

}  // namespace cdrheo
