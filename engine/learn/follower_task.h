// The goal-reaching task the learned followers are trained on (reference section 3): the
// robot's level-0 Goal arena with no hazards, a target drawn 0.2-0.57 m from the robot (d_min to
// 2 d_min + margin), reward = decrease of the robot-target distance (eq. 6) + 1 when the target
// is reached, then a new target. "Reached" is within kFollowerReachM: the spec leaves the radius
// open; 0.1 m is half of d_min, so a reached target is well inside the tracking distance.
//
// An option not in the reference (moving targets) trains on what the loop gives the follower
// instead: the tracking point walking along an obstacle-free plan to a subgoal, re-planned every
// k env steps as the SE-MDP does. Another (push arena) trains beside the Push arena's box.
#pragma once
#include <memory>
#include <vector>

#include "engine/env/env.h"
#include "engine/loop/tracking_point.h"
#include "engine/planner/planner.h"

namespace semdp::learn {

constexpr double kFollowerGoalMinM = 0.2, kFollowerGoalMaxM = 0.57;
constexpr double kFollowerReachM = 0.1;
// Moving targets: a plan every kFollowerReplanSteps env steps (the loop's k); at each re-plan a
// new subgoal with probability kFollowerNewSubgoalProb, else the same world point again, since a
// trained high-level policy keeps heading one way for several steps (mean hold: 4 plans).
constexpr int kFollowerReplanSteps = 10;
constexpr double kFollowerNewSubgoalProb = 0.25;

// The follower's input for a world-frame target: ego target xy, accelerometer, velocimeter,
// gyro, magnetometer, [Car: rear ball angular velocity 3, its orientation as a 3x3 matrix 9],
// [Ant: 8 hinge velocities, 8 hinge angles as sin/cos pairs], robot position 3, rotation 9.
// Sizes: Point 26, Car 38, Ant 50 (Mass has no learned follower: 26 as for the Point).
std::vector<double> FollowerInput(const Env& env, const Vec2& target_world);
int FollowerInputSize(Robot robot);
// The arena a follower task runs in. A follower's checkpoint names its robot's Goal0 arena
// whatever the task's arena was (that is recorded beside it), so the loop loads any follower.
EnvSpec FollowerArenaSpec(Robot robot, bool push_arena = false);

struct FollowerTaskOptions {
  // Subtracted from the reward of the step on which the Ant flips (0: the reference's reward;
  // not part of it, an option for a follower that falls less).
  double flip_penalty = 0;
  // false: the reference's fixed targets. true: the target is the loop's tracking point (d_min
  // 0.2 m) on a plan to a subgoal drawn as the loop's random high-level actions are (ego
  // 2.0 * a', a' uniform in [-1, 1]^2); reward = decrease of the distance to the step's target,
  // + 1 when the subgoal is within kFollowerReachM (then a new subgoal and plan).
  bool moving_targets = false;
  // false: the reference's obstacle-free Goal level-0 arena. true: the Push level-0 arena with
  // its box (0.2 m half-size, placed as Safety Gym places it), as the SEMDP authors' fork can
  // train the goal-reaching policy (engine.py: push_w_goal_reward). The box is only something
  // to walk into and push: targets and reward stay as above.
  bool push_arena = false;
};
bool ValidFollowerTaskOptions(const FollowerTaskOptions& options);  // penalty finite, >= 0

class FollowerTask {
 public:
  explicit FollowerTask(Robot robot, const FollowerTaskOptions& options = {});
  std::vector<double> Reset(uint64_t seed);
  struct StepOut {
    std::vector<double> obs;
    double reward = 0;
    bool done = false, reached = false;  // reached: the target (moving: the subgoal)
    bool flipped = false;                // the Ant fell over: done, and a true end of the episode
  };
  StepOut Step(const std::vector<double>& action);
  int obs_dim() const { return FollowerInputSize(robot_); }
  int act_dim() const { return env_->action_dim(); }
  Env& env() { return *env_; }
  const Env& env() const { return *env_; }
  const FollowerTaskOptions& options() const { return options_; }
  // A resumed run takes the options its checkpoint records (the task exists before it is read);
  // they hold from the next Reset (a changed arena is built anew).
  void set_options(const FollowerTaskOptions& options);
  Vec2 target() const { return target_; }
  // Moving targets only (empty / zero otherwise): the current plan and its subgoal, world frame.
  const std::vector<Vec2>& waypoints() const { return waypoints_; }
  Vec2 subgoal() const { return subgoal_; }
  int steps_since_plan() const { return steps_since_plan_; }

 private:
  void NewTarget();
  void NewSubgoal();
  void Replan();
  void AimAtTrackingPoint();
  double Distance() const;
  Robot robot_;
  FollowerTaskOptions options_;
  std::unique_ptr<Env> env_;
  Rng rng_;
  Vec2 target_ = Vec2::Zero();
  double last_dist_ = 0;
  // Moving targets.
  std::unique_ptr<Planner> planner_;
  PlannerSettings plan_settings_;
  TrackingPoint tracker_;
  std::vector<Vec2> waypoints_;
  Vec2 subgoal_ = Vec2::Zero();
  int steps_since_plan_ = 0;
};

}  // namespace semdp::learn
