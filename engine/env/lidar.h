// Pseudo-LiDAR (reference section 5): per object type, 16 bins counter-clockwise from the
// robot's +x axis, reading max(0, 3 - d) / 3, with the alias spread into both neighbour bins.
#pragma once

#include <array>
#include <vector>

namespace semdp {

constexpr int kLidarBins = 16;
constexpr double kLidarMaxDistM = 3.0;
constexpr double kLidarBinWidthRad = 2.0 * 3.14159265358979323846 / kLidarBins;

// Readings in [0, 1] per bin; bin 0 starts at the robot's +x axis.
using LidarScan = std::array<double, kLidarBins>;

// Adds one object at ego-frame (x, y) metres to the scan (max with the current readings).
void AccumulateLidar(double ego_x, double ego_y, LidarScan* scan);

struct Point2 {
  double x = 0, y = 0;
};

// World-frame objects seen from a robot at `robot` with heading `yaw_rad` (yaw-only ego frame).
LidarScan ComputeLidar(const Point2& robot, double yaw_rad, const std::vector<Point2>& objects);

// World (x, y) -> ego frame of a robot at `robot` with heading yaw, and back.
Point2 WorldToEgo(const Point2& robot, double yaw_rad, const Point2& world);
Point2 EgoToWorld(const Point2& robot, double yaw_rad, const Point2& ego);

}  // namespace semdp
