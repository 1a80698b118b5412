// `semdp summarize-log`: a training log's episodes per window of env steps, as CSV (how a long
// run's episode length, falls, reward and goals change; the curves blur thousands of episodes).
#include <cstdio>
#include <limits>

#include "app/cli/cli.h"
#include "app/commands.h"
#include "engine/core/files.h"
#include "engine/env/env.h"
#include "engine/learn/episode_windows.h"
#include "engine/loop/fall_report.h"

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

int RunSummarizeFalls(const Args& args) {
  cli::Command cmd(
      "summarize-falls",
      "Read a `semdp record` sidecar (FILE.jsonl) and say how its episodes ended by a fall\n"
      "(the Ant's torso below 0.08 m): tipped over (ended with the up axis below 0.5) or sank\n"
      "upright, when the fall began (the last run of frames tilted past up-axis 0.8), and what\n"
      "the loop was doing then: walking along the plan, at the plan's end, or parked there (the\n"
      "subgoal within 0.3 m for 50 env steps). Per activity, per walking speed band (below\n"
      "0.3, 0.3-0.6, from 0.6 m/s) and per turn of the plan being walked (its direction to the\n"
      "subgoal against the plan before: below 15, 15-45, 45-90, from 90 degrees): env steps and\n"
      "falls per 1000.",
      {"SIDECAR"}, {{"out", "FILE", "also write one CSV line per episode here (atomically)", ""}});
  if (!cmd.Parse(args)) return 0;
  const std::string out = cmd.Has("out") ? cmd.Get("out") : "";
  if (!out.empty()) CheckOutputPath(out);
  // A sidecar holds about 0.7 KB per frame: 1 GiB is some 1,500 episodes of 1000 steps.
  const FallReport report = ReadFallReport(ReadUserFile(cmd.Positional(0), 1LL << 30));
  std::fputs(FallReportSummary(report).c_str(), stdout);
  if (!out.empty()) {
    WriteFileAtomic(out, FallReportCsv(report));
    std::printf("wrote %s (%zu episodes)\n", out.c_str(), report.episodes.size());
  }
  return 0;
}

}  // namespace semdp::app
