#include "engine/loop/episode_timeline.h"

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
  const int t = runner.env().step_count();
  Put(t, runner.Snapshot());
  const LoopState& s = at(t).loop;
  if (s.last.env.cost > 0) Mark(TimelineMark::kCost, t);
  if (!s.last.planned || !s.has_plan) return;
  const PlanResult& plan = s.installed->result;
  if (plan.lambda >= runner.settings().planner.lambda_max) Mark(TimelineMark::kLambdaMax, t);
  if (!plan.feasible) Mark(TimelineMark::kInfeasible, t);
}

}  // namespace semdp
