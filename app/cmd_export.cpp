// `semdp export-policy`: a training checkpoint reduced to what acting needs (the actor, its
// configuration, the run's record: env, method, steps, physics, follower), for shipping.
#include <cstdio>
#include <filesystem>

#include "app/cli/cli.h"
#include "app/commands.h"
#include "engine/core/error.h"
#include "engine/core/files.h"
#include "engine/env/env.h"
#include "engine/learn/checkpoint.h"

namespace semdp::app {

int RunExportPolicy(const Args& args) {
  cli::Command cmd("export-policy",
                   "Write CHECKPOINT's actor alone (with its configuration and the run's record:\n"
                   "environment, method, steps, physics, follower) to --out: what eval, record,\n"
                   "view and Python's semdp.Policy need, without the critics and optimizer state.\n"
                   "An exported policy acts exactly as its checkpoint; it cannot resume training.",
                   {"CHECKPOINT"}, {{"out", "FILE", "where to write the policy (required)", ""}});
  if (!cmd.Parse(args)) return 0;
  const std::string in = cmd.Positional(0);
  if (!cmd.Has("out")) ThrowBadInput("--out FILE is required");
  const std::string out = cmd.Get("out");
  CheckOutputPath(out);
  const Json h = learn::ReadCheckpointHeader(in);
  learn::SacAgent agent(learn::SacConfigFromJson(h.Get("config")), 0);
  const learn::CheckpointInfo info = learn::LoadCheckpoint(in, &agent);
  if (info.actor_only) ThrowBadInput(in + " is already an exported policy");
  // SaveCheckpoint stamps this build's physics: a policy of other dynamics must not get it.
  const std::string physics = learn::CheckpointPhysics(h);
  if (physics != kPhysicsId)
    ThrowBadInput(
        in + " was trained on " +
        (physics.empty() ? "the arenas before the faithful models" : "physics '" + physics + "'") +
        ", not this build's '" + kPhysicsId + "': retrain it rather than export it");
  learn::SaveCheckpoint(out, &agent, info, learn::CheckpointContents::kActor);
  std::printf("wrote %s (%s %s, %lld env steps, actor only: %ju of %ju bytes)\n", out.c_str(),
              info.env.c_str(), info.method.c_str(), info.env_steps,
              static_cast<uintmax_t>(std::filesystem::file_size(out)),
              static_cast<uintmax_t>(std::filesystem::file_size(in)));
  return 0;
}

}  // namespace semdp::app
