#include "engine/loop/tracking_point.h"

#include <algorithm>

#include "engine/core/error.h"

namespace semdp {

TrackingTarget TrackingPoint::Update(const Vec2& robot, const std::vector<Vec2>& waypoints) {
  const int n = static_cast<int>(waypoints.size());
  if (n < 2) ThrowBadInput("the tracking point needs at least 2 waypoints");
  for (int i = std::min(index_, n - 1); i < n; ++i) {
    if ((waypoints[i] - robot).norm() > min_dist_m_) {
      index_ = std::max(i - 1, 0);
      return {waypoints[i], i, false};
    }
  }
  index_ = n - 2;
  return {waypoints[n - 1], n - 1, true};
}

}  // namespace semdp
