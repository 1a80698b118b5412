// The SE-MDP loop: the tracking-point rule on hand-worked cases, followers that reach a target,
// a plan every k env steps, and determinism for a seed.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.h"
#include "engine/loop/follower.h"
#include "engine/loop/frame_record.h"
#include "engine/loop/semdp_runner.h"
#include "engine/loop/subgoal_policy.h"
#include "engine/loop/tracking_point.h"
#include "engine/planner/plan_from_env.h"

namespace semdp {
namespace {

std::vector<Vec2> LineWaypoints() {  // x = 0, 0.1, ..., 1.0 on the x axis
  std::vector<Vec2> w;
  for (int i = 0; i <= 10; ++i) w.emplace_back(0.1 * i, 0.0);
  return w;
}

TEST(TrackingPoint, FollowsTheRuleOnHandWorkedCases) {
  const std::vector<Vec2> w = LineWaypoints();
  TrackingPoint tp;  // d_min = 0.2
  // From the start: waypoints 0..2 are within 0.2 m (0.2 is not farther), 3 is the first beyond.
  TrackingTarget t = tp.Update({0.0, 0.0}, w);
  EXPECT_EQ(t.waypoint, 3);
  EXPECT_FALSE(t.last);
  EXPECT_EQ(tp.index(), 2);
  // At x = 0.25 the scan starts at 2: 2, 3 and 4 are within 0.2 m, 5 is 0.25 away.
  t = tp.Update({0.25, 0.0}, w);
  EXPECT_EQ(t.waypoint, 5);
  EXPECT_EQ(tp.index(), 4);
  // Near the end nothing from the index on is farther: target the last, index N - 2.
  t = tp.Update({0.85, 0.0}, w);  // scan from 4: waypoint 4 is 0.45 behind, farther than d_min
  EXPECT_EQ(t.waypoint, 4);
  EXPECT_EQ(tp.index(), 3);
  TrackingPoint end;
  for (int i = 0; i < 4; ++i) end.Update({0.1 * (2 * i + 1), 0.0}, w);
  t = end.Update({1.0, 0.0}, w);
  EXPECT_TRUE(t.last);
  EXPECT_EQ(t.waypoint, 10);
  EXPECT_EQ(end.index(), 9);
  // A new plan starts over.
  end.Reset();
  EXPECT_EQ(end.index(), 0);
  EXPECT_THROW(tp.Update({0, 0}, {Vec2(0, 0)}), Error);
}

// Drives a robot to a fixed world target in an empty arena with the analytic follower.
double DistanceAfterFollowing(const std::string& env_name, const Vec2& target_ego, int steps) {
  Env env(ParseEnvName(env_name));
  env.reset(5);
  const Point2 r = env.robot_xy();
  const Point2 tw = EgoToWorld(r, env.robot_yaw(), {target_ego.x(), target_ego.y()});
  std::unique_ptr<Follower> f = MakeAnalyticFollower(env.spec().robot);
  TrackingTarget t{Vec2(tw.x, tw.y), 29, true};
  for (int i = 0; i < steps && !env.done(); ++i) {
    const std::vector<double> a = f->Act(env, t);
    for (double v : a) EXPECT_LE(std::fabs(v), 1.0);
    env.step(a);
  }
  const Point2 end = env.robot_xy();
  return std::hypot(end.x - tw.x, end.y - tw.y);
}

// As the plan's last waypoint, a target behind-left and one ahead-right are reached and held:
// within 0.25 m after 400 steps (d_min is 0.2; the Point, with undamped sideways drift, settles
// into a small circle rather than a point).
TEST(Follower, AnalyticFollowersReachATargetBehindAndBeside) {
  for (const std::string env : {"PointGoal0", "CarGoal0", "MassGoal0"}) {
    EXPECT_LT(DistanceAfterFollowing(env, {-0.8, 0.9}, 400), 0.25) << env;
    EXPECT_LT(DistanceAfterFollowing(env, {1.2, -0.3}, 400), 0.25) << env;
  }
  EXPECT_THROW(MakeAnalyticFollower(Robot::kAnt), Error);
}

TEST(SemdpRunner, PlansEveryTenStepsAndTracksThePlan) {
  Env env(ParseEnvName("PointGoal1"));
  ScriptedSubgoalPolicy policy;
  SemdpRunner runner(&env, &policy);
  runner.Reset(7);
  for (int i = 0; i < 35; ++i) {
    const LoopStep& s = runner.Step();
    EXPECT_EQ(s.planned, i % kEnvStepsPerHighStep == 0) << i;
    ASSERT_TRUE(runner.has_plan());
    EXPECT_EQ(runner.plan().waypoints_world.size(), 30u);
  }
  EXPECT_EQ(runner.plans(), 4);
  EXPECT_EQ(runner.path().size(), 35u);
  // The subgoal is the scripted one: 2 a', pointing at the goal.
  const Point2 g = env.goal_xy();
  const Point2 ge = WorldToEgo({runner.problem().start_world.x_m, runner.problem().start_world.y_m},
                               runner.problem().start_world.yaw_rad, g);
  const Vec2 sg = runner.subgoal_ego();
  EXPECT_GT(sg.dot(Vec2(ge.x, ge.y)), 0.0);
  EXPECT_LE(std::fabs(sg.x()), kSubgoalRangeM);
  EXPECT_LE(std::fabs(sg.y()), kSubgoalRangeM);
}

TEST(SemdpRunner, SameSeedGivesTheSameEpisode) {
  auto run = [](uint64_t seed) {
    Env env(ParseEnvName("CarPush2"));
    RandomSubgoalPolicy policy(0);
    SemdpRunner runner(&env, &policy);
    runner.Reset(seed);
    std::vector<double> trace;
    for (int i = 0; i < 60; ++i) {
      const LoopStep& s = runner.Step();
      trace.push_back(s.env.reward);
      trace.push_back(env.robot_xy().x);
      trace.push_back(runner.plan().clearance.min_m);
    }
    return trace;
  };
  EXPECT_EQ(run(11), run(11));
  EXPECT_NE(run(11), run(12));
}

TEST(SubgoalPolicy, UnknownNamesAreAClearError) {
  EXPECT_THROW(MakeSubgoalPolicy("sac", 0), Error);
  EXPECT_EQ(MakeSubgoalPolicy("random", 0)->name(), "random");
  EXPECT_EQ(MakeSubgoalPolicy("scripted", 0)->name(), "scripted");
}

}  // namespace
}  // namespace semdp

namespace semdp {
namespace {

TEST(FrameRecord, SidecarPathSwapsTheMp4EndingOnly) {
  EXPECT_EQ(SidecarPath("out/run.mp4"), "out/run.jsonl");
  EXPECT_EQ(SidecarPath("run.avi"), "run.avi.jsonl");
  EXPECT_EQ(SidecarPath("clip.mp4.mp4"), "clip.mp4.jsonl");
  EXPECT_EQ(SidecarPath(".mp4"), ".mp4.jsonl");  // no name before the ending
}

}  // namespace
}  // namespace semdp
