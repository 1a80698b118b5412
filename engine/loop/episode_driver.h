// What drives an episode that the viewer and the headless renderer show, one env step at a
// time: the SE-MDP loop (LoopDriver) or a baseline's actor on raw actions
// (learn::RawActionDriver). Callers reset, step, scrub, plot and log it without asking which;
// only the parts that exist for a planner (plans, subgoal drags, the solver comparison) go
// through loop(), which a baseline does not have.
#pragma once
#include <cstdint>
#include <deque>
#include <string>

#include "engine/core/json.h"
#include "engine/env/env.h"
#include "engine/loop/episode_history.h"
#include "engine/loop/episode_timeline.h"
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
  virtual const std::deque<Vec2>& path() const = 0;  // the robot's last positions
  const EpisodeHistory& history() const { return history_; }
  // The sidecar line of this frame (LoopFrameRecord or learn::RawActionFrameRecord).
  virtual Json FrameRecord(int frame) const = 0;

  // The loop, for what only a planner has; null for a baseline.
  virtual SemdpRunner* loop() { return nullptr; }
  virtual const SemdpRunner* loop() const { return nullptr; }

 protected:
  EpisodeHistory history_;
};

}  // namespace semdp
