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
// Drops the marks at `step` and after (a new future replaces them).
void TrimMarksFrom(TimelineMarks* marks, int step);

class EpisodeTimeline {
 public:
  void Clear();
  // The runner's state as the snapshot of its env step; a new future replaces the old one
  // (its snapshots and its marks).
  void Record(const SemdpRunner& runner);
  int size() const { return static_cast<int>(steps_.size()); }
  bool empty() const { return steps_.empty(); }
  const RunnerSnapshot& at(int step) const { return steps_.at(static_cast<size_t>(step)); }
  // Kept up to date by Record. A plan is marked kLambdaMax when its lambda reached the
  // lambda_max it was planned with.
  const TimelineMarks& marks() const { return marks_; }

 private:
  std::vector<RunnerSnapshot> steps_;
  TimelineMarks marks_;
};

}  // namespace semdp
