// semdp: the command-line entry point. Dispatches to a command and turns errors into one line
// on stderr and an exit code (2 for bad input, 1 for everything else).
#include <cstdio>
#include <exception>
#include <string>

#include "app/commands.h"
#include "engine/core/error.h"

namespace semdp::app {

const std::vector<CommandEntry>& AllCommands() {
  static const std::vector<CommandEntry> commands = {
      {"view", "the interactive viewer and planning debugger (a window)", RunView},
      {"envs", "list the environments and their sizes", RunEnvs},
      {"inspect", "reset an environment, step it and print the state", RunInspect},
      {"plan", "plan safe waypoints once from an environment state", RunPlan},
      {"train", "train SAC in the SE-MDP (or a baseline): log, checkpoints, curves", RunTrain},
      {"train-follower", "train a robot's goal-reaching follower (needed for the Ant)",
       RunTrainFollower},
      {"export-policy", "a checkpoint's actor alone, for shipping", RunExportPolicy},
      {"summarize-log", "a training log's episodes per window of env steps, as CSV",
       RunSummarizeLog},
      {"summarize-falls", "how a recording's episodes ended by a fall, and what the loop did then",
       RunSummarizeFalls},
      {"eval", "run the SE-MDP loop for episodes: reward, cost, success", RunEval},
      {"compare-evals", "two evaluations of the same episodes, episode by episode",
       RunCompareEvals},
      {"screenshot", "render one frame headless (OSMesa) to a PNG", RunScreenshot},
      {"record", "record an H.264 video headless, with a per-frame JSON sidecar", RunRecord},
      {"bench", "measure speed: bench env | plan | render | sac", RunBench},
  };
  return commands;
}

namespace {

void PrintUsage() {
  std::printf(
      "usage: semdp COMMAND [options]\n\n"
      "semdp: safe reinforcement learning in a Safety-Embedded MDP (Yang et al., ICRA 2024):\n"
      "Safety-Gym-equivalent MuJoCo arenas, pseudo-LiDAR and a trajectory optimizer that keeps\n"
      "waypoints eps' away from every obstacle.\n\ncommands:\n");
  for (const CommandEntry& c : AllCommands()) std::printf("  %-14s %s\n", c.name, c.summary);
  std::printf("\n`semdp COMMAND --help` describes every option of a command.\n");
}

}  // namespace
}  // namespace semdp::app

int main(int argc, char** argv) {
  using namespace semdp;
  if (argc < 2) {
    app::PrintUsage();
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    app::PrintUsage();
    return 0;
  }
  app::Args args(argv + 2, argv + argc);
  try {
    for (const app::CommandEntry& c : app::AllCommands())
      if (name == c.name) return c.run(args);
    std::string valid;
    for (const app::CommandEntry& c : app::AllCommands()) valid += std::string(" ") + c.name;
    std::fprintf(stderr, "semdp: unknown command '%s' (valid:%s)\n", name.c_str(), valid.c_str());
    return 2;
  } catch (const std::exception& e) {
    return ReportError("semdp " + name, e);
  }
}
