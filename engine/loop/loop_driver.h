// The SE-MDP loop as an EpisodeDriver: a SemdpRunner on a subgoal policy, with its timeline.
#pragma once
#include <memory>

#include "engine/loop/episode_driver.h"
#include "engine/loop/episode_timeline.h"
#include "engine/loop/semdp_runner.h"

namespace semdp {

// The policy a LoopDriver owns, if any: a base, so that it is built before the runner that
// points at it and destroyed after it.
struct OwnedSubgoalPolicy {
  std::unique_ptr<SubgoalPolicy> owned_policy;
};

class LoopDriver : private OwnedSubgoalPolicy, public RunnerDriver<SemdpRunner, EpisodeTimeline> {
 public:
  // The loop on `env` with `policy` (not owned; both outlive the driver). Throws semdp::Error
  // as SemdpRunner does (a bad follower).
  LoopDriver(Env* env, SubgoalPolicy* policy, const LoopSettings& settings);
  // The same, owning the policy.
  LoopDriver(Env* env, std::unique_ptr<SubgoalPolicy> policy, const LoopSettings& settings);

  void Step() override;
  std::string method() const override { return "semdp"; }
  std::string label() const override { return policy_->name(); }
  Json FrameRecord(int frame) const override;
  const StepResult& last_result() const override { return runner_.last_step().env; }
  SemdpRunner* loop() override { return &runner_; }
  const SemdpRunner* loop() const override { return &runner_; }

 private:
  SubgoalPolicy* policy_;
};

}  // namespace semdp
