#include "engine/learn/sac_policies.h"

#include <filesystem>

#include "engine/core/error.h"
#include "engine/learn/checkpoint.h"

namespace semdp::learn {

CheckpointSubgoalPolicy::CheckpointSubgoalPolicy(const std::string& path,
                                                 const std::string& env_name)
    : CheckpointSubgoalPolicy(path, ReadCheckpointHeader(path), env_name) {}

CheckpointSubgoalPolicy::CheckpointSubgoalPolicy(const std::string& path, const Json& header,
                                                 const std::string& env_name)
    : path_(path) {
  if (!IsSemdpMethod(header.Get("method").AsString()) || header.Get("env").AsString() != env_name)
    ThrowBadInput(path + " is a " + header.Get("method").AsString() + " checkpoint for " +
                  header.Get("env").AsString() + ", not an SE-MDP policy for " + env_name);
  agent_ = LoadActor(path, header).agent;
}

std::string CheckpointSubgoalPolicy::name() const {
  return "sac " + CheckpointLabel(path_);
}

HighAction CheckpointSubgoalPolicy::Act(const Env& env) {
  const std::vector<double> a = agent_->Act(env.observation(), true);
  return {a[0], a[1]};
}

std::unique_ptr<SubgoalPolicy> MakeAnySubgoalPolicy(const std::string& name, uint64_t seed,
                                                    const std::string& env_name) {
  if (name == "scripted" || name == "random") return MakeSubgoalPolicy(name, seed);
  if (!std::filesystem::exists(name))
    ThrowBadInput("unknown policy '" + name + "' (valid: scripted, random, or a checkpoint file)");
  return std::make_unique<CheckpointSubgoalPolicy>(name, env_name);
}

}  // namespace semdp::learn
