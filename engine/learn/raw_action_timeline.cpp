#include "engine/learn/raw_action_timeline.h"

namespace semdp::learn {

void RawActionTimeline::Record(const RawActionRunner& runner) {
  const int t = runner.env().step_count();
  Put(t, runner.Snapshot());
  if (runner.last_step().cost > 0) Mark(TimelineMark::kCost, t);
}

}  // namespace semdp::learn
