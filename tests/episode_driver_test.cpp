// The two episode drivers the viewer and the headless renderer use: each gives the episode its
// plain runner gives with the same seed (positions, sums, the sidecar line), keeps a history
// and a timeline that scrubbing restores exactly, and takes over another driver's episode only
// when their states are of one kind on one env.
#include "engine/loop/episode_driver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/files.h"
#include "engine/learn/raw_action_driver.h"
#include "engine/loop/frame_record.h"
#include "engine/loop/loop_driver.h"

namespace semdp {
namespace {

// A SAC-Lagrangian actor kept in the repository (PointPush1, 2e6 env steps).
std::string Baseline() {
  return ProjectRoot() + "/results/PointPush1-saclag-run-seed0/actor_0002000000.bin";
}

// Steps `driver` and `plain` (its reference on another env) side by side for `steps` env
// steps, recording every step; the robot's position after each step.
template <typename Plain>
std::vector<Point2> StepBoth(EpisodeDriver* driver, Plain* plain, const Env& plain_env, int steps) {
  std::vector<Point2> xy;
  for (int i = 0; i < steps; ++i) {
    driver->Step();
    driver->Record();
    plain->Step();
    xy.push_back(plain_env.robot_xy());
    EXPECT_EQ(driver->env().robot_xy().x, xy.back().x) << i;
    EXPECT_EQ(driver->env().robot_xy().y, xy.back().y) << i;
    EXPECT_EQ(driver->history().reward_sum.back(), static_cast<float>(plain->episode_reward()))
        << i;
  }
  return xy;
}

TEST(EpisodeDriver, TheLoopDriverIsThePlainLoopWithAHistoryAndATimeline) {
  Env env(ParseEnvName("PointPush1")), plain_env(ParseEnvName("PointPush1"));
  ScriptedSubgoalPolicy policy, plain_policy;
  LoopDriver driver(&env, &policy, LoopSettings{});
  SemdpRunner plain(&plain_env, &plain_policy, LoopSettings{});
  EXPECT_EQ(driver.method(), "semdp");
  EXPECT_EQ(driver.label(), "scripted");
  ASSERT_NE(driver.loop(), nullptr);
  EXPECT_EQ(&driver.loop()->env(), &env);

  driver.Reset(5);
  plain.Reset(5);
  driver.Record();
  const std::vector<Point2> xy = StepBoth(&driver, &plain, plain_env, 60);
  EXPECT_EQ(driver.recorded_steps(), 61);
  EXPECT_EQ(driver.history().reward_sum.size(), 60u);
  EXPECT_EQ(driver.history().plan_lambda.size(), static_cast<size_t>(plain.plans()));
  EXPECT_EQ(driver.episode_reward(), plain.episode_reward());
  EXPECT_EQ(driver.episode_cost(), plain.episode_cost());
  EXPECT_EQ(driver.path().size(), 60);
  Json line = driver.FrameRecord(59), plain_line = LoopFrameRecord(59, plain);
  line.Set("plan_ms", 0), plain_line.Set("plan_ms", 0);  // wall time, the one field that differs
  EXPECT_EQ(line.Dump(), plain_line.Dump());

  // Back to step 25 (mid high-level step): the history is cut there, the plans made for
  // steps 0, 10 and 20 with it; the rest repeats, plans and all.
  const EpisodeHistory first = driver.history();
  ASSERT_EQ(first.plan_step, (std::vector<int>{0, 10, 20, 30, 40, 50}));
  driver.RestoreRecorded(25);
  EXPECT_EQ(env.step_count(), 25);
  EXPECT_EQ(env.robot_xy().x, xy[24].x);
  EXPECT_EQ(driver.history().reward_sum.size(), 25u);
  EXPECT_EQ(driver.history().plan_lambda.size(), 3u);
  for (int i = 25; i < 60; ++i) driver.Step(), driver.Record();
  EXPECT_EQ(env.robot_xy().x, xy[59].x);
  EXPECT_EQ(env.robot_xy().y, xy[59].y);
  EXPECT_EQ(driver.episode_reward(), plain.episode_reward());
  EXPECT_EQ(driver.recorded_steps(), 61);
  EXPECT_EQ(driver.history().reward_sum, first.reward_sum);
  EXPECT_EQ(driver.history().plan_step, first.plan_step);
  EXPECT_EQ(driver.history().plan_lambda, first.plan_lambda);
  EXPECT_EQ(driver.history().clearance, first.clearance);

  // A reset starts the history and the timeline again.
  driver.Reset(6);
  EXPECT_EQ(driver.recorded_steps(), 0);
  EXPECT_TRUE(driver.history().reward_sum.empty());
  EXPECT_TRUE(driver.history().plan_lambda.empty());
}

// A policy with state of its own (the random policy's stream, the scripted policy's count of
// high-level steps without progress) is put back with the loop: scrubbed back and run again,
// the episode repeats, subgoals and all. (These scripted episodes never detour; the count is
// put back in SubgoalPolicy.ASavedStateGivesTheSameActionsAgain.)
TEST(EpisodeDriver, ScrubbingBackPutsThePolicysOwnStateBackToo) {
  for (const std::string name : {"random", "scripted"}) {
    SCOPED_TRACE(name);
    Env env(ParseEnvName("PointPush1")), plain_env(ParseEnvName("PointPush1"));
    LoopDriver driver(&env, MakeSubgoalPolicy(name, 4), LoopSettings{});
    const std::unique_ptr<SubgoalPolicy> plain_policy = MakeSubgoalPolicy(name, 4);
    SemdpRunner plain(&plain_env, plain_policy.get(), LoopSettings{});
    driver.Reset(9);
    plain.Reset(9);
    driver.Record();
    std::vector<Vec2> subgoals;
    for (int i = 0; i < 200; ++i) {
      driver.Step(), driver.Record(), plain.Step();
      if (driver.loop()->last_step().planned) subgoals.push_back(driver.loop()->subgoal_ego());
    }
    ASSERT_EQ(env.robot_xy().x, plain_env.robot_xy().x);
    const EpisodeHistory first = driver.history();
    for (int back : {125, 33}) {
      driver.RestoreRecorded(back);
      std::vector<Vec2> again;
      for (int i = back; i < 200; ++i) {
        driver.Step(), driver.Record();
        if (driver.loop()->last_step().planned) again.push_back(driver.loop()->subgoal_ego());
      }
      const auto kept = static_cast<size_t>(std::count_if(
          first.plan_step.begin(), first.plan_step.end(), [&](int t) { return t < back; }));
      ASSERT_EQ(again.size(), subgoals.size() - kept);
      for (size_t k = 0; k < again.size(); ++k) EXPECT_EQ(again[k], subgoals[kept + k]) << k;
      EXPECT_EQ(env.robot_xy().x, plain_env.robot_xy().x);
      EXPECT_EQ(env.robot_xy().y, plain_env.robot_xy().y);
      EXPECT_EQ(driver.episode_reward(), plain.episode_reward());
      EXPECT_EQ(driver.history().plan_lambda, first.plan_lambda);
    }
  }
}

TEST(EpisodeDriver, TheRawActionDriverIsThePlainBaselineWithAHistoryAndATimeline) {
  Env env(ParseEnvName("PointPush1")), plain_env(ParseEnvName("PointPush1"));
  learn::RawActionDriver driver(&env, Baseline());
  learn::RawActionRunner plain(&plain_env, Baseline());
  EXPECT_EQ(driver.method(), "sac-lagrangian");
  EXPECT_EQ(driver.label(), plain.name());
  EXPECT_EQ(driver.loop(), nullptr);  // no planner

  driver.Reset(3);
  plain.Reset(3);
  driver.Record();
  const std::vector<Point2> xy = StepBoth(&driver, &plain, plain_env, 120);
  EXPECT_EQ(driver.recorded_steps(), 121);
  EXPECT_TRUE(driver.history().plan_lambda.empty());
  EXPECT_EQ(driver.episode_cost(), plain.episode_cost());
  EXPECT_EQ(driver.FrameRecord(119).Dump(), learn::RawActionFrameRecord(119, plain).Dump());

  driver.RestoreRecorded(40);
  EXPECT_EQ(env.step_count(), 40);
  EXPECT_EQ(env.robot_xy().y, xy[39].y);
  EXPECT_EQ(driver.history().reward_sum.size(), 40u);
  for (int i = 40; i < 120; ++i) driver.Step();
  EXPECT_EQ(env.robot_xy().x, xy[119].x);
  EXPECT_EQ(driver.episode_reward(), plain.episode_reward());
}

// Another policy goes on from the current step with the episode so far; a driver of the other
// kind, or on another env, changes nothing and says so.
TEST(EpisodeDriver, GoingOnTakesTheEpisodeOnlyFromTheSameKindOnTheSameEnv) {
  Env env(ParseEnvName("PointPush1")), other_env(ParseEnvName("PointPush1"));
  ScriptedSubgoalPolicy scripted;
  LoopDriver before(&env, &scripted, LoopSettings{});
  before.Reset(8);
  before.Record();
  for (int i = 0; i < 35; ++i) before.Step(), before.Record();
  const double reward35 = before.episode_reward();
  const int plans35 = before.loop()->plans();
  ASSERT_NE(reward35, 0);  // so that a restart to zero would show

  learn::RawActionDriver baseline(&env, Baseline());
  EXPECT_FALSE(baseline.GoOnFrom(&before));
  EXPECT_EQ(baseline.recorded_steps(), 0);
  EXPECT_EQ(before.recorded_steps(), 36);  // left as it was
  LoopDriver elsewhere(&other_env, std::make_unique<RandomSubgoalPolicy>(1), LoopSettings{});
  EXPECT_FALSE(elsewhere.GoOnFrom(&before));
  EXPECT_EQ(before.history().reward_sum.size(), 35u);

  LoopDriver random(&env, std::make_unique<RandomSubgoalPolicy>(1), LoopSettings{});
  ASSERT_TRUE(random.GoOnFrom(&before));
  EXPECT_EQ(random.label(), "random");
  EXPECT_EQ(env.step_count(), 35);
  EXPECT_EQ(random.episode_reward(), reward35);
  EXPECT_EQ(random.loop()->plans(), plans35);
  EXPECT_EQ(random.path().size(), 35);
  EXPECT_EQ(random.history().reward_sum.size(), 35u);
  EXPECT_EQ(random.recorded_steps(), 36);
  // It tracks the scripted plan to the end of its high-level step; then it plans its own.
  for (int i = 35; i < 40; ++i) random.Step(), random.Record();
  EXPECT_EQ(random.loop()->plans(), plans35);
  random.Step();
  random.Record();
  EXPECT_EQ(random.loop()->plans(), plans35 + 1);
  EXPECT_EQ(random.history().reward_sum.size(), 41u);
  EXPECT_EQ(random.recorded_steps(), 42);

  // A baseline goes on from another baseline on its env, not from the loop.
  learn::RawActionDriver first(&other_env, Baseline()), second(&other_env, Baseline());
  first.Reset(2);
  first.Record();
  for (int i = 0; i < 10; ++i) first.Step(), first.Record();
  EXPECT_FALSE(second.GoOnFrom(&random));
  ASSERT_TRUE(second.GoOnFrom(&first));
  EXPECT_EQ(second.episode_reward(), first.runner().episode_reward());
  EXPECT_EQ(second.recorded_steps(), 11);
  EXPECT_EQ(second.history().reward_sum.size(), 10u);
}

}  // namespace
}  // namespace semdp
