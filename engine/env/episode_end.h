// Why an episode ended, from its last step: the time limit, or one of the early ends (an Ant
// flip, no room for a new goal, the single goal of a success-rate run reached).
#pragma once
#include <string>

#include "engine/env/env.h"

namespace semdp {

enum class EpisodeEnd { kNotEnded, kTimeLimit, kFlipped, kGoalUnplaceable, kSingleGoalMet };

// kNotEnded unless `last.done`. A flip at the time limit's step counts as the flip.
EpisodeEnd EpisodeEndOf(const StepResult& last);
bool EndedEarly(EpisodeEnd end);  // ended before the time limit
// "time-limit", "flipped", "goal-unplaceable", "single-goal" ("" for kNotEnded): for logs.
const char* EpisodeEndName(EpisodeEnd end);
// "the time limit", "the Ant fell (torso below 0.08 m)", ...: what ended it, for a status line.
std::string EpisodeEndText(EpisodeEnd end);

// What a viewer running episode after episode does at an end: start the next seed at once, or
// pause on the last step so that it can be looked at and scrubbed back (going on then starts
// the next seed). kPauseIfEarly pauses only an early end (an Ant flip, no room for a goal).
enum class AtEpisodeEnd { kNextEpisode, kPauseIfEarly, kPause };
constexpr AtEpisodeEnd kAtEpisodeEnds[] = {AtEpisodeEnd::kNextEpisode, AtEpisodeEnd::kPauseIfEarly,
                                           AtEpisodeEnd::kPause};
// next | pause-early | pause; throws semdp::Error (bad input) for another name.
AtEpisodeEnd ParseAtEpisodeEnd(const std::string& name);
const char* AtEpisodeEndName(AtEpisodeEnd at_end);
// Whether a run under `at_end` pauses at `end` (an ended episode).
bool PausesAt(AtEpisodeEnd at_end, EpisodeEnd end);

}  // namespace semdp
