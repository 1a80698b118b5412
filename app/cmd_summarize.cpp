// `semdp summarize-log`: a training log's episodes per window of env steps, as CSV (how a long
// run's episode length, falls, reward and goals change; the curves blur thousands of episodes).
#include <cstdio>
#include <limits>

#include "app/cli/cli.h"
#include "app/commands.h"
#include "engine/core/files.h"
#include "engine/env/env.h"
#include "engine/learn/episode_windows.h"

namespace semdp::app {

int RunSummarizeLog(const Args& args) {
  cli::Command cmd(
      "summarize-log",
      "Read a training run's log.csv and write its training episodes per window of env steps:\n"
      "episodes ended, mean length, full-length and early-ended episodes (only an Ant flip ends\n"
      "one early), mean reward and cost, goals (follower runs: targets) per 1000 env steps.",
      {"LOG"},
      {{"every", "N", "window width in env steps", "100000"},
       {"out", "FILE", "write the CSV here (atomically) instead of to stdout", ""}});
  if (!cmd.Parse(args)) return 0;
  const long long every = cmd.GetInt64("every", 1, 1000000000000LL);
  const std::string out = cmd.Has("out") ? cmd.Get("out") : "";
  if (!out.empty()) CheckOutputPath(out);
  learn::TrainingLog log;
  log.LoadUpTo(cmd.Positional(0), std::numeric_limits<long long>::max());
  const std::vector<learn::EpisodeWindow> windows =
      learn::EpisodeWindows(log, every, kEpisodeSteps);
  const std::string csv = learn::EpisodeWindowsCsv(windows);
  if (out.empty()) {
    std::fputs(csv.c_str(), stdout);
    return 0;
  }
  WriteFileAtomic(out, csv);
  int episodes = 0;
  for (const learn::EpisodeWindow& w : windows) episodes += w.episodes;
  std::printf("wrote %s (%d episodes in %zu windows of %lld env steps)\n", out.c_str(), episodes,
              windows.size(), every);
  return 0;
}

}  // namespace semdp::app
