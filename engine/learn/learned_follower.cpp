#include "engine/learn/learned_follower.h"

#include <algorithm>
#include <filesystem>
#include <vector>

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
  agent_ = LoadActor(checkpoint, h).agent;
}

std::string LearnedFollower::name() const {
  return "learned (" + std::filesystem::path(path_).filename().string() + ")";
}

std::vector<double> LearnedFollower::Act(const Env& env, const TrackingTarget& target) {
  return agent_->Act(FollowerInput(env, target.world), true);
}

std::unique_ptr<Follower> LoadLearnedFollower(const std::string& path, Robot robot) {
  return std::make_unique<LearnedFollower>(path, robot);
}

std::string ResolveFollowerPath(Robot robot, const std::string& given,
                                const std::string& policies_dir) {
  if (!given.empty() || robot != Robot::kAnt) return given;
  const std::string shipped = ShippedFollowerPath(robot, policies_dir);
  if (shipped.empty())
    ThrowBadInput("the Ant has no analytic follower and none is shipped in " + policies_dir +
                  ": pass --follower PATH (made by semdp train-follower Ant)");
  return shipped;
}

std::string FollowerNameFor(Robot robot, const std::string& method, const std::string& given,
                            const std::string& policies_dir) {
  if (!IsSemdpMethod(method)) return "none";
  const std::string path = ResolveFollowerPath(robot, given, policies_dir);
  return path.empty() ? "analytic" : std::filesystem::path(path).filename().string();
}

}  // namespace semdp::learn
