#include "engine/loop/episode_history.h"

#include <algorithm>

namespace semdp {

// Clearances past this are drawn at it, so one plan far from everything does not flatten
// the plot.
constexpr double kPlotClearanceCapM = 3.0;

void EpisodeHistory::AppendStep(double reward_so_far, double cost_so_far) {
  reward_sum.push_back(static_cast<float>(reward_so_far));
  cost_sum.push_back(static_cast<float>(cost_so_far));
}

void EpisodeHistory::Append(const SemdpRunner& runner) {
  AppendStep(runner.episode_reward(), runner.episode_cost());
  if (runner.last_step().planned) {
    plan_step.push_back(static_cast<int>(reward_sum.size()) - 1);
    plan_lambda.push_back(static_cast<float>(runner.plan().lambda));
    plan_ms.push_back(static_cast<float>(runner.plan().trace.ms_total));
    clearance.push_back(
        static_cast<float>(std::min(runner.plan().clearance.min_m, kPlotClearanceCapM)));
  }
}

void EpisodeHistory::TruncateSteps(size_t steps) {
  reward_sum.resize(std::min(reward_sum.size(), steps));
  cost_sum.resize(std::min(cost_sum.size(), steps));
  // plan_step ascends: every plan appended after a truncation is for a later step.
  const auto first_gone =
      std::lower_bound(plan_step.begin(), plan_step.end(), steps,
                       [](int step, size_t limit) { return static_cast<size_t>(step) < limit; });
  const auto plans = static_cast<size_t>(first_gone - plan_step.begin());
  for (std::vector<float>* v : {&plan_lambda, &plan_ms, &clearance}) v->resize(plans);
  plan_step.resize(plans);
}

}  // namespace semdp
