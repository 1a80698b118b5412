// semdp eval: its JSON against the loop run in-process, flips, a checkpoint's follower, the eps'
// sweep.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "engine/core/files.h"
#include "engine/learn/checkpoint.h"
#include "engine/learn/learned_follower.h"
#include "engine/learn/rollouts.h"
#include "engine/loop/high_level_step.h"
#include "engine/loop/semdp_runner.h"
#include "engine/loop/subgoal_policy.h"
#include "learn_test_util.h"
#include "test_util.h"

namespace semdp::learn {
namespace {

// eval --json: the documented fields, the statistics of its own per-episode values, the same
// episodes as the loop run here in-process, and which follower and d_min were used.
TEST(EvalCommand, JsonMatchesTheLoopAndNamesTheFollower) {
  const auto r = testing::RunSemdp("eval MassGoal0 --episodes 2 --seed 5 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json j = Json::Parse(r.out);
  for (const char* key : {"env", "episodes", "reward_mean", "reward_std", "cost_mean", "cost_std",
                          "success_rate", "plan_ms_median"})
    EXPECT_TRUE(j.Has(key)) << key;
  EXPECT_EQ(j.Get("env").AsString(), "MassGoal0");
  EXPECT_EQ(j.Get("follower").AsString(), "analytic");
  // d_min is one of the settings (not repeated at the top level).
  EXPECT_FALSE(j.Has("d_min_m"));
  // The settings the episodes ran with: the defaults (the paper's protocol) and the seed given.
  const Json& set = j.Get("settings");
  EXPECT_EQ(set.Get("seed").AsNumber(), 5);
  EXPECT_EQ(set.Get("eps_m").AsNumber(), 0.5);
  EXPECT_EQ(set.Get("obstacles").AsString(), "lidar");
  EXPECT_TRUE(set.Get("adaptive_lambda").AsBool());
  EXPECT_EQ(set.Get("lambda_max").AsNumber(), 1024);
  EXPECT_EQ(set.Get("d_min_m").AsNumber(), 0.2);
  const std::vector<Json>& rewards = j.Get("rewards").AsArray();
  ASSERT_EQ(rewards.size(), 2u);
  Env env(ParseEnvName("MassGoal0"));
  ScriptedSubgoalPolicy policy;
  SemdpRunner runner(&env, &policy);
  for (int e = 0; e < 2; ++e) {
    runner.Reset(5 + e);
    while (!env.done()) runner.Step();
    EXPECT_DOUBLE_EQ(rewards[e].AsNumber(), runner.episode_reward()) << e;
    EXPECT_EQ(j.Get("steps").AsArray()[e].AsNumber(), env.step_count()) << e;  // the time limit
  }
  EXPECT_EQ(j.Get("flipped_episodes").AsNumber(), 0);
  const double a = rewards[0].AsNumber(), b = rewards[1].AsNumber();
  EXPECT_NEAR(j.Get("reward_mean").AsNumber(), (a + b) / 2, 1e-12);
  EXPECT_NEAR(j.Get("reward_std").AsNumber(), std::fabs(a - b) / 2, 1e-12);  // population std
  // Standard error: sample std |a - b| / sqrt(2), over sqrt(2).
  EXPECT_NEAR(j.Get("reward_se").AsNumber(), std::fabs(a - b) / 2, 1e-12);
  EXPECT_TRUE(j.Has("cost_se"));

  // Any follower file does here (the superseded one is always there).
  const std::string shipped = AssetPath("policies/superseded/Point-follower-1M-seed0.bin");
  const auto l =
      testing::RunSemdp("eval PointGoal0 --episodes 1 --d-min 0.35 --json --follower " + shipped);
  ASSERT_EQ(l.exit_code, 0) << l.err;
  const Json k = Json::Parse(l.out);
  EXPECT_EQ(k.Get("follower").AsString(), std::filesystem::path(shipped).filename().string());
  EXPECT_EQ(k.Get("settings").Get("d_min_m").AsNumber(), 0.35);
}

// Episode lengths and flips, against the same episodes run here: AntGoal1 with scripted
// subgoals and the shipped Ant follower, seeds 100 and 101 (the first flips, the other runs to
// the time limit, as screenshots/antgoal1_walking.png shows).
TEST(EvalCommand, ReportsEpisodeLengthsAndAntFlips) {
  const auto r = testing::RunSemdp("eval AntGoal1 --episodes 2 --seed 100 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json j = Json::Parse(r.out);
  const std::vector<Json>& steps = j.Get("steps").AsArray();
  ASSERT_EQ(steps.size(), 2u);
  Env env(ParseEnvName("AntGoal1"));
  ScriptedSubgoalPolicy policy;
  LoopSettings loop;
  loop.load_follower = LoadLearnedFollower;
  loop.follower_path = ResolveFollowerPath(Robot::kAnt, "", AssetPath("policies"));
  ASSERT_FALSE(loop.follower_path.empty());
  SemdpRunner runner(&env, &policy, loop);
  int flipped = 0;
  double total = 0;
  for (int e = 0; e < 2; ++e) {
    runner.Reset(100 + e);
    while (!env.done()) runner.Step();
    EXPECT_EQ(steps[e].AsNumber(), env.step_count()) << e;
    // A flip is the torso below the threshold before the time limit.
    const bool fell = env.robot_pos()[2] < kAntFlipHeightM;
    EXPECT_EQ(fell, env.step_count() < 1000) << e;
    flipped += fell;
    total += env.step_count();
  }
  EXPECT_EQ(flipped, 1);
  // The same episodes in high-level steps, as the trainer takes them: only the flipped one's
  // last step says it flipped (the trainer keeps it as a terminal transition).
  for (int e = 0; e < 2; ++e) {
    runner.Reset(100 + e);
    HighLevelStep h;
    while (!env.done()) h = RunHighLevelStep(&runner);
    EXPECT_EQ(steps[e].AsNumber(), env.step_count()) << e;
    EXPECT_EQ(h.flipped, env.step_count() < 1000) << e;
    EXPECT_EQ(h.time_limit, env.step_count() == 1000) << e;
    EXPECT_EQ(h.env_steps, (env.step_count() - 1) % kEnvStepsPerHighStep + 1) << e;
  }
  EXPECT_EQ(j.Get("flipped_episodes").AsNumber(), flipped);
  EXPECT_DOUBLE_EQ(j.Get("steps_mean").AsNumber(), total / 2);
  const auto text = testing::RunSemdp("eval AntGoal1 --episodes 2 --seed 100");
  EXPECT_NE(text.out.find("1 of 2 ended early by a flip"), std::string::npos) << text.out;
}

// A high-level checkpoint trained with a learned follower brings it along: eval uses it without
// --follower, an explicit --follower wins with a note, and a missing one is a clear error.
TEST(EvalCommand, UsesTheFollowerACheckpointWasTrainedWith) {
  const std::string dir = TempDir("ckpt_follower");
  std::filesystem::create_directories(dir);
  const std::string small = " --hidden 16 --random-steps 50 --eval-every 0 ";
  auto r = testing::RunSemdp("train-follower Point --steps 400" + small + "--out " + dir + "/f");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string follower = dir + "/f/checkpoint.bin";
  r = testing::RunSemdp("train PointGoal0 --steps 1000 --batch 32" + small + "--follower " +
                        follower + " --out " + dir + "/p");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string policy = dir + "/p/checkpoint.bin";
  EXPECT_EQ(ReadCheckpointHeader(policy).Get("extra").Get("follower").AsString(), follower);

  r = testing::RunSemdp("eval PointGoal0 --episodes 1 --json --policy " + policy);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Json::Parse(r.out).Get("follower").AsString(), "checkpoint.bin");

  // An explicit follower wins, with a note naming the recorded one.
  std::filesystem::copy_file(follower, dir + "/other.bin");
  r = testing::RunSemdp("eval PointGoal0 --episodes 1 --json --policy " + policy + " --follower " +
                        dir + "/other.bin");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Json::Parse(r.out).Get("follower").AsString(), "other.bin");
  EXPECT_NE(r.err.find("was trained with follower " + follower), std::string::npos) << r.err;

  std::filesystem::remove(follower);
  r = testing::RunSemdp("eval PointGoal0 --episodes 1 --policy " + policy);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("which is not here"), std::string::npos) << r.err;
  std::filesystem::remove_all(dir);
}

// eval --eps-sweep: one CSV row per eps', each the same episodes as a plain eval at that eps',
// and a plot beside it; a non-positive eps' is bad input.
TEST(EvalCommand, EpsSweepRowsAreTheEvalsAtEachEps) {
  const std::string dir = TempDir("eps_sweep");
  const auto r = testing::RunSemdp("eval MassGoal1 --episodes 1 --seed 3 --eps-sweep 0.3,0.6 " +
                                   std::string("--json --out ") + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json out = Json::Parse(r.out);
  const std::vector<Json>& rows = out.Get("sweep").AsArray();
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(out.Get("settings").Get("seed").AsNumber(), 3);
  EXPECT_FALSE(out.Get("settings").Has("eps_m"));  // each row has its own
  std::ifstream csv(dir + "/eps_sweep.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header, "eps_m,episodes,reward_mean,reward_std,cost_mean,cost_std,success_rate");
  for (int i = 0; i < 2; ++i) {
    const double eps = i == 0 ? 0.3 : 0.6;
    EXPECT_EQ(rows[i].Get("eps_m").AsNumber(), eps);
    const auto single = testing::RunSemdp("eval MassGoal1 --episodes 1 --seed 3 --json --eps " +
                                          std::to_string(eps));
    ASSERT_EQ(single.exit_code, 0) << single.err;
    const Json j = Json::Parse(single.out);
    EXPECT_DOUBLE_EQ(rows[i].Get("reward_mean").AsNumber(), j.Get("reward_mean").AsNumber());
    EXPECT_DOUBLE_EQ(rows[i].Get("cost_mean").AsNumber(), j.Get("cost_mean").AsNumber());
    ASSERT_TRUE(std::getline(csv, line));
    EXPECT_EQ(std::stod(line.substr(line.find(',', line.find(',') + 1) + 1)),
              std::round(j.Get("reward_mean").AsNumber() * 1e6) / 1e6);
  }
  EXPECT_GT(std::filesystem::file_size(dir + "/eps_sweep.png"), 1000u);
  // The text report and the progress name each eps' as given (0.325 is not rounded to 0.33).
  const auto text =
      testing::RunSemdp("eval MassGoal1 --episodes 1 --seed 3 --eps-sweep 0.325 --out " + dir);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_EQ(text.out.rfind("eps' 0.325 m  reward ", 0), 0u) << text.out;
  EXPECT_NE(text.err.find("eval: eps' 0.325, episode 1/1"), std::string::npos) << text.err;
  EXPECT_EQ(testing::RunSemdp("eval MassGoal1 --eps-sweep 0.3,0 --out " + dir).exit_code, 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace semdp::learn
