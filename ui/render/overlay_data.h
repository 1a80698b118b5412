// The plain data the overlays draw, copied from the engine (SemdpRunner) once per frame, in
// world coordinates. The renderer never reaches into the engine beyond this record.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "engine/env/episode_end.h"
#include "engine/env/lidar.h"
#include "engine/env/task_config.h"
#include "engine/loop/episode_driver.h"
#include "engine/loop/semdp_runner.h"

namespace semdp::ui {

struct LidarRays {
  ObjectType type = ObjectType::kHazard;
  LidarScan scan{};
};

struct GhostPlan {
  double lambda = 0;
  std::vector<Vec2> waypoints_world;
  bool feasible = false;
};

struct ObstacleMark {
  Vec2 world = Vec2::Zero();
  bool alias = false;
};

struct OverlayData {
  Vec2 robot_world = Vec2::Zero();
  double robot_yaw_rad = 0;
  std::vector<LidarRays> lidar;
  std::vector<ObstacleMark> obstacles;
  double eps_m = 0.5;
  bool has_plan = false;
  Vec2 subgoal_world = Vec2::Zero();
  std::vector<Vec2> waypoints_world;
  std::vector<bool> waypoint_violates;  // closer than eps' to some obstacle point
  std::vector<GhostPlan> rounds;        // every lambda round of the last plan
  bool has_target = false;
  Vec2 target_world = Vec2::Zero();
  std::vector<Vec2> path_world;
  // Heads-up text. Without the loop (a baseline, an env stepped by hand) it has no plan lines.
  bool has_loop = true;
  std::string env_name, policy_name, solver_name, follower_name;
  int step = 0;
  double episode_reward = 0, episode_cost = 0;
  EpisodeEnd episode_end = EpisodeEnd::kNotEnded;  // whether and why the episode ended
  double plan_lambda = 0, plan_ms = 0, min_clearance_m = 0;
  int plan_rounds = 0;
  bool plan_feasible = false;
  bool planning = false;   // a newer plan is being made (the one shown is the last finished)
  double planning_ms = 0;  // for how long
  // Debugger selections (the viewer fills these; drawn whenever present).
  std::vector<Vec2> selected_iterate_world;  // an iterate picked in the lambda timeline
  bool has_pair = false;                     // a (waypoint, obstacle) pair hovered in the
  Vec2 pair_waypoint = Vec2::Zero(), pair_obstacle = Vec2::Zero();  // constraint matrix
  std::vector<GhostPlan> comparison;  // solver comparison: two plans of the frozen state
};

// Ego waypoints of a plan problem in world coordinates.
std::vector<Vec2> EgoPathToWorld(const PlanProblem& problem, const std::vector<Vec2>& ego);

OverlayData OverlayDataFrom(const SemdpRunner& runner, const std::string& policy_name);
// An environment without the loop (no plan, no follower): the robot, its LiDAR and the HUD.
OverlayData OverlayDataFromEnv(const Env& env, const std::string& policy_name);
// Whatever drives the episode, labelled as it labels itself: the loop's plan as above, or for
// a baseline on raw actions the robot, its LiDAR, its episode's reward and cost and its trail.
OverlayData OverlayDataFrom(const EpisodeDriver& driver);

}  // namespace semdp::ui
