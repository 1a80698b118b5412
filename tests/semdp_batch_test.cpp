// The SE-MDP batch: each of its environments steps exactly as a lone runner stepped by hand
// (plan once, follow k env steps, reset with the next seed of its stream), on any number of
// threads; bad sizes are clear errors.
#include "engine/loop/semdp_batch.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/rng.h"

namespace semdp {
namespace {

constexpr int kBatch = 3;
constexpr uint64_t kSeed = 7;

EnvOptions ShortEpisodes() {  // 15 high-level steps per episode, so the test sees resets
  EnvOptions o;
  o.max_steps = 150;
  return o;
}

std::vector<std::vector<HighAction>> Actions(int steps) {
  Rng rng(42);
  std::vector<std::vector<HighAction>> a(steps, std::vector<HighAction>(kBatch));
  for (auto& row : a)
    for (HighAction& x : row) x = {rng.Uniform(-1.3, 1.3), rng.Uniform(-1.3, 1.3)};  // some clip
  return a;
}

// What environment i of the batch must do, written out by hand: its own env and runner, the
// a' clipped, a plan and then k env steps, a reset with seed + i + n * episode at an episode end.
struct LoneEnv {
  Env env;
  PendingActionPolicy policy;
  SemdpRunner runner;
  int episodes = 0;
  LoneEnv(int i, const LoopSettings& s)
      : env(ParseEnvName("PointPush1"), ShortEpisodes()), runner(&env, &policy, s) {
    runner.Reset(kSeed + i);
  }
  struct Out {
    double reward = 0, cost = 0;
    int steps = 0, goals = 0;
    bool done = false;
    std::vector<double> final_obs;
  };
  Out Step(int i, HighAction a) {
    policy.next = {std::min(1.0, std::max(-1.0, a[0])), std::min(1.0, std::max(-1.0, a[1]))};
    Out o;
    runner.PlanNow();
    for (int k = 0; k < kEnvStepsPerHighStep && !o.done; ++k) {
      const LoopStep& s = runner.Step();
      o.reward += s.env.reward;
      o.cost += s.env.cost;
      o.goals += s.env.info.goal_met;
      ++o.steps;
      o.done = s.env.done;
    }
    if (o.done) {
      o.final_obs = env.observation();
      ++episodes;
      runner.Reset(kSeed + i + static_cast<uint64_t>(kBatch) * episodes);
    }
    return o;
  }
};

TEST(SemdpBatch, EachEnvironmentStepsAsALoneRunnerOnAnyNumberOfThreads) {
  const LoopSettings settings;  // analytic follower, the paper's eps', adaptive lambda
  const int steps = 40;         // two episode ends per environment, the second mid-stream
  const auto actions = Actions(steps);
  std::vector<std::unique_ptr<LoneEnv>> lone;
  for (int i = 0; i < kBatch; ++i) lone.push_back(std::make_unique<LoneEnv>(i, settings));
  std::vector<std::vector<LoneEnv::Out>> want(steps);
  for (int t = 0; t < steps; ++t)
    for (int i = 0; i < kBatch; ++i) want[t].push_back(lone[i]->Step(i, actions[t][i]));

  for (int threads : {1, 2, 3}) {
    SemdpBatch batch(ParseEnvName("PointPush1"), ShortEpisodes(), kBatch, threads, kSeed, settings);
    EXPECT_EQ(batch.threads(), threads);
    int ends = 0;
    for (int t = 0; t < steps; ++t) {
      batch.Step(actions[t]);
      for (int i = 0; i < kBatch; ++i) {
        const HighLevelStep& r = batch.result(i);
        const LoneEnv::Out& w = want[t][i];
        ASSERT_EQ(r.reward, w.reward) << "threads " << threads << " step " << t << " env " << i;
        ASSERT_EQ(r.cost, w.cost);
        ASSERT_EQ(r.env_steps, w.steps);
        ASSERT_EQ(static_cast<int>(r.goal_steps.size()), w.goals);
        ASSERT_EQ(r.done, w.done);
        if (r.done) {
          ++ends;
          EXPECT_TRUE(r.time_limit);
          EXPECT_EQ(batch.final_observation(i), w.final_obs);
        }
        EXPECT_FALSE(batch.plan(i).waypoints_ego.empty());  // kept across the reset too
      }
    }
    EXPECT_EQ(ends, 2 * kBatch);
    for (int i = 0; i < kBatch; ++i) {
      EXPECT_EQ(batch.env(i).observation(), lone[i]->env.observation());
      EXPECT_EQ(batch.episode_seed(i), kSeed + i + 2 * kBatch);
      EXPECT_EQ(batch.env(i).seed(), batch.episode_seed(i));
    }
    batch.Reset();  // back to the first seeds
    for (int i = 0; i < kBatch; ++i) EXPECT_EQ(batch.episode_seed(i), kSeed + i);
  }
}

TEST(SemdpBatch, BadSizesAreClearErrors) {
  const EnvSpec spec = ParseEnvName("PointGoal1");
  auto kind_of = [&](int n, int threads) {
    try {
      SemdpBatch b(spec, {}, n, threads, 0, {});
    } catch (const Error& e) {
      return e.kind();
    }
    return ErrorKind::kRuntime;  // no error: not what the caller asked for
  };
  EXPECT_EQ(kind_of(0, 1), ErrorKind::kBadInput);
  EXPECT_EQ(kind_of(1025, 1), ErrorKind::kBadInput);
  EXPECT_EQ(kind_of(2, 0), ErrorKind::kBadInput);
  SemdpBatch b(spec, {}, 2, 8, 0, {});
  EXPECT_EQ(b.threads(), 2);  // never more threads than environments
  try {
    b.Step({{0, 0}});
    ADD_FAILURE() << "one action for two environments must be an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_EQ(std::string(e.what()), "a batch of 2 environments needs as many actions, not 1");
  }
}

}  // namespace
}  // namespace semdp
