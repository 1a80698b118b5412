// A baseline's actor on raw actions (RawActionRunner) as an EpisodeDriver, with its timeline:
// no planner, so loop() is null.
#pragma once
#include <string>

#include "engine/learn/raw_action_runner.h"
#include "engine/learn/raw_action_timeline.h"
#include "engine/loop/episode_driver.h"

namespace semdp::learn {

class RawActionDriver : public RunnerDriver<RawActionRunner, RawActionTimeline> {
 public:
  // The actor of the baseline checkpoint at `path` (its header already read) on `env`, which
  // outlives the driver. Throws semdp::Error as RawActionRunner does.
  RawActionDriver(Env* env, const std::string& path, const Json& header)
      : RunnerDriver(env, path, header) {}
  // The same, reading the header.
  RawActionDriver(Env* env, const std::string& path) : RunnerDriver(env, path) {}

  void Step() override {
    runner_.Step();
    history_.AppendStep(runner_.episode_reward(), runner_.episode_cost());
  }
  std::string method() const override { return runner_.method(); }
  std::string label() const override { return runner_.name(); }
  Json FrameRecord(int frame) const override { return RawActionFrameRecord(frame, runner_); }
  const StepResult& last_result() const override { return runner_.last_step(); }
};

}  // namespace semdp::learn
