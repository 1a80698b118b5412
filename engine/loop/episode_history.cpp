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
    plan_lambda.push_back(static_cast<float>(runner.plan().lambda));
    plan_ms.push_back(static_cast<float>(runner.plan().trace.ms_total));
    clearance.push_back(
        static_cast<float>(std::min(runner.plan().clearance.min_m, kPlotClearanceCapM)));
  }
}

void EpisodeHistory::TruncateSteps(size_t steps) {
  reward_sum.resize(std::min(reward_sum.size(), steps));
  cost_sum.resize(std::min(cost_sum.size(), steps));
}

}  // namespace semdp
