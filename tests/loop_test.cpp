// The SE-MDP loop: the tracking-point rule on hand-worked cases, followers that reach a target,
// a plan every k env steps, and determinism for a seed.
#include <gtest/gtest.h>

#include <algorithm>
#include <any>
#include <cmath>

#include "engine/core/error.h"
#include "engine/loop/episode_timeline.h"
#include "engine/loop/follower.h"
#include "engine/loop/frame_record.h"
#include "engine/loop/loop_controls.h"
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
  EXPECT_EQ(runner.path().size(), 35);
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

// A policy's own state, saved and restored, gives the same a' again. The scripted policy on an
// env that does not change sees a robot that has not moved: from its fourth call on it
// detours, at another angle each call.
TEST(SubgoalPolicy, ASavedStateGivesTheSameActionsAgain) {
  Env env(ParseEnvName("PointGoal1"));
  env.reset(1);
  ScriptedSubgoalPolicy scripted;
  scripted.Reset(1);
  HighAction a[3];
  for (HighAction& x : a) x = scripted.Act(env);
  EXPECT_EQ(a[0], a[1]);
  EXPECT_EQ(a[1], a[2]);
  const std::any saved = scripted.SaveState();
  const HighAction d4 = scripted.Act(env), d5 = scripted.Act(env);
  EXPECT_NE(d4, a[2]);
  EXPECT_NE(d5, d4);
  scripted.RestoreState(saved);
  EXPECT_EQ(scripted.Act(env), d4);
  scripted.RestoreState(RandomSubgoalPolicy(3).SaveState());  // another kind: nothing changes
  EXPECT_EQ(scripted.Act(env), d5);
  scripted.RestoreState(std::any());
  EXPECT_NE(scripted.Act(env), d5);  // went on from d5's state

  RandomSubgoalPolicy random(7);
  random.Reset(7);
  random.Act(env);
  const std::any at1 = random.SaveState();
  const HighAction r2 = random.Act(env), r3 = random.Act(env);
  EXPECT_NE(r2, r3);
  random.RestoreState(at1);
  EXPECT_EQ(random.Act(env), r2);
  random.RestoreState(saved);  // the scripted policy's: nothing changes
  EXPECT_EQ(random.Act(env), r3);
  // A policy without state saves none.
  EXPECT_FALSE(PendingActionPolicy().SaveState().has_value());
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

// The sidecar line carries the robot's pose, its up axis, the goal and box, the tracking target
// and the action.
// The up axis is derived here from the free joint's quaternion: z of R * (0, 0, 1) is
// 1 - 2 (qx^2 + qy^2). An Ant tipped onto its back reads -1 and records the flip.
// A follower that gives a different value to each joint: the record must keep their order.
class JointRampFollower : public Follower {
 public:
  std::string name() const override { return "ramp"; }
  std::vector<double> Act(const Env& env, const TrackingTarget&) override {
    std::vector<double> a(env.action_dim());
    for (size_t k = 0; k < a.size(); ++k) a[k] = -0.7 + 0.2 * static_cast<double>(k);
    return a;
  }
};

TEST(FrameRecord, CarriesThePoseUpAxisTargetAndActionOfTheStep) {
  Env env(ParseEnvName("AntGoal1"));
  ScriptedSubgoalPolicy policy;
  LoopSettings settings;
  settings.follower_path = "ramp";
  settings.load_follower = [](const std::string&, Robot) {
    return std::make_unique<JointRampFollower>();
  };
  SemdpRunner runner(&env, &policy, settings);
  runner.Reset(3);
  for (int i = 0; i < 12; ++i) runner.Step();
  const Json j = LoopFrameRecord(7, runner);
  EXPECT_EQ(j.Get("method").AsString(), "semdp");
  // Without the loop, the actions are the caller's: no method.
  EXPECT_TRUE(EnvFrameRecord(7, env, 0, 0, 0, 0).Get("method").is_null());
  const mjData* d = env.data();
  const double* q = d->qpos;  // the Ant's free joint comes first: x y z, qw qx qy qz
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(j.Get("robot")[k].AsNumber(), q[k]) << k;
  EXPECT_NEAR(j.Get("robot_up_z").AsNumber(), 1 - 2 * (q[4] * q[4] + q[5] * q[5]), 1e-9);
  EXPECT_EQ(j.Get("robot_yaw").AsNumber(), env.robot_yaw());
  EXPECT_NEAR(j.Get("time_s").AsNumber(), 12 * 10 * 0.01, 1e-9);  // 12 env steps of 10 x 0.01 s
  const LoopStep& last = runner.last_step();
  EXPECT_EQ(j.Get("target")[0].AsNumber(), last.target.world.x());
  EXPECT_EQ(j.Get("target")[1].AsNumber(), last.target.world.y());
  EXPECT_EQ(j.Get("target_waypoint").AsInt64(), last.target.waypoint);
  ASSERT_EQ(j.Get("action").size(), 8u);
  for (int k = 0; k < 8; ++k) EXPECT_DOUBLE_EQ(j.Get("action")[k].AsNumber(), -0.7 + 0.2 * k);
  EXPECT_FALSE(j.Get("flipped").AsBool());
  EXPECT_EQ(j.Get("goal")[0].AsNumber(), env.layout().goal.x);
  EXPECT_EQ(j.Get("goal")[1].AsNumber(), env.layout().goal.y);
  EXPECT_TRUE(j.Get("box").is_null());  // a Goal arena has none

  // Upside down (a half turn about x, quaternion (0, 1, 0, 0)) at the flip height: flipped.
  EnvState s = env.save_state();
  s.qpos[2] = 0.05;
  s.qpos[3] = 0, s.qpos[4] = 1, s.qpos[5] = 0, s.qpos[6] = 0;
  env.restore_state(s);
  runner.Step();
  const Json f = LoopFrameRecord(8, runner);
  EXPECT_LT(f.Get("robot_up_z").AsNumber(), -0.5);
  EXPECT_TRUE(f.Get("flipped").AsBool());
  EXPECT_TRUE(env.done());

  // A Push arena's box: the free body's position, from its own joint's qpos.
  Env push(ParseEnvName("PointPush1"));
  ScriptedSubgoalPolicy pusher;
  SemdpRunner push_runner(&push, &pusher);
  push_runner.Reset(4);
  for (int i = 0; i < 5; ++i) push_runner.Step();
  const Json b = LoopFrameRecord(0, push_runner);
  const int box_body = mj_name2id(push.model(), mjOBJ_BODY, "box");
  ASSERT_GE(box_body, 0);
  const double* bq =
      push.data()->qpos + push.model()->jnt_qposadr[push.model()->body_jntadr[box_body]];
  EXPECT_EQ(b.Get("box")[0].AsNumber(), bq[0]);
  EXPECT_EQ(b.Get("box")[1].AsNumber(), bq[1]);
}

}  // namespace
}  // namespace semdp

