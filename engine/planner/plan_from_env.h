// Builds the planner's problem from an environment's current state.
#pragma once

#include "engine/env/env.h"
#include "engine/planner/obstacle_points.h"
#include "engine/planner/plan_problem.h"

namespace semdp {

// The policy's subgoal range per ego axis (2.0 * a', a' in [-1, 1]).
constexpr double kSubgoalRangeM = 2.0;

// Start = the robot's pose now, obstacles from `source`. `points` (optional) receives the
// obstacle points with their LiDAR annotations, in the problem's order.
PlanProblem MakePlanProblem(const Env& env, const Vec2& subgoal_ego, ObstacleSource source,
                            double eps_m, int waypoints,
                            std::vector<ObstaclePoint>* points = nullptr);

}  // namespace semdp
