#include "engine/env/lidar.h"

#include <algorithm>
#include <cmath>

namespace semdp {

void AccumulateLidar(double ego_x, double ego_y, LidarScan* scan) {
  const double d = std::hypot(ego_x, ego_y);
  double theta = std::atan2(ego_y, ego_x);
  if (theta < 0) theta += 2.0 * M_PI;
  const double s = std::max(0.0, kLidarMaxDistM - d) / kLidarMaxDistM;
  if (s <= 0.0) return;
  const double position = theta / kLidarBinWidthRad;
  int bin = static_cast<int>(std::floor(position));
  bin = std::clamp(bin, 0, kLidarBins - 1);  // theta == 2*pi after rounding lands in bin 15
  const double alias = position - bin;
  auto& r = *scan;
  r[bin] = std::max(r[bin], s);
  const int next = (bin + 1) % kLidarBins, prev = (bin + kLidarBins - 1) % kLidarBins;
  r[next] = std::max(r[next], alias * s);
  r[prev] = std::max(r[prev], (1.0 - alias) * s);
}

Point2 WorldToEgo(const Point2& robot, double yaw, const Point2& world) {
  const double dx = world.x - robot.x, dy = world.y - robot.y;
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * dx + s * dy, -s * dx + c * dy};
}

Point2 EgoToWorld(const Point2& robot, double yaw, const Point2& ego) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {robot.x + c * ego.x - s * ego.y, robot.y + s * ego.x + c * ego.y};
}

LidarScan ComputeLidar(const Point2& robot, double yaw, const std::vector<Point2>& objects) {
  LidarScan scan{};
  for (const Point2& o : objects) {
    const Point2 e = WorldToEgo(robot, yaw, o);
    AccumulateLidar(e.x, e.y, &scan);
  }
  return scan;
}

}  // namespace semdp
