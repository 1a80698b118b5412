// The SE-MDP loop as an EpisodeDriver: a SemdpRunner on a subgoal policy, with its timeline.
#pragma once
#include <memory>

#include "engine/loop/episode_driver.h"
#include "engine/loop/episode_timeline.h"
#include "engine/loop/semdp_runner.h"

namespace semdp {

class LoopDriver : public EpisodeDriver {
 public:
  // The loop on `env` with `policy` (not owned; both outlive the driver). Throws semdp::Error
  // as SemdpRunner does (a bad follower).
  LoopDriver(Env* env, SubgoalPolicy* policy, const LoopSettings& settings);
  // The same, owning the policy.
  LoopDriver(Env* env, std::unique_ptr<SubgoalPolicy> policy, const LoopSettings& settings);

  void Reset(uint64_t seed) override;
  void Step() override;
  void Record() override;
  void RestoreRecorded(int step) override;
  int recorded_steps() const override { return timeline_.size(); }
  const TimelineMarks& marks() const override { return timeline_.marks(); }
  bool GoOnFrom(EpisodeDriver* before) override;

  const Env& env() const override { return runner_.env(); }
  std::string method() const override { return "semdp"; }
  std::string label() const override { return policy_->name(); }
  double episode_reward() const override { return runner_.episode_reward(); }
  double episode_cost() const override { return runner_.episode_cost(); }
  const std::deque<Vec2>& path() const override { return runner_.path(); }
  Json FrameRecord(int frame) const override;

  SemdpRunner* loop() override { return &runner_; }
  const SemdpRunner* loop() const override { return &runner_; }
  const EpisodeTimeline& timeline() const { return timeline_; }

 private:
  std::unique_ptr<SubgoalPolicy> owned_;
  SubgoalPolicy* policy_;
  SemdpRunner runner_;  // after the policy it points at
  EpisodeTimeline timeline_;
};

}  // namespace semdp
