// One line of a video's sidecar: what a frame of the SE-MDP loop shows, in numbers (what chose
// the actions: `method` "semdp", a baseline's "sac" or "sac-lagrangian", or null; step,
// reward, cost, lambda, rounds, clearance, plan time, subgoal, the robot's pose and up axis, the
// goal and box (null without one), the tracking target, the action and whether the Ant flipped).
// Shared by `semdp record` and the Python recorder so the two write the same file.
#pragma once
#include <string>

#include "engine/core/json.h"
#include "engine/loop/semdp_runner.h"

namespace semdp {

Json LoopFrameRecord(int frame, const SemdpRunner& runner);

// The same fields for an environment stepped without the loop (method null: the caller's
// actions; no plan: lambda, rounds, clearance and plan time are null; no target or action).
// `reward` and `cost` are the last step's.
Json EnvFrameRecord(int frame, const Env& env, double reward, double cost, double episode_reward,
                    double episode_cost);

// The sidecar of a video: FILE.mp4 -> FILE.jsonl, anything else -> NAME.jsonl.
std::string SidecarPath(const std::string& video_path);

}  // namespace semdp
