#include "engine/core/pair_runner.h"

namespace semdp {

namespace {

std::exception_ptr Attempt(const WorkRef& work) {
  try {
    work();
  } catch (...) {
    return std::current_exception();
  }
  return nullptr;
}

}  // namespace

PairRunner::PairRunner(bool parallel) {
  if (parallel) worker_ = std::thread([this] { Serve(); });
}

PairRunner::~PairRunner() {
  if (!worker_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_one();
  worker_.join();
}

void PairRunner::Serve() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return quit_ || task_ != nullptr; });
    if (task_ == nullptr) return;  // quit with nothing left to do
    const WorkRef* task = task_;
    lock.unlock();
    const std::exception_ptr error = Attempt(*task);
    lock.lock();
    task_error_ = error;
    task_ = nullptr;
    finished_.notify_one();
  }
}

void PairRunner::Run(WorkRef first, WorkRef second) {
  std::exception_ptr first_error, second_error;
  if (!worker_.joinable()) {
    first_error = Attempt(first);
    second_error = Attempt(second);  // runs even when the first threw, as in parallel
  } else {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      task_ = &second;
    }
    wake_.notify_one();
    first_error = Attempt(first);
    std::unique_lock<std::mutex> lock(mutex_);
    finished_.wait(lock, [this] { return task_ == nullptr; });
    second_error = task_error_;
    task_error_ = nullptr;
  }
  if (first_error) std::rethrow_exception(first_error);
  if (second_error) std::rethrow_exception(second_error);
}

}  // namespace semdp
