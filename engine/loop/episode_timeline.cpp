#include "engine/loop/episode_timeline.h"

#include <algorithm>

namespace semdp {

const char* TimelineMarkName(TimelineMark mark) {
  switch (mark) {
    case TimelineMark::kCost:
      return "cost";
    case TimelineMark::kLambdaMax:
      return "lambda max";
    case TimelineMark::kInfeasible:
      return "infeasible";
  }
  return "?";
}

void EpisodeTimeline::Record(const SemdpRunner& runner) {
  const size_t t = static_cast<size_t>(runner.env().step_count());
  steps_.resize(std::min(steps_.size(), t));
  steps_.resize(t + 1);
  steps_[t] = runner.Snapshot();
}

TimelineMarks EpisodeTimeline::Marks(double lambda_max) const {
  TimelineMarks marks;
  for (int i = 0; i < size(); ++i) {
    const LoopState& s = steps_[static_cast<size_t>(i)].loop;
    if (s.last.env.cost > 0) marks[static_cast<int>(TimelineMark::kCost)].push_back(i);
    if (!s.last.planned || !s.has_plan) continue;
    if (s.plan.lambda >= lambda_max) marks[static_cast<int>(TimelineMark::kLambdaMax)].push_back(i);
    if (!s.plan.feasible) marks[static_cast<int>(TimelineMark::kInfeasible)].push_back(i);
  }
  return marks;
}

}  // namespace semdp
