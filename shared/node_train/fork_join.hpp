// A fixed set of threads that run one job together and wait for each other: job(i) runs on thread i (i = 0 on
// the caller), the same i every time, so work split by index is reproducible. Threads sleep on a condition
// variable between jobs (no spinning on a shared machine).
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace ildvs::node_train {

class ForkJoin {
 public:
  explicit ForkJoin(int threads);
  ~ForkJoin();
  ForkJoin(const ForkJoin&) = delete;
  ForkJoin& operator=(const ForkJoin&) = delete;

  int size() const { return threads_; }
  // Runs job(0 … size−1) in parallel and returns when all are done. An exception from a job is rethrown here
  // (the first one, by thread index).
  void run(const std::function<void(int)>& job);

 private:
  void worker(int index);

  int threads_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int)>* job_ = nullptr;
  std::vector<std::exception_ptr> errors_;
  unsigned long generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
};

}  // namespace ildvs::node_train
