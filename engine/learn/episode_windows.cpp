#include "engine/learn/episode_windows.h"

#include <cstdio>

#include "engine/core/error.h"

namespace semdp::learn {

std::vector<EpisodeWindow> EpisodeWindows(const TrainingLog& log, long long every,
                                          int episode_steps) {
  if (every < 1) ThrowBadInput("the window must be at least 1 env step");
  if (episode_steps < 1) ThrowBadInput("the episode length must be at least 1 env step");
  struct Sums {
    int episodes = 0, full_length = 0;
    double steps = 0, reward = 0, cost = 0, goals = 0;
  };
  std::vector<Sums> sums;
  long long previous_end = 0;
  for (const TrainingLogRow& r : log.rows()) {
    if (r.kind != "episode") continue;
    const long long length = r.env_steps - previous_end;
    if (length < 1)
      ThrowBadInput("the log's episodes go back in env steps (" + std::to_string(previous_end) +
                    " then " + std::to_string(r.env_steps) + ")");
    previous_end = r.env_steps;
    const size_t w = static_cast<size_t>((r.env_steps - 1) / every);
    if (sums.size() <= w) sums.resize(w + 1);
    Sums& e = sums[w];
    ++e.episodes;
    e.full_length += length >= episode_steps;
    e.steps += static_cast<double>(length);
    e.reward += r.reward;
    e.cost += r.cost;
    e.goals += r.goals;
  }
  std::vector<EpisodeWindow> out(sums.size());
  for (size_t w = 0; w < sums.size(); ++w) {
    const Sums& e = sums[w];
    EpisodeWindow& o = out[w];
    o.from_env_steps = static_cast<long long>(w) * every;
    o.to_env_steps = o.from_env_steps + every;
    o.episodes = e.episodes;
    o.full_length = e.full_length;
    o.ended_early = e.episodes - e.full_length;
    if (e.episodes == 0) continue;
    o.steps_mean = e.steps / e.episodes;
    o.reward_mean = e.reward / e.episodes;
    o.cost_mean = e.cost / e.episodes;
    o.goals_per_1000_steps = e.goals / e.steps * 1000.0;
  }
  return out;
}

std::string EpisodeWindowsCsv(const std::vector<EpisodeWindow>& windows) {
  std::string text =
      "env_steps_from,env_steps_to,episodes,steps_mean,full_length_episodes,ended_early_episodes,"
      "reward_mean,cost_mean,goals_per_1000_steps\n";
  for (const EpisodeWindow& e : windows) {
    char line[256];
    std::snprintf(line, sizeof(line), "%lld,%lld,%d,%.1f,%d,%d,%.3f,%.3f,%.1f\n", e.from_env_steps,
                  e.to_env_steps, e.episodes, e.steps_mean, e.full_length, e.ended_early,
                  e.reward_mean, e.cost_mean, e.goals_per_1000_steps);
    text += line;
  }
  return text;
}

}  // namespace semdp::learn
