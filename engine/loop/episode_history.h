// Per-episode series for the debugger's plots (reward and cost per env step; lambda, solve
// time and clearance per plan), appended from the runner after each step. Plain data: the
// viewer session fills it, the panels draw it.
#pragma once
#include <vector>

#include "engine/loop/semdp_runner.h"

namespace semdp {

struct EpisodeHistory {
  std::vector<float> reward_sum, cost_sum;             // per env step
  std::vector<float> plan_lambda, plan_ms, clearance;  // per plan
  std::vector<int> plan_step;  // per plan: the env step (from 0) it was made for
  void Clear() { *this = {}; }
  void Append(const SemdpRunner& runner);  // after runner.Step()
  // An env step without the loop (a baseline's): the episode's sums so far, no plan.
  void AppendStep(double reward_so_far, double cost_so_far);
  // Back to the first `steps` env steps (scrubbing), with the plans made for them: the plots
  // then show the episode as it now stands, not the future it left.
  void TruncateSteps(size_t steps);
};

}  // namespace semdp
