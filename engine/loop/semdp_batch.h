// n SE-MDP environments stepped together: one high-level step each per Step(), the
// environments split over up to `threads` threads (the caller's included). For training a
// high-level policy from outside (Python) with the plans and follower steps in C++.
// Environment i's episodes use the seeds seed + i, seed + i + n, seed + i + 2n, ...; one that
// ends is reset at once with its next seed, its last observation kept. An environment depends
// only on its seeds and actions, so the results do not depend on the number of threads.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "engine/env/env.h"
#include "engine/loop/high_level_step.h"
#include "engine/loop/semdp_runner.h"

namespace semdp {

class SemdpBatch {
 public:
  // Throws semdp::Error (bad input) for n outside 1..1024 or threads outside 1..256.
  SemdpBatch(const EnvSpec& spec, const EnvOptions& options, int n, int threads, uint64_t seed,
             const LoopSettings& settings);
  ~SemdpBatch();
  SemdpBatch(const SemdpBatch&) = delete;
  SemdpBatch& operator=(const SemdpBatch&) = delete;

  // Every environment to its first seed (seed + i), the episode counts to zero.
  void Reset();
  // One high-level step of every environment; actions[i] is environment i's a' (clipped to
  // [-1, 1]). Precondition: actions.size() == size(). An error in any environment is rethrown
  // here after all have stepped (the first by index).
  void Step(const std::vector<HighAction>& actions);

  int size() const { return static_cast<int>(slots_.size()); }
  int threads() const { return threads_; }
  const Env& env(int i) const { return *slots_.at(i)->env; }
  const SemdpRunner& runner(int i) const { return *slots_.at(i)->runner; }
  // Of the last Step(): what environment i's high-level step did, the plan it followed (kept
  // when the episode ended and the runner was reset), and the observation the episode ended
  // with (meaningful when result(i).done).
  const HighLevelStep& result(int i) const { return slots_.at(i)->result; }
  const PlanResult& plan(int i) const { return slots_.at(i)->plan; }
  const std::vector<double>& final_observation(int i) const { return slots_.at(i)->final_obs; }
  // The seed of environment i's current episode.
  uint64_t episode_seed(int i) const;

 private:
  struct Slot {
    std::unique_ptr<Env> env;
    PendingActionPolicy policy{"batch"};
    std::unique_ptr<SemdpRunner> runner;
    HighLevelStep result;
    PlanResult plan;
    std::vector<double> final_obs;
    uint64_t episodes = 0;  // episodes ended since Reset()
  };
  void StepSlot(int i);

  std::vector<std::unique_ptr<Slot>> slots_;
  uint64_t seed_;
  int threads_;
};

}  // namespace semdp
