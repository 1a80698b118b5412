// A baseline's episode so far, one snapshot per env step (at(t): the state after t steps), so
// the viewer can scrub a raw-action episode as it scrubs the loop's (EpisodeTimeline); its only
// bookmarks are the steps with cost (a baseline makes no plans).
#pragma once
#include <vector>

#include "engine/learn/raw_action_runner.h"
#include "engine/loop/episode_timeline.h"

namespace semdp::learn {

class RawActionTimeline {
 public:
  void Clear();
  // The runner's state as the snapshot of its env step; a new future replaces the old one.
  void Record(const RawActionRunner& runner);
  int size() const { return static_cast<int>(steps_.size()); }
  bool empty() const { return steps_.empty(); }
  const RawActionSnapshot& at(int step) const { return steps_.at(static_cast<size_t>(step)); }
  const TimelineMarks& marks() const { return marks_; }

 private:
  std::vector<RawActionSnapshot> steps_;
  TimelineMarks marks_;
};

}  // namespace semdp::learn
