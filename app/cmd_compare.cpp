// `semdp compare-evals`: two evaluations of the same episodes, episode by episode (what a
// change of follower, policy or setting did, with the paired standard error), or two
// checkpoint sweeps row by row at equal training steps (two runs across training).
#include <cstdio>

#include "app/cli/cli.h"
#include "app/commands.h"
#include "engine/core/error.h"
#include "engine/core/files.h"
#include "engine/core/line_plot.h"
#include "engine/env/env.h"
#include "engine/learn/checkpoint_comparison.h"
#include "engine/learn/eval_comparison.h"

namespace semdp::app {

int RunCompareEvals(const Args& args) {
  cli::Command cmd(
      "compare-evals",
      "Read two `semdp eval --json` results of the same episodes (environment, first seed and\n"
      "count must match) and compare them episode by episode, B - A: what differs between them\n"
      "(policy, follower, settings), the mean reward and cost of each, the mean of the\n"
      "per-episode differences with its standard error, and in how many episodes B is above or\n"
      "below A; for results that list their episodes' steps, also the episodes that ended early\n"
      "(for the Ant: by a flip).\n"
      "Two checkpoint sweeps (`eval --checkpoints`, their checkpoint_evals.json) compare row by\n"
      "row: the first row of each in every interval of N env steps (--every, or the sweeps' own),\n"
      "a line per interval, and the rows left without a partner.",
      {"A.json", "B.json"},
      {{"json", "", "print the comparison as JSON instead of text", ""},
       {"every", "N",
        "for two checkpoint sweeps: pair their rows in intervals of N env steps (default: the "
        "sweeps' own --every)",
        ""},
       {"out", "FILE", "also write the comparison's JSON here (atomically)", ""},
       {"plot", "FILE.png",
        "for two checkpoint sweeps: also draw both reward curves, the paired difference (+- one "
        "standard error) and both cost curves against env steps",
        ""}});
  if (!cmd.Parse(args)) return 0;
  const std::string out = cmd.Has("out") ? cmd.Get("out") : "";
  if (!out.empty()) CheckOutputPath(out);
  const std::string plot = cmd.Has("plot") ? cmd.Get("plot") : "";
  if (!plot.empty()) CheckOutputPath(plot);
  const long long every = cmd.Has("every") ? cmd.GetInt64("every", 1) : 0;
  // An eval result holds about 60 bytes per episode: 64 MiB is a million episodes.
  constexpr long long kMaxBytes = 64LL << 20;
  const std::string& path_a = cmd.Positional(0);
  const std::string& path_b = cmd.Positional(1);
  const Json ja = learn::ParseJsonFile(ReadUserFile(path_a, kMaxBytes), path_a);
  const Json jb = learn::ParseJsonFile(ReadUserFile(path_b, kMaxBytes), path_b);
  const bool sweep_a = learn::IsCheckpointSweep(ja), sweep_b = learn::IsCheckpointSweep(jb);
  if (sweep_a != sweep_b)
    ThrowBadInput((sweep_a ? path_a : path_b) + " is a checkpoint sweep and " +
                  (sweep_a ? path_b : path_a) +
                  " one evaluation: compare two sweeps or two evaluations");
  Json j;
  std::string text;
  if (sweep_a) {
    const learn::CheckpointEvals a = learn::CheckpointEvalsFromJson(ja, path_a);
    const learn::CheckpointEvals b = learn::CheckpointEvalsFromJson(jb, path_b);
    const learn::CheckpointComparison c = learn::CompareCheckpointEvals(a, b, every, kEpisodeSteps);
    j = learn::CheckpointComparisonJson(c, a, b);
    text = learn::CheckpointComparisonText(c, a, b);
    if (!plot.empty()) WritePlotPng(plot, learn::CheckpointComparisonPanels(c, a, b));
  } else {
    for (const char* option : {"every", "plot"})
      if (cmd.Has(option))
        ThrowBadInput("--" + std::string(option) + " is for two checkpoint sweeps");
    const learn::EvalRecord a = learn::EvalRecordFromJson(ja, path_a);
    const learn::EvalRecord b = learn::EvalRecordFromJson(jb, path_b);
    const learn::EvalComparison c = learn::CompareEvals(a, b, kEpisodeSteps);
    j = learn::EvalComparisonJson(c, a, b);
    text = learn::EvalComparisonText(c, a, b);
  }
  if (cmd.Has("json"))
    std::printf("%s\n", j.Dump().c_str());
  else
    std::fputs(text.c_str(), stdout);
  if (!out.empty()) {
    WriteFileAtomic(out, j.Dump(2) + "\n");
    if (!cmd.Has("json")) std::printf("wrote %s\n", out.c_str());
  }
  if (!plot.empty() && !cmd.Has("json")) std::printf("wrote %s\n", plot.c_str());
  return 0;
}

}  // namespace semdp::app
