// The episode so far, one snapshot per env step (at(t): the state after t steps), so a
// debugger can scrub back to any step and continue exactly from there; and the bookmarks a
// timeline shows (where cost came, lambda saturated, a plan ended infeasible).
#pragma once
#include <algorithm>
#include <array>
#include <vector>

#include "engine/loop/semdp_runner.h"

namespace semdp {

enum class TimelineMark { kCost, kLambdaMax, kInfeasible };
constexpr int kTimelineMarkCount = 3;
const char* TimelineMarkName(TimelineMark mark);  // "cost", "lambda max", "infeasible"

// Steps with each mark, ascending.
using TimelineMarks = std::array<std::vector<int>, kTimelineMarkCount>;

// A snapshot per env step and the marks, for any kind of snapshot (the loop's here; a
// baseline's in engine/learn). A recorded step replaces the future after it, marks and all.
template <typename Snapshot>
class StepTimeline {
 public:
  void Clear() {
    steps_.clear();
    for (std::vector<int>& m : marks_) m.clear();
  }
  int size() const { return static_cast<int>(steps_.size()); }
  bool empty() const { return steps_.empty(); }
  const Snapshot& at(int step) const { return steps_.at(static_cast<size_t>(step)); }
  const TimelineMarks& marks() const { return marks_; }

 protected:
  // `snapshot` as step t's: the steps and marks from t on are dropped first.
  void Put(int t, Snapshot snapshot) {
    steps_.resize(std::min(steps_.size(), static_cast<size_t>(t)));
    steps_.resize(static_cast<size_t>(t) + 1);
    steps_[static_cast<size_t>(t)] = std::move(snapshot);
    for (std::vector<int>& m : marks_)
      while (!m.empty() && m.back() >= t) m.pop_back();
  }
  void Mark(TimelineMark mark, int t) { marks_[static_cast<int>(mark)].push_back(t); }

 private:
  std::vector<Snapshot> steps_;
  TimelineMarks marks_;
};

class EpisodeTimeline : public StepTimeline<RunnerSnapshot> {
 public:
  // The runner's state as the snapshot of its env step. A plan is marked kLambdaMax when its
  // lambda reached the lambda_max it was planned with.
  void Record(const SemdpRunner& runner);
};

}  // namespace semdp
