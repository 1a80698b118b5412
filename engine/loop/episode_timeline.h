// The episode so far, one snapshot per env step (at(t): the state after t steps), so a
// debugger can scrub back to any step and continue exactly from there; and the bookmarks a
// timeline shows (where cost came, lambda saturated, a plan ended infeasible).
#pragma once
#include <array>
#include <vector>

#include "engine/loop/semdp_runner.h"

namespace semdp {

enum class TimelineMark { kCost, kLambdaMax, kInfeasible };
constexpr int kTimelineMarkCount = 3;
const char* TimelineMarkName(TimelineMark mark);  // "cost", "lambda max", "infeasible"

// Steps with each mark, ascending.
using TimelineMarks = std::array<std::vector<int>, kTimelineMarkCount>;

class EpisodeTimeline {
 public:
  void Clear() { steps_.clear(); }
  // The runner's state as the snapshot of its env step; a new future replaces the old one.
  void Record(const SemdpRunner& runner);
  int size() const { return static_cast<int>(steps_.size()); }
  bool empty() const { return steps_.empty(); }
  const RunnerSnapshot& at(int step) const { return steps_.at(static_cast<size_t>(step)); }
  // `lambda_max`: a plan whose lambda reached it is marked kLambdaMax.
  TimelineMarks Marks(double lambda_max) const;

 private:
  std::vector<RunnerSnapshot> steps_;
};

}  // namespace semdp
