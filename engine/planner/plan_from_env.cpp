#include "engine/planner/plan_from_env.h"

namespace semdp {

PlanProblem MakePlanProblem(const Env& env, const Vec2& subgoal_ego, ObstacleSource source,
                            double eps_m, int waypoints, std::vector<ObstaclePoint>* points) {
  PlanProblem p;
  const Point2 r = env.robot_xy();
  p.start_world = {r.x, r.y, env.robot_yaw()};
  p.subgoal = subgoal_ego;
  const std::vector<ObstaclePoint> obstacles = CollectObstacles(env, source);
  p.obstacles = ObstaclePositions(obstacles);
  p.eps_m = eps_m;
  p.waypoints = waypoints;
  if (points != nullptr) *points = obstacles;
  return p;
}

}  // namespace semdp
