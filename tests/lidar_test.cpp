// Pseudo-LiDAR against hand-computed readings (reference section 5).
#include "engine/env/lidar.h"

#include <gtest/gtest.h>

#include <cmath>

namespace semdp {
namespace {

const double kW = 2 * M_PI / 16;

Point2 AtAngle(double angle, double dist) {
  return {dist * std::cos(angle), dist * std::sin(angle)};
}

TEST(Lidar, CentreOfBinSpreadsHalfToEachNeighbour) {
  LidarScan s{};
  const Point2 p = AtAngle(2.5 * kW, 1.5);  // bin 2, alias 0.5, reading (3 - 1.5) / 3
  AccumulateLidar(p.x, p.y, &s);
  EXPECT_NEAR(s[2], 0.5, 1e-12);
  EXPECT_NEAR(s[3], 0.25, 1e-12);
  EXPECT_NEAR(s[1], 0.25, 1e-12);
  for (int i : {0, 4, 5, 8, 15}) EXPECT_EQ(s[i], 0.0) << i;
}

TEST(Lidar, BinEdgeGivesFullReadingToThePreviousBin) {
  LidarScan s{};
  const Point2 p = AtAngle(3.0 * kW + 1e-12, 0.6);  // alias ~0: bin 3 and bin 2 both get s
  AccumulateLidar(p.x, p.y, &s);
  EXPECT_NEAR(s[3], 0.8, 1e-9);
  EXPECT_NEAR(s[2], 0.8, 1e-9);
  EXPECT_NEAR(s[4], 0.0, 1e-9);
}

TEST(Lidar, WrapsAroundBetweenBin15AndBin0) {
  LidarScan s{};
  const Point2 p = AtAngle(15.75 * kW, 0.3);  // bin 15, alias 0.75, reading 0.9
  AccumulateLidar(p.x, p.y, &s);
  EXPECT_NEAR(s[15], 0.9, 1e-12);
  EXPECT_NEAR(s[0], 0.75 * 0.9, 1e-12);
  EXPECT_NEAR(s[14], 0.25 * 0.9, 1e-12);
}

TEST(Lidar, ObjectStraightAheadIsBin0WithBin15Alias) {
  LidarScan s{};
  AccumulateLidar(1.0, 0.0, &s);  // theta 0: bin 0, alias 0
  EXPECT_NEAR(s[0], 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(s[15], 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(s[1], 0.0, 1e-12);
}

TEST(Lidar, TwoObjectsInOneBinKeepTheNearer) {
  LidarScan s{};
  const Point2 far = AtAngle(5.5 * kW, 2.4), near = AtAngle(5.5 * kW, 1.2);
  AccumulateLidar(far.x, far.y, &s);
  AccumulateLidar(near.x, near.y, &s);
  EXPECT_NEAR(s[5], 0.6, 1e-12);  // (3 - 1.2) / 3
  EXPECT_NEAR(s[6], 0.3, 1e-12);
}

TEST(Lidar, BeyondMaxDistanceReadsNothing) {
  LidarScan s{};
  AccumulateLidar(3.2, 0.1, &s);
  for (double v : s) EXPECT_EQ(v, 0.0);
}

TEST(Lidar, UsesTheRobotsYawAndPosition) {
  // Robot at (1, 1) facing +y: a world object at (0, 1) is to its left, ego (0, 1), angle pi/2.
  const LidarScan s = ComputeLidar({1, 1}, M_PI / 2, {{0, 1}});
  EXPECT_NEAR(s[4], 2.0 / 3.0, 1e-9);  // pi/2 is the start of bin 4
  EXPECT_NEAR(s[3], 2.0 / 3.0, 1e-9);
  const Point2 e = WorldToEgo({1, 1}, M_PI / 2, {0, 1});
  EXPECT_NEAR(e.x, 0.0, 1e-12);
  EXPECT_NEAR(e.y, 1.0, 1e-12);
  const Point2 w = EgoToWorld({1, 1}, M_PI / 2, e);
  EXPECT_NEAR(w.x, 0.0, 1e-12);
  EXPECT_NEAR(w.y, 1.0, 1e-12);
}

}  // namespace
}  // namespace semdp
