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

void TrimMarksFrom(TimelineMarks* marks, int step) {
  for (std::vector<int>& m : *marks)
    while (!m.empty() && m.back() >= step) m.pop_back();
}

void EpisodeTimeline::Clear() {
  steps_.clear();
  for (std::vector<int>& m : marks_) m.clear();
}

void EpisodeTimeline::Record(const SemdpRunner& runner) {
  const int t = runner.env().step_count();
  steps_.resize(std::min(steps_.size(), static_cast<size_t>(t)));
  steps_.resize(static_cast<size_t>(t) + 1);
  steps_[static_cast<size_t>(t)] = runner.Snapshot();
  TrimMarksFrom(&marks_, t);  // the marks of the replaced future go with it
  const LoopState& s = steps_[static_cast<size_t>(t)].loop;
  if (s.last.env.cost > 0) marks_[static_cast<int>(TimelineMark::kCost)].push_back(t);
  if (!s.last.planned || !s.has_plan) return;
  if (s.plan.lambda >= runner.settings().planner.lambda_max)
    marks_[static_cast<int>(TimelineMark::kLambdaMax)].push_back(t);
  if (!s.plan.feasible) marks_[static_cast<int>(TimelineMark::kInfeasible)].push_back(t);
}

}  // namespace semdp
