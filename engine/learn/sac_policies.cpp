#include "engine/learn/sac_policies.h"

#include <filesystem>

#include "engine/core/error.h"
#include "engine/learn/checkpoint.h"

namespace semdp::learn {

CheckpointSubgoalPolicy::CheckpointSubgoalPolicy(const std::string& path,
                                                 const std::string& env_name)
    : path_(path) {
  const Json h = ReadCheckpointHeader(path);
  if (!IsSemdpMethod(h.Get("method").AsString()) || h.Get("env").AsString() != env_name)
    ThrowBadInput(path + " is a " + h.Get("method").AsString() + " checkpoint for " +
                  h.Get("env").AsString() + ", not an SE-MDP policy for " + env_name);
  agent_ = std::make_unique<SacAgent>(SacConfigFromJson(h.Get("config")), 0);
  LoadCheckpoint(path, agent_.get());
}

std::string CheckpointSubgoalPolicy::name() const {
  const std::filesystem::path p(path_);
  return "sac " + (p.parent_path().filename() / p.filename()).string();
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
