// Plans on a thread of its own, so that a program with a user interface never waits on a
// solver. The newest request wins: submitting while a plan runs tells that plan to stop (it is
// dropped), and a request still waiting is replaced. The caller polls for the finished plan.
#pragma once
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "engine/planner/planner.h"

namespace semdp {

struct PlanJobResult {
  long long id = 0;  // Submit's return value
  PlanProblem problem;
  PlanResult result;
  std::string error;  // the planner threw (bad input): result is empty
};

class PlanWorker {
 public:
  PlanWorker();
  ~PlanWorker();  // stops the running plan and joins
  PlanWorker(const PlanWorker&) = delete;
  PlanWorker& operator=(const PlanWorker&) = delete;

  // Queues a plan; returns its id (increasing). An older running or waiting plan is dropped.
  // `settings.should_stop` is replaced by the worker's own (newer request or Cancel).
  long long Submit(const PlanProblem& problem, const PlannerSettings& settings, SolverKind solver);
  // Drops the running and the waiting plan; nothing is delivered for them.
  void Cancel();
  // The plan of the newest request, once finished (and only once); empty before, and for
  // dropped plans.
  std::optional<PlanJobResult> TakeFinished();
  bool busy() const;  // a plan is running or waiting
  long long newest_id() const { return newest_.load(); }

 private:
  struct Job {
    long long id;
    PlanProblem problem;
    PlannerSettings settings;
    SolverKind solver;
  };
  void Run();

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<Job> waiting_;
  std::optional<PlanJobResult> finished_;
  long long running_id_ = 0;  // 0: none
  std::atomic<long long> newest_{0}, cancelled_up_to_{0};
  bool quit_ = false;
  std::unique_ptr<Planner> lm_, ipopt_;  // made on the worker thread, kept between plans
  std::thread thread_;
};

}  // namespace semdp
