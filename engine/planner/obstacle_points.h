// Obstacle points for the planner (reference section 5): from the pseudo-LiDAR readings of the
// obstacle types (every bin with a reading gives a point, alias bins included) or from the
// true object positions. Hazards and pillars are obstacles; vases too where touching them
// costs (Goal2). The box is never an obstacle.
#pragma once

#include <string>
#include <vector>

#include "engine/env/env.h"
#include "engine/env/lidar.h"
#include "engine/planner/plan_problem.h"

namespace semdp {

enum class ObstacleSource { kLidar, kTruth };
const char* ObstacleSourceName(ObstacleSource source);
ObstacleSource ParseObstacleSource(const std::string& name);  // lidar|truth

struct ObstaclePoint {
  Vec2 ego = Vec2::Zero();  // metres, ego frame
  ObjectType type = ObjectType::kHazard;
  int bin = -1;        // LiDAR bin, -1 for ground truth
  bool alias = false;  // LiDAR: weaker than a neighbour bin, so likely an alias echo
};

// Points from one scan: bin i with reading r > 0 -> angle (i + 0.5) * width, range (1 - r) * 3.
std::vector<ObstaclePoint> ObstaclesFromScan(const LidarScan& scan, ObjectType type);

// Obstacle types of an environment for the planner.
std::vector<ObjectType> PlannerObstacleTypes(const TaskConfig& config);

std::vector<ObstaclePoint> CollectObstacles(const Env& env, ObstacleSource source);
std::vector<Vec2> ObstaclePositions(const std::vector<ObstaclePoint>& points);

}  // namespace semdp