namespace semdp {
namespace {

// The timeline's bookmarks, kept as steps are recorded, equal the ones read off each step as it
// happened; scrubbing back and recording a new future drops the old future's marks.
TEST(EpisodeTimeline, MarksFollowTheRecordedStepsAndANewFutureReplacesThem) {
  Env env(ParseEnvName("PointGoal1"));
  RandomSubgoalPolicy policy(3);
  LoopSettings settings;
  settings.eps_m = 0.05;  // plans that graze the hazards: cost
  settings.planner.lambda_max = 2;
  settings.planner.max_iterations = 2;  // rounds that end infeasible: lambda escalates
  SemdpRunner runner(&env, &policy, settings);
  runner.Reset(4);
  EpisodeTimeline timeline;
  timeline.Record(runner);
  TimelineMarks expected;
  auto step = [&] {
    const LoopStep s = runner.Step();
    const int t = env.step_count();
    timeline.Record(runner);
    if (s.env.cost > 0) expected[static_cast<int>(TimelineMark::kCost)].push_back(t);
    if (s.planned && runner.plan().lambda >= 2)
      expected[static_cast<int>(TimelineMark::kLambdaMax)].push_back(t);
    if (s.planned && !runner.plan().feasible)
      expected[static_cast<int>(TimelineMark::kInfeasible)].push_back(t);
  };
  for (int i = 0; i < 300; ++i) step();
  EXPECT_EQ(timeline.marks(), expected);
  EXPECT_FALSE(expected[static_cast<int>(TimelineMark::kCost)].empty());
  // The snapshots of the steps that track one plan share it (planned at step 11, the step after
  // env step 10); the next plan is another.
  const InstalledPlan* plan11 = timeline.at(11).loop.installed.get();
  for (int t = 12; t <= 20; ++t) EXPECT_EQ(timeline.at(t).loop.installed.get(), plan11) << t;
  EXPECT_NE(timeline.at(21).loop.installed.get(), plan11);
  EXPECT_FALSE(expected[static_cast<int>(TimelineMark::kLambdaMax)].empty());
  const size_t costs_before = expected[static_cast<int>(TimelineMark::kCost)].size();

  // Back to step 150, a new future at eps' 0.5: the marks after 150 are the new ones only.
  runner.Restore(timeline.at(150));
  for (std::vector<int>& m : expected) m.erase(std::upper_bound(m.begin(), m.end(), 150), m.end());
  settings.eps_m = 0.5;
  runner.set_settings(settings);
  for (int i = 0; i < 60; ++i) step();
  EXPECT_EQ(timeline.size(), 211);
  EXPECT_EQ(timeline.marks(), expected);
  EXPECT_LT(expected[static_cast<int>(TimelineMark::kCost)].size(), costs_before);
  timeline.Clear();
  for (const std::vector<int>& m : timeline.marks()) EXPECT_TRUE(m.empty());
}

}  // namespace
}  // namespace semdp

