// A baseline's actor on raw actions (RawActionRunner) as an EpisodeDriver, with its timeline:
// no planner, so loop() is null.
#pragma once
#include <string>

#include "engine/learn/raw_action_runner.h"
#include "engine/learn/raw_action_timeline.h"
#include "engine/loop/episode_driver.h"

namespace semdp::learn {

class RawActionDriver : public EpisodeDriver {
 public:
  // The actor of the baseline checkpoint at `path` (its header already read) on `env`, which
  // outlives the driver. Throws semdp::Error as RawActionRunner does.
  RawActionDriver(Env* env, const std::string& path, const Json& header);
  // The same, reading the header.
  RawActionDriver(Env* env, const std::string& path);

  void Reset(uint64_t seed) override;
  void Step() override;
  void Record() override { timeline_.Record(runner_); }
  void RestoreRecorded(int step) override;
  int recorded_steps() const override { return timeline_.size(); }
  const TimelineMarks& marks() const override { return timeline_.marks(); }
  bool GoOnFrom(EpisodeDriver* before) override;

  const Env& env() const override { return runner_.env(); }
  std::string method() const override { return runner_.method(); }
  std::string label() const override { return runner_.name(); }
  double episode_reward() const override { return runner_.episode_reward(); }
  double episode_cost() const override { return runner_.episode_cost(); }
  const std::deque<Vec2>& path() const override { return runner_.path(); }
  Json FrameRecord(int frame) const override { return RawActionFrameRecord(frame, runner_); }

  const RawActionRunner& runner() const { return runner_; }

 private:
  RawActionRunner runner_;
  RawActionTimeline timeline_;
};

}  // namespace semdp::learn
