#include "engine/learn/episode_windows.h"

#include <cstdio>

#include "engine/core/error.h"

namespace semdp::learn {

std::vector<EpisodeWindow> EpisodeWindows(const TrainingLog& log, long long every,
                                          int episode_steps) {
  if (every < 1) ThrowBadInput("the window must be at least 1 env step");
  if (episode_steps < 1) ThrowBadInput("the episode length must be at least 1 env step");
  std::vector<EpisodeWindow> out;
  std::vector<double> goals;  // per window, summed
  long long previous_end = 0;
  for (const TrainingLogRow& r : log.rows()) {
    if (r.kind != "episode") continue;
    const long long length = r.env_steps - previous_end;
    if (length < 1)
      ThrowBadInput("the log's episodes go back in env steps (" + std::to_string(previous_end) +
                    " then " + std::to_string(r.env_steps) + ")");
    previous_end = r.env_steps;
    const size_t w = static_cast<size_t>((r.env_steps - 1) / every);
    while (out.size() <= w) {
      EpisodeWindow e;
      e.from_env_steps = static_cast<long long>(out.size()) * every;
      e.to_env_steps = e.from_env_steps + every;
      out.push_back(e);
      goals.push_back(0);
    }
    EpisodeWindow& e = out[w];
    ++e.episodes;
    (length >= episode_steps ? e.full_length : e.ended_early) += 1;
    e.steps_mean += static_cast<double>(length);  // sums until the end
    e.reward_mean += r.reward;
    e.cost_mean += r.cost;
    goals[w] += r.goals;
  }
  for (size_t w = 0; w < out.size(); ++w) {
    EpisodeWindow& e = out[w];
    if (e.episodes == 0) continue;
    e.goals_per_1000_steps = goals[w] / e.steps_mean * 1000.0;
    e.steps_mean /= e.episodes;
    e.reward_mean /= e.episodes;
    e.cost_mean /= e.episodes;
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
