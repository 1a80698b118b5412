// The planner options shared by `plan`, `bench plan` and the rendering commands.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/cli/cli.h"
#include "engine/learn/checkpoint.h"
#include "engine/loop/semdp_runner.h"
#include "engine/loop/tracking_point.h"
#include "engine/planner/obstacle_points.h"
#include "engine/planner/planner.h"

namespace semdp::app {

// The options give LoopSettings directly: the one configuration of the loop, shared by the
// commands, the viewer and the trainer (learned followers loadable).
std::vector<cli::Option> PlannerOptions();
LoopSettings ParsePlannerOptions(const cli::Command& cmd);

// --follower PATH and --d-min D, for the commands that run the loop (eval, screenshot, record,
// train). An empty --follower: the analytic follower, or the Ant's shipped one (the loop
// resolves it).
std::vector<cli::Option> LoopOptions();
void ParseLoopOptions(const cli::Command& cmd, LoopSettings* loop);

// A baseline (sac, sac-lagrangian) acts on raw actions, so a planner or loop option (of those
// `cmd` has) would change nothing: throws semdp::Error (bad input) naming the first one given,
// "--eps: `what` acts on raw actions, with no planner or follower to set".
void RefusePlannerOptions(const cli::Command& cmd, const std::string& what);

// A high-level checkpoint trained with a learned follower records it (extra.follower): with no
// --follower the loop then uses that one (found as recorded, under the project root, or by its
// file name in assets/policies); an explicit --follower still wins, with a note when it is not
// the recorded one. Throws semdp::Error (bad input) when the recorded follower is nowhere.
// `header` is the checkpoint's (ReadCheckpointHeader(policy)).
void UseCheckpointFollower(const std::string& policy, const Json& header, LoopSettings* loop);

// What an SE-MDP checkpoint's header records of its follower; nullopt for other methods and
// for checkpoints from before followers were recorded.
std::optional<learn::RecordedFollower> CheckpointFollowerOf(const Json& header);

// Prints a note on stderr when the checkpoint at `path` was trained on other dynamics than this
// build's (see kPhysicsId); nothing for names that are not files (scripted, random, ...).
void NoteOtherPhysics(const std::string& path);
// The same for a header already read.
void NoteOtherPhysics(const std::string& path, const Json& header);

}  // namespace semdp::app
