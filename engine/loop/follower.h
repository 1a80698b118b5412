// Followers: turn a tracking target into the robot's action. The Mass follower is the
// authors' proportional rule; Point and Car get analytic heading-and-speed controllers so
// they run without a trained policy (the learned followers of the paper plug in behind the
// same interface).
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/env/env.h"
#include "engine/loop/tracking_point.h"

namespace semdp {

struct FollowerGains {
  double mass_far = 8.0;     // Mass: gain on the ego vector to the target
  double mass_last = 3.0;    // ... when the target is the plan's last waypoint
  double speed_per_m = 1.2;  // Point/Car: speed per metre to the plan's last waypoint
  double max_speed = 0.6;    // Point/Car: cruising speed along the plan, m/s
  double speed_gain = 8.0;   // Point/Car: forward command per m/s of speed error
  double turn = 2.0;         // Point/Car: turn command per radian of heading error
};

class Follower {
 public:
  virtual ~Follower() = default;
  virtual std::string name() const = 0;
  // The action for `env`'s current state; entries within the control range.
  virtual std::vector<double> Act(const Env& env, const TrackingTarget& target) = 0;
};

// Makes a learned follower from a checkpoint file. The loop cannot (learning sits above it in
// the layering): whoever configures a loop passes learn::LoadLearnedFollower in LoopSettings.
using FollowerLoader =
    std::function<std::unique_ptr<Follower>(const std::string& path, Robot robot)>;

// The follower shipped for `robot` in `policies_dir` ("Point-follower-*.bin", the first by
// name), or "".
std::string ShippedFollowerPath(Robot robot, const std::string& policies_dir);

// Throws semdp::Error (bad input) for the Ant, which needs a learned follower.
std::unique_ptr<Follower> MakeAnalyticFollower(Robot robot, const FollowerGains& gains = {});

// The target in the robot's ego frame (yaw only).
Vec2 TargetEgo(const Env& env, const Vec2& target_world);

}  // namespace semdp
