#include "core/worker_pool.hpp"

namespace cdrheo {

WorkerPool::WorkerPool(unsigned threads) : n_(threads < 1 ? 1 : threads) {
  for (unsigned t = 1; t < n_; ++t) threads_.emplace_back(&WorkerPool::worker, this, t);
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(m_);
    stop_ = true;
  }
  cv_.notify_all();
  for (auto& t : threads_) t.join();
}

void WorkerPool::worker(unsigned tid) {
  long seen = 0;
  for (;;) {
    const std::function<void(unsigned)>* job;
    {
      std::unique_lock<std::mutex> lock(m_);
      cv_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      job = job_;
    }
    (*job)(tid);
    std::lock_guard<std::mutex> lock(m_);
    if (--running_ == 0) done_cv_.notify_one();
  }
}

void WorkerPool::run(const std::function<void(unsigned)>& job) {
  if (n_ == 1) {
    job(0);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(m_);
    job_ = &job;
    running_ = n_ - 1;
    ++generation_;
  }
  cv_.notify_all();
  job(0);
  std::unique_lock<std::mutex> lock(m_);
  done_cv_.wait(lock, [&] { return running_ == 0; });
}

void WorkerPool::wait_until(const std::atomic<int>& v, int at_least) {
  for (int spins = 0; v.load(std::memory_order_acquire) < at_least; ++spins)
    if (spins > 2000) std::this_thread::yield();  // oversubscribed machine: give the core away
}

void WorkerPool::barrier() {
  if (n_ == 1) return;
  const unsigned s = sense_.load(std::memory_order_relaxed);
  if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == n_) {
    arrived_.store(0, std::memory_order_relaxed);
    sense_.store(s + 1, std::memory_order_release);
  } else {
    for (int spins = 0; sense_.load(std::memory_order_acquire) == s; ++spins)
      if (spins > 2000) std::this_thread::yield();  // oversubscribed machine: give the core away
  }
}

}  // namespace cdrheo
