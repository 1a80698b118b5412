// A training log's episodes in windows of env steps (e.g. per 100,000): how many ended there,
// how long they ran, how many ran to the time limit, their mean reward and cost, and the goals
// (follower runs: targets) reached per 1000 env steps. For reading a long run, where the curves'
// thousands of episodes blur (e.g. how often an Ant follower falls as training goes on).
#pragma once
#include <string>
#include <vector>

#include "engine/learn/training_log.h"

namespace semdp::learn {

struct EpisodeWindow {
  long long from_env_steps = 0, to_env_steps = 0;  // episodes that ended in (from, to]
  int episodes = 0;
  int full_length = 0;  // ran the whole time limit
  int ended_early = 0;  // ended sooner: in this project only an Ant flip ends an episode early
  // Means over the window's episodes (0 when it has none). An episode's length is the env steps
  // since the previous episode ended (a run resumed mid-episode restarts that episode, so the
  // steps before the resume count too).
  double steps_mean = 0, reward_mean = 0, cost_mean = 0;
  double goals_per_1000_steps = 0;  // sum of goals / sum of lengths * 1000
};

// Windows (0, every], (every, 2 every], ... up to the one holding the last episode; only the
// log's "episode" rows count (not evaluations). Throws semdp::Error (bad input) for every < 1,
// episode_steps < 1 or episode rows whose env steps go backwards.
std::vector<EpisodeWindow> EpisodeWindows(const TrainingLog& log, long long every,
                                          int episode_steps);
// One CSV line per window, with a header.
std::string EpisodeWindowsCsv(const std::vector<EpisodeWindow>& windows);

}  // namespace semdp::learn
