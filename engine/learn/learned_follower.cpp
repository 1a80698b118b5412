#include "engine/learn/learned_follower.h"

#include "engine/core/error.h"
#include "engine/learn/checkpoint.h"
#include "engine/learn/follower_task.h"

namespace semdp::learn {

LearnedFollower::LearnedFollower(const std::string& checkpoint, Robot robot) : path_(checkpoint) {
  const Json h = ReadCheckpointHeader(checkpoint);
  EnvSpec want;
  want.robot = robot;
  want.task = Task::kGoal;
  want.level = 0;
  if (h.Get("method").AsString() != "follower" || h.Get("env").AsString() != want.Name())
    ThrowBadInput(checkpoint + " is a " + h.Get("method").AsString() + " checkpoint for " +
                  h.Get("env").AsString() + ", not a follower for " + want.Name());
  agent_ = std::make_unique<SacAgent>(SacConfigFromJson(h.Get("config")), 0);
  LoadCheckpoint(checkpoint, agent_.get());
}

std::vector<double> LearnedFollower::Act(const Env& env, const TrackingTarget& target) {
  return agent_->Act(FollowerInput(env, target.world), true);
}

}  // namespace semdp::learn
