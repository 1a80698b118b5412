// A baseline's policy (`semdp train --method sac | sac-lagrangian`) acting on an environment's
// raw actions, one env step at a time: the episodes `eval` runs (the mean action from each
// reset), steppable so that a recorder can draw each step. No planner, no follower.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/json.h"
#include "engine/env/env.h"
#include "engine/learn/sac.h"
#include "engine/loop/robot_trail.h"
#include "engine/planner/plan_problem.h"  // Vec2

namespace semdp::learn {

// Everything needed to put a runner back exactly at an earlier step (the viewer's scrubbing).
struct RawActionSnapshot {
  EnvState env;
  StepResult last;
  std::vector<double> action;
  RobotTrail path;
  double episode_reward = 0, episode_cost = 0;
};

class RawActionRunner {
 public:
  // Acts with `agent` (not owned); `env` and `agent` must outlive the runner.
  RawActionRunner(Env* env, SacAgent* agent);
  // Loads the actor of the checkpoint at `path`. Throws semdp::Error (bad input) unless it is a
  // baseline's checkpoint (not an SE-MDP one) for env's environment.
  RawActionRunner(Env* env, const std::string& path);
  // The same, with the file's header already read.
  RawActionRunner(Env* env, const std::string& path, const Json& header);

  void Reset(uint64_t seed);
  void Step();  // the mean action; precondition: !env().done()
  RawActionSnapshot Snapshot() const;
  void Restore(const RawActionSnapshot& snapshot);  // a snapshot of this runner's env

  const Env& env() const { return *env_; }
  // "sac-lagrangian actors/actor_0002000898.bin" for a loaded checkpoint, else "sac".
  const std::string& name() const { return name_; }
  const std::string& method() const { return method_; }  // the checkpoint's, else "sac"
  const StepResult& last_step() const { return last_; }  // zeros before the first step
  const std::vector<double>& last_action() const { return action_; }
  const RobotTrail& path() const { return path_; }  // the robot's last positions
  double episode_reward() const { return episode_reward_; }
  double episode_cost() const { return episode_cost_; }

 private:
  Env* env_;
  std::unique_ptr<SacAgent> owned_;  // a loaded checkpoint's
  SacAgent* agent_;
  std::string name_ = "sac";
  std::string method_ = "sac";
  StepResult last_;
  std::vector<double> action_;
  RobotTrail path_;
  double episode_reward_ = 0, episode_cost_ = 0;
};

// One line of a video's sidecar for its frame: EnvFrameRecord's fields with this step's reward
// and cost and the runner's `method`, then the action and whether the Ant flipped (no plan:
// lambda, rounds, clearance and plan time are null).
Json RawActionFrameRecord(int frame, const RawActionRunner& runner);

}  // namespace semdp::learn
