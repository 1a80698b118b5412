// The goal-reaching task the learned followers are trained on (reference section 3): the
// robot's level-0 Goal arena with no hazards, a target drawn 0.2-0.57 m from the robot (d_min to
// 2 d_min + margin), reward = decrease of the robot-target distance (eq. 6) + 1 when the target
// is reached, then a new target. "Reached" is within kFollowerReachM: the spec leaves the radius
// open; 0.1 m is half of d_min, so a reached target is well inside the tracking distance.
#pragma once
#include <memory>
#include <vector>

#include "engine/env/env.h"
#include "engine/planner/plan_problem.h"

namespace semdp::learn {

constexpr double kFollowerGoalMinM = 0.2, kFollowerGoalMaxM = 0.57;
constexpr double kFollowerReachM = 0.1;

// The follower's input for a world-frame target: ego target xy, accelerometer, velocimeter,
// gyro, magnetometer, [Car: rear ball angular velocity 3, its orientation as a 3x3 matrix 9],
// [Ant: 8 hinge velocities, 8 hinge angles as sin/cos pairs], robot position 3, rotation 9.
// Sizes: Point 26, Car 38, Ant 50 (Mass has no learned follower: 26 as for the Point).
std::vector<double> FollowerInput(const Env& env, const Vec2& target_world);
int FollowerInputSize(Robot robot);

class FollowerTask {
 public:
  // flip_penalty: subtracted from the reward of the step on which the Ant flips (0: the
  // reference's reward; not part of it, an option for a follower that falls less).
  explicit FollowerTask(Robot robot, double flip_penalty = 0);
  std::vector<double> Reset(uint64_t seed);
  struct StepOut {
    std::vector<double> obs;
    double reward = 0;
    bool done = false, reached = false;
    bool flipped = false;  // the Ant fell over: done, and a true end of the episode
  };
  StepOut Step(const std::vector<double>& action);
  int obs_dim() const { return FollowerInputSize(robot_); }
  int act_dim() const { return env_->action_dim(); }
  Env& env() { return *env_; }
  // A resumed run takes the penalty its checkpoint records (the task exists before it is read).
  void set_flip_penalty(double flip_penalty) { flip_penalty_ = flip_penalty; }
  Vec2 target() const { return target_; }

 private:
  void NewTarget();
  double Distance() const;
  Robot robot_;
  double flip_penalty_ = 0;
  std::unique_ptr<Env> env_;
  Rng rng_;
  Vec2 target_ = Vec2::Zero();
  double last_dist_ = 0;
};

}  // namespace semdp::learn
