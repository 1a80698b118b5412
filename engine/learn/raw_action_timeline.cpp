#include "engine/learn/raw_action_timeline.h"

#include <algorithm>

namespace semdp::learn {

void RawActionTimeline::Clear() {
  steps_.clear();
  TrimMarksFrom(&marks_, 0);
}

void RawActionTimeline::Record(const RawActionRunner& runner) {
  const int t = runner.env().step_count();
  steps_.resize(std::min(steps_.size(), static_cast<size_t>(t)));
  steps_.resize(static_cast<size_t>(t) + 1);
  steps_[static_cast<size_t>(t)] = runner.Snapshot();
  TrimMarksFrom(&marks_, t);
  if (runner.last_step().cost > 0) marks_[static_cast<int>(TimelineMark::kCost)].push_back(t);
}

}  // namespace semdp::learn
