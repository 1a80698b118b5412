// The follower's tracking point (reference section 3): an index into the plan's waypoints that
// only moves forward, so the robot chases the first waypoint at least d_min away.
#pragma once
#include <vector>

#include "engine/planner/plan_problem.h"

namespace semdp {

constexpr double kTrackingMinDistM = 0.2;  // d_min

struct TrackingTarget {
  Vec2 world = Vec2::Zero();  // the waypoint to drive to
  int waypoint = 0;           // its index
  bool last = false;          // no waypoint was farther than d_min: the end of the plan
};

class TrackingPoint {
 public:
  explicit TrackingPoint(double min_dist_m = kTrackingMinDistM) : min_dist_m_(min_dist_m) {}
  void Reset() { index_ = 0; }  // on each new plan
  int index() const { return index_; }
  void set_index(int i) { index_ = i; }
  double min_dist_m() const { return min_dist_m_; }
  void set_min_dist_m(double d) { min_dist_m_ = d; }
  // Precondition: at least 2 waypoints (world frame). Advances the index.
  TrackingTarget Update(const Vec2& robot_world, const std::vector<Vec2>& waypoints_world);

 private:
  double min_dist_m_;
  int index_ = 0;
};

}  // namespace semdp
