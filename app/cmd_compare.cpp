// `semdp compare-evals`: two evaluations of the same episodes, episode by episode (what a
// change of follower, policy or setting did, with the paired standard error).
#include <cstdio>

#include "app/cli/cli.h"
#include "app/commands.h"
#include "engine/core/files.h"
#include "engine/env/env.h"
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
      "(for the Ant: by a flip).",
      {"A.json", "B.json"},
      {{"json", "", "print the comparison as JSON instead of text", ""},
       {"out", "FILE", "also write the comparison's JSON here (atomically)", ""}});
  if (!cmd.Parse(args)) return 0;
  const std::string out = cmd.Has("out") ? cmd.Get("out") : "";
  if (!out.empty()) CheckOutputPath(out);
  // An eval result holds about 60 bytes per episode: 64 MiB is a million episodes.
  constexpr long long kMaxBytes = 64LL << 20;
  const learn::EvalRecord a =
      learn::ParseEvalRecord(ReadUserFile(cmd.Positional(0), kMaxBytes), cmd.Positional(0));
  const learn::EvalRecord b =
      learn::ParseEvalRecord(ReadUserFile(cmd.Positional(1), kMaxBytes), cmd.Positional(1));
  const learn::EvalComparison c = learn::CompareEvals(a, b, kEpisodeSteps);
  const Json j = learn::EvalComparisonJson(c, a, b);
  if (cmd.Has("json"))
    std::printf("%s\n", j.Dump().c_str());
  else
    std::fputs(learn::EvalComparisonText(c, a, b).c_str(), stdout);
  if (!out.empty()) {
    WriteFileAtomic(out, j.Dump(2) + "\n");
    if (!cmd.Has("json")) std::printf("wrote %s\n", out.c_str());
  }
  return 0;
}

}  // namespace semdp::app
