// The debugger's per-episode series: one entry per env step for the sums, one per plan for the
// plan's numbers, and a cut back to an earlier step that drops the plans made after it.
#include "engine/loop/episode_history.h"

#include <gtest/gtest.h>

#include <vector>

#include "engine/env/env_spec.h"
#include "engine/loop/subgoal_policy.h"

namespace semdp {
namespace {

TEST(EpisodeHistory, KeepsOnePlanPerHighLevelStepAndCutsThemWithTheSteps) {
  Env env(ParseEnvName("PointPush1"));
  ScriptedSubgoalPolicy policy;
  LoopSettings settings;
  settings.env_steps_per_high_step = 10;
  SemdpRunner runner(&env, &policy, settings);
  runner.Reset(2);
  EpisodeHistory h;
  std::vector<float> lambdas;
  for (int i = 0; i < 35; ++i) {
    runner.Step();
    h.Append(runner);
    if (runner.last_step().planned) lambdas.push_back(static_cast<float>(runner.plan().lambda));
  }
  ASSERT_EQ(h.reward_sum.size(), 35u);
  EXPECT_EQ(h.reward_sum.back(), static_cast<float>(runner.episode_reward()));
  // Plans for env steps 0, 10, 20 and 30 (a plan every 10 steps, from the first).
  EXPECT_EQ(h.plan_step, (std::vector<int>{0, 10, 20, 30}));
  EXPECT_EQ(h.plan_lambda, lambdas);
  EXPECT_EQ(h.plan_ms.size(), 4u);
  EXPECT_EQ(h.clearance.size(), 4u);

  // Back to the first 25 steps: the plans for steps 0, 10 and 20 stay.
  h.TruncateSteps(25);
  EXPECT_EQ(h.reward_sum.size(), 25u);
  EXPECT_EQ(h.cost_sum.size(), 25u);
  EXPECT_EQ(h.plan_step, (std::vector<int>{0, 10, 20}));
  EXPECT_EQ(h.plan_lambda, (std::vector<float>(lambdas.begin(), lambdas.begin() + 3)));
  EXPECT_EQ(h.plan_ms.size(), 3u);
  EXPECT_EQ(h.clearance.size(), 3u);
  // The first 20: step 20's plan belongs to the step that is no longer there.
  h.TruncateSteps(20);
  EXPECT_EQ(h.plan_step, (std::vector<int>{0, 10}));
  EXPECT_EQ(h.plan_lambda.size(), 2u);
  // Longer than it is: nothing changes.
  h.TruncateSteps(1000);
  EXPECT_EQ(h.reward_sum.size(), 20u);
  EXPECT_EQ(h.plan_step.size(), 2u);
  h.TruncateSteps(0);
  EXPECT_TRUE(h.reward_sum.empty());
  EXPECT_TRUE(h.plan_step.empty());
  EXPECT_TRUE(h.plan_lambda.empty() && h.plan_ms.empty() && h.clearance.empty());
}

// A step without the loop (a baseline's) adds to the sums only.
TEST(EpisodeHistory, ABaselineStepHasNoPlan) {
  EpisodeHistory h;
  h.AppendStep(1.5, 0);
  h.AppendStep(2.25, 1);
  EXPECT_EQ(h.reward_sum, (std::vector<float>{1.5f, 2.25f}));
  EXPECT_EQ(h.cost_sum, (std::vector<float>{0.f, 1.f}));
  EXPECT_TRUE(h.plan_step.empty());
  h.TruncateSteps(1);
  EXPECT_EQ(h.reward_sum, (std::vector<float>{1.5f}));
}

}  // namespace
}  // namespace semdp
