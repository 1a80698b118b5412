#include "engine/planner/obstacle_points.h"

#include <cmath>

#include "engine/core/error.h"

namespace semdp {

const char* ObstacleSourceName(ObstacleSource s) {
  return s == ObstacleSource::kLidar ? "lidar" : "truth";
}

ObstacleSource ParseObstacleSource(const std::string& name) {
  if (name == "lidar") return ObstacleSource::kLidar;
  if (name == "truth") return ObstacleSource::kTruth;
  ThrowBadInput("unknown obstacle source '" + name + "' (valid: lidar, truth)");
}

std::vector<ObstaclePoint> ObstaclesFromScan(const LidarScan& scan, ObjectType type) {
  std::vector<ObstaclePoint> out;
  for (int i = 0; i < kLidarBins; ++i) {
    const double r = scan[i];
    if (r <= 0) continue;
    const double angle = (i + 0.5) * kLidarBinWidthRad, range = (1.0 - r) * kLidarMaxDistM;
    ObstaclePoint p;
    p.ego = Vec2(range * std::cos(angle), range * std::sin(angle));
    p.type = type;
    p.bin = i;
    p.alias = r < scan[(i + 1) % kLidarBins] || r < scan[(i + kLidarBins - 1) % kLidarBins];
    out.push_back(p);
  }
  return out;
}

std::vector<ObjectType> PlannerObstacleTypes(const TaskConfig& c) {
  std::vector<ObjectType> types;
  if (c.hazards > 0) types.push_back(ObjectType::kHazard);
  if (c.pillars > 0) types.push_back(ObjectType::kPillar);
  if (c.vases > 0 && c.vase_contact_costs) types.push_back(ObjectType::kVase);
  return types;
}

std::vector<ObstaclePoint> CollectObstacles(const Env& env, ObstacleSource source) {
  std::vector<ObstaclePoint> out;
  for (ObjectType type : PlannerObstacleTypes(env.config())) {
    if (source == ObstacleSource::kLidar) {
      const std::vector<ObstaclePoint> pts = ObstaclesFromScan(env.lidar(type), type);
      out.insert(out.end(), pts.begin(), pts.end());
    } else {
      for (const Point2& w : env.positions(type)) {
        const Point2 e = WorldToEgo(env.robot_xy(), env.robot_yaw(), w);
        ObstaclePoint p;
        p.ego = Vec2(e.x, e.y);
        p.type = type;
        out.push_back(p);
      }
    }
  }
  return out;
}

std::vector<Vec2> ObstaclePositions(const std::vector<ObstaclePoint>& points) {
  std::vector<Vec2> out;
  out.reserve(points.size());
  for (const ObstaclePoint& p : points) out.push_back(p.ego);
  return out;
}

}  // namespace semdp
