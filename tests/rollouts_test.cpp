// Evaluation rollouts: episodes on worker threads delivered in order, and their statistics.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "engine/core/error.h"
#include "engine/env/env_spec.h"
#include "engine/learn/rollouts.h"
#include "engine/loop/subgoal_policy.h"

namespace semdp::learn {
namespace {

// RunEpisodes: results in index order whatever finishes first, the callback in index order on
// the calling thread, and a worker's exception reaches the caller (after every thread joined).
TEST(RunEpisodes, DeliversInOrderAndPassesErrorsOn) {
  const std::thread::id caller = std::this_thread::get_id();
  for (int threads : {1, 2, 4}) {
    std::atomic<int> workers{0};
    auto make = [&]() -> EpisodeWorker {
      ++workers;
      return [](int i) {
        // Early episodes take longer, so later ones finish first on several threads.
        std::this_thread::sleep_for(std::chrono::milliseconds(i < 2 ? 20 : 1));
        EvalEpisode e;
        e.reward = 10.0 * i;
        return e;
      };
    };
    std::vector<int> order;
    bool on_caller = true;
    const std::vector<EvalEpisode> out =
        RunEpisodes(7, threads, make, [&](int i, const EvalEpisode& e) {
          order.push_back(i);
          on_caller = on_caller && std::this_thread::get_id() == caller;
          EXPECT_EQ(e.reward, 10.0 * i);
        });
    EXPECT_EQ(workers.load(), threads);
    ASSERT_EQ(out.size(), 7u);
    for (int i = 0; i < 7; ++i) EXPECT_EQ(out[i].reward, 10.0 * i) << threads;
    EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3, 4, 5, 6})) << threads;
    EXPECT_TRUE(on_caller) << threads;

    auto failing = [&]() -> EpisodeWorker {
      return [](int i) {
        if (i == 3) ThrowRuntime("episode 3 failed");
        return EvalEpisode{};
      };
    };
    EXPECT_THROW(RunEpisodes(20, threads, failing), Error) << threads;
    // An exception from the callback stops the workers and reaches the caller too.
    EXPECT_THROW(RunEpisodes(20, threads, make,
                             [](int i, const EvalEpisode&) {
                               if (i == 1) ThrowRuntime("stop");
                             }),
                 Error)
        << threads;
  }
}

// By hand: {1, 2, 6} has mean 3, squared deviations 4 + 1 + 9 = 14, sample variance 7, so the
// standard error is sqrt(7 / 3); the population std is sqrt(14 / 3).
// An episode's plan times are collected as it runs, one per high-level step (a plan every
// env_steps_per_high_step env steps), and the last is the installed plan's.
TEST(LoopEpisode, CollectsOnePlanTimePerHighLevelStep) {
  EnvOptions options;
  options.max_steps = 47;  // not a multiple of the high-level step: a last, short one
  Env env(ParseEnvName("PointPush1"), options);
  ScriptedSubgoalPolicy policy;
  LoopSettings settings;
  settings.env_steps_per_high_step = 10;
  SemdpRunner runner(&env, &policy, settings);
  for (uint64_t seed : {3u, 4u}) {
    const EvalEpisode e = LoopEpisode(&runner, env, seed);
    EXPECT_EQ(e.steps, 47);
    ASSERT_EQ(e.plan_ms.size(), 5u);  // steps 0, 10, 20, 30, 40
    EXPECT_EQ(runner.plans(), 5);
    for (double ms : e.plan_ms) EXPECT_GT(ms, 0);
    EXPECT_EQ(e.plan_ms.back(), runner.plan().trace.ms_total);
  }
}

TEST(EvalStatistics, StandardErrorUsesTheSampleVariance) {
  EXPECT_NEAR(StandardError({1, 2, 6}), std::sqrt(7.0 / 3.0), 1e-12);
  double mean, std_dev;
  MeanStd({1, 2, 6}, &mean, &std_dev);
  EXPECT_NEAR(mean, 3, 1e-12);
  EXPECT_NEAR(std_dev, std::sqrt(14.0 / 3.0), 1e-12);
  EXPECT_EQ(StandardError({4}), 0);
  EXPECT_EQ(StandardError({}), 0);
}

}  // namespace
}  // namespace semdp::learn
