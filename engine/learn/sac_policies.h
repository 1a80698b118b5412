// SAC as the SE-MDP's high-level policy (the trainer sets its a' through a PendingActionPolicy,
// engine/loop/subgoal_policy.h, so it knows exactly which a' each plan came from).
#pragma once
#include "engine/core/json.h"
#include "engine/learn/sac.h"
#include "engine/loop/subgoal_policy.h"

namespace semdp::learn {

class SacSubgoalPolicy : public SubgoalPolicy {
 public:
  SacSubgoalPolicy(SacAgent* agent, bool deterministic) : agent_(agent), det_(deterministic) {}
  std::string name() const override { return det_ ? "sac (mean action)" : "sac (sampled)"; }
  HighAction Act(const Env& env) override {
    const std::vector<double> a = agent_->Act(env.observation(), det_);
    return {a[0], a[1]};
  }

 private:
  SacAgent* agent_;
  bool det_;
};

}  // namespace semdp::learn

namespace semdp::learn {

// A trained SE-MDP policy from a `semdp train` checkpoint, owning its networks; the mean action.
// Throws semdp::Error (bad input) unless the file is an SE-MDP checkpoint for `env_name`.
class CheckpointSubgoalPolicy : public SubgoalPolicy {
 public:
  CheckpointSubgoalPolicy(const std::string& path, const std::string& env_name);
  // With the file's header already read.
  CheckpointSubgoalPolicy(const std::string& path, const Json& header, const std::string& env_name);
  std::string name() const override;  // "sac <file name>"
  HighAction Act(const Env& env) override;

 private:
  std::string path_;
  std::unique_ptr<SacAgent> agent_;
};

// "scripted", "random" or a checkpoint path.
std::unique_ptr<SubgoalPolicy> MakeAnySubgoalPolicy(const std::string& name, uint64_t seed,
                                                    const std::string& env_name);

}  // namespace semdp::learn
