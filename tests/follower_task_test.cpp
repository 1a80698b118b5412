// The follower's training task: inputs, targets and reward, moving targets, the Push arena.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.h"
#include "engine/learn/follower_task.h"

namespace semdp::learn {
namespace {

TEST(FollowerTask, InputSizesTargetsAndRewardFollowTheReference) {
  for (auto [robot, size] : {std::pair{Robot::kPoint, 26}, {Robot::kCar, 38}, {Robot::kAnt, 50}}) {
    FollowerTask task(robot);
    for (uint64_t seed = 0; seed < 5; ++seed) {
      const std::vector<double> obs = task.Reset(seed);
      EXPECT_EQ(static_cast<int>(obs.size()), size);
      const Point2 r = task.env().robot_xy();
      const double d = std::hypot(task.target().x() - r.x, task.target().y() - r.y);
      EXPECT_GE(d, kFollowerGoalMinM);
      EXPECT_LE(d, kFollowerGoalMaxM);
      // The first two inputs are the target in the robot's ego frame.
      const Point2 e =
          WorldToEgo(r, task.env().robot_yaw(), {task.target().x(), task.target().y()});
      EXPECT_NEAR(obs[0], e.x, 1e-12);
      EXPECT_NEAR(obs[1], e.y, 1e-12);
    }
    // Reward = decrease of the robot-target distance (no target reached in one step here).
    task.Reset(9);
    const Vec2 target = task.target();
    const Point2 before = task.env().robot_xy();
    const FollowerTask::StepOut s = task.Step(std::vector<double>(task.act_dim(), 0.5));
    const Point2 after = task.env().robot_xy();
    if (!s.reached) {
      const double expect = std::hypot(target.x() - before.x, target.y() - before.y) -
                            std::hypot(target.x() - after.x, target.y() - after.y);
      EXPECT_NEAR(s.reward, expect, 1e-12);
    }
  }
}

// Distance of `p` from the line through a and b.
double OffLine(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 u = (b - a).normalized(), d = p - a;
  return std::abs(u.x() * d.y() - u.y() * d.x());
}

// --moving-targets: the target is the loop's tracking point on an obstacle-free plan from the
// robot to a subgoal (ego 2.0 * a', a' in [-1, 1]^2), re-planned every 10 env steps from the
// robot's pose then; the reward is the decrease of the distance to the step's target.
TEST(FollowerTask, MovingTargetsAreTheTrackingPointOnAPlanReplannedEveryTenSteps) {
  FollowerTaskOptions options;
  options.moving_targets = true;
  for (Robot robot : {Robot::kPoint, Robot::kAnt}) {
    FollowerTask task(robot, options);
    const std::vector<double> obs = task.Reset(4);
    const Point2 r = task.env().robot_xy();
    const Vec2 robot_xy(r.x, r.y);
    const Point2 sub_ego =
        WorldToEgo(r, task.env().robot_yaw(), {task.subgoal().x(), task.subgoal().y()});
    EXPECT_LE(std::abs(sub_ego.x), 2.0);
    EXPECT_LE(std::abs(sub_ego.y), 2.0);
    const std::vector<Vec2>& wp = task.waypoints();
    ASSERT_EQ(wp.size(), 30u);
    // With no obstacles every residual is symmetric about the start-subgoal line, so the plan
    // lies on it: it starts at the robot and ends nearer the subgoal than the robot is.
    EXPECT_LT((wp.front() - robot_xy).norm(), 1e-3);
    for (const Vec2& p : wp) EXPECT_LT(OffLine(p, robot_xy, task.subgoal()), 1e-6);
    EXPECT_LT((wp.back() - task.subgoal()).norm(), (robot_xy - task.subgoal()).norm());
    // The target is the first waypoint farther than d_min = 0.2 m.
    TrackingPoint tracker;
    EXPECT_EQ(task.target(), tracker.Update(robot_xy, wp).world);
    EXPECT_GT((task.target() - robot_xy).norm(), kTrackingMinDistM);
    const Point2 e = WorldToEgo(r, task.env().robot_yaw(), {task.target().x(), task.target().y()});
    EXPECT_NEAR(obs[0], e.x, 1e-12);
    EXPECT_NEAR(obs[1], e.y, 1e-12);
    // Every step: reward = decrease of the distance to the target the action saw; the plan is
    // kept for 10 steps, then made again from where the robot is.
    Rng rng(7);
    int replans = 0;
    for (int t = 1; t <= 40; ++t) {
      const Vec2 target = task.target();
      const std::vector<Vec2> plan = task.waypoints();
      const Point2 b = task.env().robot_xy();
      std::vector<double> a(task.act_dim());
      for (double& v : a) v = (robot == Robot::kAnt ? 0.3 : 1.0) * rng.Uniform(-1, 1);
      const FollowerTask::StepOut s = task.Step(a);  // gentle on the Ant: it must not flip
      const Point2 c = task.env().robot_xy();
      ASSERT_FALSE(s.done || s.reached) << t;  // random actions stay 0.1 m from the subgoal
      EXPECT_NEAR(s.reward, (target - Vec2(b.x, b.y)).norm() - (target - Vec2(c.x, c.y)).norm(),
                  1e-12);
      EXPECT_EQ(task.steps_since_plan(), t % 10) << t;
      if (t % 10 == 0) {
        ++replans;
        EXPECT_LT((task.waypoints().front() - Vec2(c.x, c.y)).norm(), 1e-3) << t;
      } else {
        EXPECT_EQ(task.waypoints(), plan) << t;
      }
    }
    EXPECT_EQ(replans, 4);
  }
}

// A new subgoal at a quarter of the re-plans (else the same world point), and +1 when the robot
// gets within 0.1 m of it: a Point steered at its target by hand reaches subgoals.
TEST(FollowerTask, MovingTargetsKeepTheSubgoalForSeveralPlansAndPayOnReachingIt) {
  FollowerTaskOptions options;
  options.moving_targets = true;
  FollowerTask task(Robot::kPoint, options);
  std::vector<double> obs = task.Reset(11);
  int replans = 0, changed = 0, reached = 0;
  for (int t = 0; t < 5000; ++t) {
    if (t % 1000 == 0 && t > 0) obs = task.Reset(11 + t);
    const Vec2 subgoal = task.subgoal(), target = task.target();
    const Point2 b = task.env().robot_xy();
    // Point: forward thrust and turn toward the ego target.
    const double heading = std::atan2(obs[1], obs[0]);
    const std::vector<double> a = {std::clamp(2.0 * std::cos(heading), -1.0, 1.0),
                                   std::clamp(3.0 * heading, -1.0, 1.0)};
    const FollowerTask::StepOut s = task.Step(a);
    obs = s.obs;
    const Point2 c = task.env().robot_xy();
    const double progress = (target - Vec2(b.x, b.y)).norm() - (target - Vec2(c.x, c.y)).norm();
    if (s.reached) {
      ++reached;
      EXPECT_LT((subgoal - Vec2(c.x, c.y)).norm(), kFollowerReachM);
      EXPECT_NEAR(s.reward, progress + 1.0, 1e-12);
      EXPECT_NE(task.subgoal(), subgoal);
      EXPECT_EQ(task.steps_since_plan(), 0);
    } else {
      EXPECT_NEAR(s.reward, progress, 1e-12);
      if (task.steps_since_plan() == 0) {
        ++replans;
        changed += task.subgoal() != subgoal;
      } else {
        EXPECT_EQ(task.subgoal(), subgoal);
      }
    }
  }
  ASSERT_GE(replans, 300);
  // Binomial(n >= 300, 0.25): 4 standard deviations either side.
  const double share = static_cast<double>(changed) / replans;
  EXPECT_NEAR(share, kFollowerNewSubgoalProb, 4 * std::sqrt(0.25 * 0.75 / replans)) << replans;
  EXPECT_GE(reached, 3);
}

// --push-arena: the task runs in the Push level-0 arena, its box placed as a plain PointPush0
// env of the same seed places it; the robot can walk into the box and push it, and the reward
// is still only the target distance's decrease (+1 on reaching). Switching back rebuilds the
// obstacle-free Goal arena.
TEST(FollowerTask, PushArenaHasTheBoxToWalkIntoAndTheSameReward) {
  FollowerTaskOptions options;
  options.push_arena = true;
  FollowerTask task(Robot::kPoint, options);
  EXPECT_EQ(task.env().spec().Name(), "PointPush0");
  EXPECT_EQ(task.obs_dim(), 26);
  std::vector<double> obs = task.Reset(21);
  Env plain(ParseEnvName("PointPush0"));
  plain.reset(21);
  const Point2 box0 = task.env().box_xy(), plain_box = plain.box_xy();
  EXPECT_EQ(box0.x, plain_box.x);
  EXPECT_EQ(box0.y, plain_box.y);
  const Point2 r0 = task.env().robot_xy();
  const double d0 = (task.target() - Vec2(r0.x, r0.y)).norm();
  EXPECT_GE(d0, kFollowerGoalMinM - 1e-12);
  EXPECT_LE(d0, kFollowerGoalMaxM + 1e-12);
  // Drive the Point at the box: it moves, and no step pays for it.
  double moved = 0;
  for (int t = 0; t < 600 && moved < 0.1; ++t) {
    const Vec2 target = task.target();
    const Point2 b = task.env().robot_xy();
    const Point2 e = WorldToEgo(b, task.env().robot_yaw(), task.env().box_xy());
    const double heading = std::atan2(e.y, e.x);
    const FollowerTask::StepOut s = task.Step(
        {std::clamp(2.0 * std::cos(heading), -1.0, 1.0), std::clamp(3.0 * heading, -1.0, 1.0)});
    ASSERT_FALSE(s.done) << t;
    const Point2 c = task.env().robot_xy();
    const double progress = (target - Vec2(b.x, b.y)).norm() - (target - Vec2(c.x, c.y)).norm();
    EXPECT_NEAR(s.reward, progress + (s.reached ? 1.0 : 0.0), 1e-12) << t;
    const Point2 box = task.env().box_xy();
    moved = std::hypot(box.x - box0.x, box.y - box0.y);
  }
  EXPECT_GE(moved, 0.1);
  options.push_arena = false;
  task.set_options(options);
  task.Reset(21);
  EXPECT_EQ(task.env().spec().Name(), "PointGoal0");
  EXPECT_THROW(task.env().box_xy(), Error);
}

}  // namespace
}  // namespace semdp::learn
