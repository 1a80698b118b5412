// What drives an episode that the viewer and the headless renderer show, one env step at a
// time: the SE-MDP loop (LoopDriver) or a baseline's actor on raw actions
// (learn::RawActionDriver). Callers reset, step, scrub, plot and log it without asking which;
// only the parts that exist for a planner (plans, subgoal drags, the solver comparison) go
// through loop(), which a baseline does not have.
#pragma once
#include <cstdint>
#include <string>
#include <utility>

#include "engine/core/json.h"
#include "engine/env/env.h"
#include "engine/loop/episode_history.h"
#include "engine/loop/episode_timeline.h"
#include "engine/loop/robot_trail.h"
#include "engine/loop/semdp_runner.h"

namespace semdp {

class EpisodeDriver {
 public:
  virtual ~EpisodeDriver() = default;

  // A new episode from `seed` (env and actor); the history and the timeline start empty.
  virtual void Reset(uint64_t seed) = 0;
  // One env step, added to the history; precondition: !env().done().
  virtual void Step() = 0;

  // ---- the timeline (the viewer's scrubbing; a recorder does not keep one) ----
  // Keeps the current state as the snapshot of its env step (replacing what came after it).
  virtual void Record() = 0;
  // Puts the episode back at recorded step `step` (0 <= step < recorded_steps()) and cuts the
  // history's per-step series there.
  virtual void RestoreRecorded(int step) = 0;
  virtual int recorded_steps() const = 0;
  virtual const TimelineMarks& marks() const = 0;
  // Takes over `before`'s episode so far when it is a driver of the same kind on the same env
  // (its history, its timeline and its state), so that this driver goes on from the current
  // step; false, changing nothing, when their states differ (the loop and a baseline).
  virtual bool GoOnFrom(EpisodeDriver* before) = 0;

  // ---- reading ----
  virtual const Env& env() const = 0;
  virtual std::string method() const = 0;  // "semdp", or the baseline's "sac", "sac-lagrangian"
  virtual std::string label() const = 0;   // what picks the actions, for the heads-up text
  virtual double episode_reward() const = 0;
  virtual double episode_cost() const = 0;
  virtual const RobotTrail& path() const = 0;  // the robot's last positions
  // The env's result of the last step (a default one before the first): whether and why the
  // episode ended (EpisodeEndOf).
  virtual const StepResult& last_result() const = 0;
  const EpisodeHistory& history() const { return history_; }
  // The sidecar line of this frame (LoopFrameRecord or learn::RawActionFrameRecord).
  virtual Json FrameRecord(int frame) const = 0;

  // The loop, for what only a planner has; null for a baseline.
  virtual SemdpRunner* loop() { return nullptr; }
  virtual const SemdpRunner* loop() const { return nullptr; }

 protected:
  EpisodeHistory history_;
};

// What both drivers share: a runner with Reset, Snapshot and Restore on an env, and a timeline
// of its snapshots (StepTimeline's Record(runner)). A driver of this kind goes on only from
// another of the same Runner and Timeline. Derived classes add Step and what they are called.
template <typename Runner, typename Timeline>
class RunnerDriver : public EpisodeDriver {
 public:
  template <typename... Args>
  explicit RunnerDriver(Args&&... runner_args) : runner_(std::forward<Args>(runner_args)...) {}

  void Reset(uint64_t seed) override {
    runner_.Reset(seed);
    history_.Clear();
    timeline_.Clear();
  }
  void Record() override { timeline_.Record(runner_); }
  void RestoreRecorded(int step) override {
    runner_.Restore(timeline_.at(step));
    history_.TruncateSteps(static_cast<size_t>(step));
  }
  int recorded_steps() const override { return timeline_.size(); }
  const TimelineMarks& marks() const override { return timeline_.marks(); }
  bool GoOnFrom(EpisodeDriver* before) override {
    auto* other = dynamic_cast<RunnerDriver*>(before);
    if (other == nullptr || &other->env() != &env()) return false;
    // The runner's own state (the plan, the trail, the episode's sums), then the records.
    runner_.Restore(other->runner_.Snapshot());
    history_ = std::move(other->history_);
    timeline_ = std::move(other->timeline_);
    return true;
  }

  const Env& env() const override { return runner_.env(); }
  double episode_reward() const override { return runner_.episode_reward(); }
  double episode_cost() const override { return runner_.episode_cost(); }
  const RobotTrail& path() const override { return runner_.path(); }
  const Runner& runner() const { return runner_; }

 protected:
  Runner runner_;
  Timeline timeline_;
};

}  // namespace semdp
