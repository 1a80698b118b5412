#include "engine/planner/plan_worker.h"

#include <exception>

namespace semdp {

PlanWorker::PlanWorker() : thread_([this] { Run(); }) {}

PlanWorker::~PlanWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
    cancelled_up_to_ = newest_.load();
  }
  wake_.notify_all();
  thread_.join();
}

long long PlanWorker::Submit(const PlanProblem& problem, const PlannerSettings& settings,
                             SolverKind solver) {
  std::lock_guard<std::mutex> lock(mutex_);
  const long long id = newest_.load() + 1;
  newest_ = id;  // the running plan sees it and stops
  waiting_ = Job{id, problem, settings, solver};
  finished_.reset();  // an older plan not yet taken is stale now
  wake_.notify_all();
  return id;
}

void PlanWorker::Cancel() {
  std::lock_guard<std::mutex> lock(mutex_);
  cancelled_up_to_ = newest_.load();
  waiting_.reset();
  finished_.reset();
}

std::optional<PlanJobResult> PlanWorker::TakeFinished() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<PlanJobResult> out;
  out.swap(finished_);
  return out;
}

bool PlanWorker::busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return waiting_.has_value() || running_id_ != 0;
}

void PlanWorker::Run() {
  for (;;) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return quit_ || waiting_.has_value(); });
      if (quit_) return;
      job = std::move(*waiting_);
      waiting_.reset();
      running_id_ = job.id;
    }
    const long long id = job.id;
    job.settings.should_stop = [this, id] {
      return newest_.load() != id || cancelled_up_to_.load() >= id;
    };
    std::unique_ptr<Planner>& planner = job.solver == SolverKind::kLm ? lm_ : ipopt_;
    PlanJobResult r;
    r.id = id;
    try {
      if (!planner) planner = MakePlanner(job.solver);
      r.result = planner->Plan(job.problem, job.settings);
    } catch (const std::exception& e) {
      r.error = e.what();
    }
    r.problem = std::move(job.problem);
    std::lock_guard<std::mutex> lock(mutex_);
    running_id_ = 0;
    // Delivered only if still the newest request and not cancelled.
    if (newest_.load() == id && cancelled_up_to_.load() < id) finished_ = std::move(r);
  }
}

}  // namespace semdp
