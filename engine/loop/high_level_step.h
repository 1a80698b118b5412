// One high-level step of the SE-MDP (reference section 1): plan once for the policy's subgoal,
// then follow the plan for k env steps or until the episode ends. The trainer, the Python
// environments and the batch all step the loop through this.
#pragma once
#include <functional>
#include <vector>

#include "engine/loop/semdp_runner.h"

namespace semdp {

struct HighLevelStep {
  double reward = 0, cost = 0;  // sums over its env steps
  int env_steps = 0;            // taken: k, or fewer when the episode ended
  std::vector<int> goal_steps;  // indices (0 .. k-1) of the env steps that met a goal
  bool done = false;            // the episode ended within it
  bool time_limit = false;      // ... on the time limit
  bool flipped = false;         // ... because the Ant flipped
};

// Precondition: !runner->env().done(). `on_env_step`, if set, sees every env step (a recorder).
HighLevelStep RunHighLevelStep(SemdpRunner* runner,
                               const std::function<void(const LoopStep&)>& on_env_step = {});

}  // namespace semdp
