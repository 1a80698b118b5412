#include "engine/loop/high_level_step.h"

namespace semdp {

HighLevelStep RunHighLevelStep(SemdpRunner* runner,
                               const std::function<void(const LoopStep&)>& on_env_step) {
  HighLevelStep out;
  runner->PlanNow();
  const int k = runner->settings().env_steps_per_high_step;
  for (int i = 0; i < k; ++i) {
    const LoopStep& s = runner->Step();
    out.reward += s.env.reward;
    out.cost += s.env.cost;
    ++out.env_steps;
    if (s.env.info.goal_met) out.goal_steps.push_back(i);
    if (on_env_step) on_env_step(s);
    if (s.env.done) {
      out.done = true;
      out.time_limit = s.env.info.time_limit;
      out.flipped = s.env.info.flipped;
      break;
    }
  }
  return out;
}

}  // namespace semdp
