// Runs two independent pieces of work at once: the first on the calling thread, the second on
// a worker thread kept for this (so each call costs a wake-up, not a thread start). Made for
// the twin critics of an SAC update, whose forward and backward passes touch disjoint data.
// Sequential mode runs both on the caller, first then second: the same results, one core.
#pragma once
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace semdp {

class PairRunner {
 public:
  explicit PairRunner(bool parallel);
  ~PairRunner();
  PairRunner(const PairRunner&) = delete;
  PairRunner& operator=(const PairRunner&) = delete;

  // Returns when both have finished; an exception from either is rethrown here (the first's
  // when both throw). The two must not touch the same data.
  void Run(const std::function<void()>& first, const std::function<void()>& second);
  bool parallel() const { return worker_.joinable(); }

 private:
  void Serve();

  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  const std::function<void()>* task_ = nullptr;  // set while the worker has work
  bool quit_ = false;
  std::exception_ptr task_error_;
  std::thread worker_;
};

}  // namespace semdp
