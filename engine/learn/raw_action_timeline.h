// A baseline's episode so far, one snapshot per env step (at(t): the state after t steps), so
// the viewer can scrub a raw-action episode as it scrubs the loop's (EpisodeTimeline); its only
// bookmarks are the steps with cost (a baseline makes no plans).
#pragma once
#include "engine/learn/raw_action_runner.h"
#include "engine/loop/episode_timeline.h"

namespace semdp::learn {

class RawActionTimeline : public StepTimeline<RawActionSnapshot> {
 public:
  // The runner's state as the snapshot of its env step.
  void Record(const RawActionRunner& runner);
};

}  // namespace semdp::learn
