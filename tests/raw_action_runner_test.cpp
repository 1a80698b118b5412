// A baseline's actor stepped one env step at a time (what `record` and `screenshot` draw for a
// sac or sac-lagrangian checkpoint): the mean action from each reset, as a hand-written loop
// over the same checkpoint gives it; SE-MDP checkpoints and other environments are refused.
#include "engine/learn/raw_action_runner.h"
#include "engine/learn/raw_action_timeline.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "engine/core/error.h"
#include "engine/learn/checkpoint.h"
#include "engine/learn/trainer.h"
#include "learn_test_util.h"

namespace semdp::learn {
namespace {

TEST(RawActionRunner, StepsTheMeanActionAsAHandLoopDoes) {
  const std::string dir = TempDir("raw_action");
  TrainOptions o = ShortRun(dir, 2000, /*eval_every=*/0);
  o.method = Method::kSac;
  Trainer(o).Run([](const TrainProgress&) {});
  const std::string path = dir + "/checkpoint.bin";

  Env env(ParseEnvName("PointGoal1")), by_hand(ParseEnvName("PointGoal1"));
  RawActionRunner runner(&env, path);
  EXPECT_EQ(runner.name(),
            "sac " + std::filesystem::path(dir).filename().string() + "/checkpoint.bin");
  const Json header = ReadCheckpointHeader(path);
  SacAgent agent(SacConfigFromJson(header.Get("config")), 0);
  LoadCheckpoint(path, &agent);
  for (uint64_t seed : {21u, 22u}) {
    runner.Reset(seed);
    by_hand.reset(seed);
    EXPECT_EQ(runner.episode_reward(), 0);
    EXPECT_TRUE(runner.last_action().empty());
    double reward = 0, cost = 0;
    int steps = 0;
    while (!by_hand.done()) {
      ASSERT_FALSE(env.done()) << steps;
      const std::vector<double> action = agent.Act(by_hand.observation(), true);
      const StepResult s = by_hand.step(action);
      reward += s.reward;
      cost += s.cost;
      runner.Step();
      ++steps;
      ASSERT_EQ(runner.last_action(), action) << steps;
      EXPECT_EQ(runner.last_step().reward, s.reward) << steps;
      EXPECT_EQ(env.robot_xy().x, by_hand.robot_xy().x) << steps;
      EXPECT_EQ(runner.path().back().y(), by_hand.robot_xy().y) << steps;
    }
    EXPECT_TRUE(env.done());
    EXPECT_EQ(steps, 1000);
    EXPECT_EQ(runner.episode_reward(), reward);
    EXPECT_EQ(runner.episode_cost(), cost);
    EXPECT_EQ(runner.path().size(), kPathHistorySteps);
    // Its sidecar line: the step's reward and the totals, the action, no plan.
    const Json line = RawActionFrameRecord(999, runner);
    EXPECT_EQ(line.Get("step").AsNumber(), 1000);
    EXPECT_EQ(line.Get("episode_reward").AsNumber(), reward);
    EXPECT_EQ(line.Get("action").AsArray().size(), 2u);
    EXPECT_TRUE(line.Get("lambda").is_null());
    EXPECT_EQ(line.Get("rounds").AsNumber(), 0);
    EXPECT_EQ(line.Get("method").AsString(), ReadCheckpointHeader(path).Get("method").AsString());
  }

  // A snapshot taken mid-episode puts the runner back there: the rest of the episode repeats.
  runner.Reset(23);
  for (int i = 0; i < 300; ++i) runner.Step();
  const RawActionSnapshot at300 = runner.Snapshot();
  std::vector<double> rewards;
  for (int i = 0; i < 200; ++i) runner.Step(), rewards.push_back(runner.last_step().reward);
  const Point2 end = env.robot_xy();
  const double total = runner.episode_reward();
  runner.Reset(24);  // elsewhere first
  runner.Step();
  runner.Restore(at300);
  EXPECT_EQ(env.step_count(), 300);
  EXPECT_EQ(runner.path().size(), 300);
  for (int i = 0; i < 200; ++i) {
    runner.Step();
    ASSERT_EQ(runner.last_step().reward, rewards[i]) << i;
  }
  EXPECT_EQ(env.robot_xy().x, end.x);
  EXPECT_EQ(env.robot_xy().y, end.y);
  EXPECT_EQ(runner.episode_reward(), total);

  // Its timeline: a snapshot per step, a mark at each step with cost; recording after going
  // back replaces the future and its marks.
  RawActionTimeline timeline;
  runner.Reset(25);
  timeline.Record(runner);
  std::vector<int> cost_steps;
  for (int t = 1; t <= 1000; ++t) {
    runner.Step();
    timeline.Record(runner);
    if (runner.last_step().cost > 0) cost_steps.push_back(t);
  }
  ASSERT_EQ(timeline.size(), 1001);
  EXPECT_EQ(timeline.marks()[static_cast<int>(TimelineMark::kCost)], cost_steps);
  ASSERT_FALSE(cost_steps.empty());  // this actor's episode 25 meets a hazard
  const int back = cost_steps[0];
  runner.Restore(timeline.at(back - 1));
  EXPECT_EQ(env.step_count(), back - 1);
  EXPECT_EQ(runner.episode_cost(), 0);
  timeline.Record(runner);
  EXPECT_EQ(timeline.size(), back);
  EXPECT_TRUE(timeline.marks()[static_cast<int>(TimelineMark::kCost)].empty());
  runner.Step();  // the same step again, with its cost
  EXPECT_GT(runner.last_step().cost, 0);

  // An SE-MDP checkpoint picks subgoals, not actions; a checkpoint of another environment.
  const std::string semdp_dir = TempDir("raw_action_semdp");
  Trainer(ShortRun(semdp_dir, 1000, /*eval_every=*/0)).Run([](const TrainProgress&) {});
  try {
    RawActionRunner bad(&env, semdp_dir + "/checkpoint.bin");
    ADD_FAILURE() << "an SE-MDP checkpoint was taken";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is a semdp checkpoint"), std::string::npos) << e.what();
  }
  Env other(ParseEnvName("PointGoal2"));
  EXPECT_THROW(RawActionRunner(&other, path), Error);
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(semdp_dir);
}

}  // namespace
}  // namespace semdp::learn
