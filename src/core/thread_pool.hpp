// A persistent pool of worker threads running parallel loops. The calling thread takes part;
// with one thread everything runs in the caller. Tasks are taken from an atomic counter, so
// which thread runs a task never changes what the task writes.
// A frame is a few parallel loops back to back with short serial parts between them: a worker
// that finished spins for a while (kSpin) before it sleeps, and so does the caller waiting for
// the workers, because waking a sleeping thread costs tens of microseconds (more under a
// hypervisor), a large part of a frame of a few milliseconds.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace shade::detail {

class ThreadPool {
public:
  explicit ThreadPool(int threads);  // total threads including the caller; >= 1
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;
  ~ThreadPool();

  int size() const { return static_cast<int>(workers_.size()) + 1; }
  // Runs task(i, worker) for i in [0, count); worker in [0, size()). Returns when all are done.
  void parallel_for(int count, const std::function<void(int task, int worker)>& task);

private:
  void worker_main(int worker);
  void run_tasks(int worker);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  const std::function<void(int, int)>* task_ = nullptr;
  int count_ = 0;
  std::atomic<int> next_{0};
  std::atomic<int> busy_{0};
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<bool> stop_{false};
};

}  // namespace shade::detail
