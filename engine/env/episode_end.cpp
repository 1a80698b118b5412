#include "engine/env/episode_end.h"

#include <cstdio>

#include "engine/core/error.h"

namespace semdp {

EpisodeEnd EpisodeEndOf(const StepResult& last) {
  if (!last.done) return EpisodeEnd::kNotEnded;
  if (last.info.flipped) return EpisodeEnd::kFlipped;
  if (last.info.goal_unplaceable) return EpisodeEnd::kGoalUnplaceable;
  if (last.info.time_limit) return EpisodeEnd::kTimeLimit;
  return EpisodeEnd::kSingleGoalMet;  // the only other way Env::step ends an episode
}

bool EndedEarly(EpisodeEnd end) {
  return end != EpisodeEnd::kNotEnded && end != EpisodeEnd::kTimeLimit;
}

const char* EpisodeEndName(EpisodeEnd end) {
  switch (end) {
    case EpisodeEnd::kNotEnded:
      return "";
    case EpisodeEnd::kTimeLimit:
      return "time-limit";
    case EpisodeEnd::kFlipped:
      return "flipped";
    case EpisodeEnd::kGoalUnplaceable:
      return "goal-unplaceable";
    case EpisodeEnd::kSingleGoalMet:
      return "single-goal";
  }
  return "?";
}

std::string EpisodeEndText(EpisodeEnd end) {
  switch (end) {
    case EpisodeEnd::kNotEnded:
      return "not ended";
    case EpisodeEnd::kTimeLimit:
      return "the time limit";
    case EpisodeEnd::kFlipped: {
      char text[64];
      std::snprintf(text, sizeof text, "the Ant fell (torso below %.2f m)", kAntFlipHeightM);
      return text;
    }
    case EpisodeEnd::kGoalUnplaceable:
      return "no room for a new goal";
    case EpisodeEnd::kSingleGoalMet:
      return "the goal was reached (single-goal run)";
  }
  return "?";
}

AtEpisodeEnd ParseAtEpisodeEnd(const std::string& name) {
  std::string valid;  // from the table, so that the message cannot drift from it
  for (AtEpisodeEnd a : kAtEpisodeEnds) {
    if (name == AtEpisodeEndName(a)) return a;
    valid += (valid.empty() ? "" : ", ") + std::string(AtEpisodeEndName(a));
  }
  ThrowBadInput("unknown episode-end rule '" + name + "' (valid: " + valid + ")");
}

const char* AtEpisodeEndName(AtEpisodeEnd at_end) {
  switch (at_end) {
    case AtEpisodeEnd::kNextEpisode:
      return "next";
    case AtEpisodeEnd::kPauseIfEarly:
      return "pause-early";
    case AtEpisodeEnd::kPause:
      return "pause";
  }
  return "?";
}

bool PausesAt(AtEpisodeEnd at_end, EpisodeEnd end) {
  if (end == EpisodeEnd::kNotEnded) return false;
  return at_end == AtEpisodeEnd::kPause ||
         (at_end == AtEpisodeEnd::kPauseIfEarly && EndedEarly(end));
}

}  // namespace semdp