namespace semdp {
namespace {

// Every control reads back what it writes, touches its own field only, and refuses what is
// outside its limits without changing anything.
TEST(LoopControls, EachWritesItsOwnFieldAndRefusesOutOfRangeValues) {
  std::vector<std::string> names;
  for (const LoopControl& c : LoopControls()) {
    EXPECT_EQ(FindLoopControl(c.name), &c);
    EXPECT_EQ(std::count(names.begin(), names.end(), c.name), 0) << c.name;
    names.push_back(c.name);
    EXPECT_LE(c.lo, c.slider_lo) << c.name;
    EXPECT_LT(c.slider_lo, c.slider_hi) << c.name;
    EXPECT_LE(c.slider_hi, c.hi) << c.name;
    const LoopSettings before;
    LoopSettings s = before;
    const double v = c.integer ? std::ceil(c.slider_lo + 1) : 0.5 * (c.slider_lo + c.slider_hi);
    ASSERT_NE(c.get(before), v) << c.name << ": pick another test value";
    SetLoopControl(c, v, &s);
    EXPECT_EQ(c.get(s), v) << c.name;
    // Only this control's field moved: every other control reads as before.
    for (const LoopControl& o : LoopControls()) {
      if (&o == &c) continue;
      EXPECT_EQ(o.get(s), o.get(before)) << c.name << " changed " << o.name;
    }
    for (double bad : {c.lo - 1, c.hi * 2 + 1, std::nan("")}) {
      try {
        SetLoopControl(c, bad, &s);
        ADD_FAILURE() << c.name << " took " << bad;
      } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
      }
      EXPECT_EQ(c.get(s), v) << c.name;
    }
    if (c.integer) {
      EXPECT_THROW(SetLoopControl(c, v + 0.5, &s), Error) << c.name;
    }
    // A control whose 0 means "no limit" takes 0, and its slider starts above it.
    if (c.zero_means != nullptr) {
      SetLoopControl(c, 0, &s);
      EXPECT_EQ(c.get(s), 0) << c.name;
      EXPECT_GT(c.slider_lo, 0) << c.name;
    }
  }
  EXPECT_STREQ(FindLoopControl("time_limit")->zero_means, "none");
  EXPECT_EQ(FindLoopControl("eps")->zero_means, nullptr);
  EXPECT_EQ(FindLoopControl("nope"), nullptr);
  EXPECT_EQ(FindLoopControl("eps")->group, ControlGroup::kPlanner);
  EXPECT_EQ(FindLoopControl("d_min")->group, ControlGroup::kFollower);
  EXPECT_TRUE(FindLoopControl("cruise")->applies(Robot::kCar));
  EXPECT_FALSE(FindLoopControl("cruise")->applies(Robot::kMass));
}

}  // namespace
}  // namespace semdp
