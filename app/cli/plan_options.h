// The planner options shared by `plan`, `bench plan` and the rendering commands.
#pragma once

#include <string>
#include <vector>

#include "app/cli/cli.h"
#include "engine/loop/semdp_runner.h"
#include "engine/loop/tracking_point.h"
#include "engine/planner/obstacle_points.h"
#include "engine/planner/planner.h"

namespace semdp::app {

struct PlannerChoice {
  SolverKind solver = SolverKind::kLm;
  PlannerSettings settings;
  ObstacleSource obstacles = ObstacleSource::kLidar;
  double eps_m = 0.5;
  int waypoints = 30;
  std::string follower_path;                       // --follower (loop commands only)
  double tracking_min_dist_m = kTrackingMinDistM;  // --d-min (loop commands only)
};

std::vector<cli::Option> PlannerOptions();
PlannerChoice ParsePlannerOptions(const cli::Command& cmd);

// --follower PATH and --d-min D, for the commands that run the loop (eval, screenshot, record,
// train). An empty --follower: the analytic follower, or the Ant's shipped one (the loop
// resolves it).
std::vector<cli::Option> LoopOptions();
void ParseLoopOptions(const cli::Command& cmd, PlannerChoice* choice);

// A high-level checkpoint trained with a learned follower records it (extra.follower): with no
// --follower the loop then uses that one (found as recorded, under the project root, or by its
// file name in assets/policies); an explicit --follower still wins, with a note when it is not
// the recorded one. Throws semdp::Error (bad input) when the recorded follower is nowhere.
void UseCheckpointFollower(const std::string& policy, PlannerChoice* choice);

// Prints a note on stderr when the checkpoint at `path` was trained on other dynamics than this
// build's (see kPhysicsId); nothing for names that are not files (scripted, random, ...).
void NoteOtherPhysics(const std::string& path);

// The loop's settings for these choices, with learned followers loadable. The one bridge from
// options to the loop's configuration (LoopSettings), used by every command and the viewer.
LoopSettings LoopSettingsFrom(const PlannerChoice& c);

}  // namespace semdp::app
