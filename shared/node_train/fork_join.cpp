#include "node_train/fork_join.hpp"

#include <stdexcept>

namespace ildvs::node_train {

ForkJoin::ForkJoin(int threads) : threads_(threads), errors_(static_cast<std::size_t>(std::max(threads, 1))) {
  if (threads < 1) throw std::invalid_argument("ForkJoin needs at least one thread");
  for (int i = 1; i < threads; ++i)
    workers_.emplace_back(&ForkJoin::worker, this, i);
}

ForkJoin::~ForkJoin() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (auto& t : workers_)
    t.join();
}

void ForkJoin::run(const std::function<void(int)>& job) {
  {
    std::lock_guard lock(mutex_);
    job_ = &job;
    pending_ = threads_ - 1;
    ++generation_;
    for (auto& e : errors_)
      e = nullptr;
  }
  start_.notify_all();
  try {
    job(0);
  } catch (...) {
    errors_[0] = std::current_exception();
  }
  std::unique_lock lock(mutex_);
  done_.wait(lock, [&] { return pending_ == 0; });
  job_ = nullptr;
  for (auto& e : errors_) {
    if (e) std::rethrow_exception(e);
  }
}

void ForkJoin::worker(int index) {
  unsigned long seen = 0;
  while (true) {
    const std::function<void(int)>* job;
    {
      std::unique_lock lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      job = job_;
    }
    try {
      (*job)(index);
    } catch (...) {
      errors_[static_cast<std::size_t>(index)] = std::current_exception();
    }
    {
      std::lock_guard lock(mutex_);
      --pending_;
    }
    done_.notify_one();
  }
}

}  // namespace ildvs::node_train
