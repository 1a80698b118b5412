// Runs two independent pieces of work at once: the first on the calling thread, the second on
// a worker thread kept for this (so each call costs a wake-up, not a thread start). Two users:
// the twin critics of an SAC update (plain SAC, SAC-Lagrangian and follower runs), whose passes
// touch disjoint networks, and an SE-MDP training step, whose plan-and-follow env work runs
// beside the SAC update of the minibatch drawn before the step.
// Sequential mode runs both on the caller, first then second: the same results, one core.
#pragma once
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <type_traits>
#include <utility>

namespace semdp {

// A non-owning reference to a callable `void()`; valid while the callable lives (here: for one
// Run call). Cheaper than std::function, which may allocate for a lambda with many captures.
class WorkRef {
 public:
  template <typename F, typename = std::enable_if_t<!std::is_same_v<std::decay_t<F>, WorkRef>>>
  WorkRef(F&& f)  // NOLINT(google-explicit-constructor): made from a lambda at the call
      : object_(const_cast<void*>(static_cast<const void*>(&f))),
        call_([](void* o) { (*static_cast<std::remove_reference_t<F>*>(o))(); }) {}
  void operator()() const { call_(object_); }

 private:
  void* object_;
  void (*call_)(void*);
};

class PairRunner {
 public:
  explicit PairRunner(bool parallel);
  ~PairRunner();
  PairRunner(const PairRunner&) = delete;
  PairRunner& operator=(const PairRunner&) = delete;

  // Returns when both have finished; an exception from either is rethrown here (the first's
  // when both throw). The two must not touch the same data.
  void Run(WorkRef first, WorkRef second);
  // So a PairRunner is itself a `both(f, g)` functor (see CriticLossAndGrad in learn/sac.h).
  void operator()(WorkRef first, WorkRef second) { Run(first, second); }
  bool parallel() const { return worker_.joinable(); }

 private:
  void Serve();

  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  const WorkRef* task_ = nullptr;  // set while the worker has work
  bool quit_ = false;
  std::exception_ptr task_error_;
  std::thread worker_;
};

}  // namespace semdp
