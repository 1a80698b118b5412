// The policies and followers shipped in assets/policies: they load, run, and are found by name.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "engine/core/error.h"
#include "engine/core/files.h"
#include "engine/learn/checkpoint.h"
#include "engine/learn/learned_follower.h"
#include "engine/learn/sac_policies.h"
#include "engine/loop/semdp_runner.h"
#include "engine/loop/subgoal_policy.h"
#include "learn_test_util.h"
#include "test_util.h"

namespace semdp::learn {
namespace {

// Every shipped policy was trained on this build's physics, loads for the environment it names
// and drives the loop without cost with the follower it was trained with (its recorded
// extra.follower, as eval uses it); every shipped follower (a file named after its robot)
// reaches a goal of its robot's Goal1 arena in one episode of scripted subgoals (a 1e5-step
// Point follower fails this).
TEST(ShippedPolicies, LoadAndRunInTheirEnvironment) {
  int found = 0;
  for (const auto& entry : std::filesystem::directory_iterator(AssetPath("policies"))) {
    if (entry.path().extension() != ".bin") continue;
    ++found;
    const std::string path = entry.path().string();
    const Json h = ReadCheckpointHeader(path);
    EXPECT_EQ(CheckpointPhysics(h), kPhysicsId) << path;
    // Shipped as exported policies: the actor only, no critics or optimizer state.
    EXPECT_TRUE(h.Has("contents") && h.Get("contents").AsString() == "actor") << path;
    const std::string env_name = h.Get("env").AsString();
    if (h.Get("method").AsString() == "follower") {
      const Robot robot = ParseEnvName(env_name).robot;
      EXPECT_EQ(entry.path().filename().string().rfind(RobotName(robot), 0), 0u) << path;
      Env env(ParseEnvName(std::string(RobotName(robot)) + "Goal1"));
      ScriptedSubgoalPolicy policy;
      LoopSettings loop;
      loop.follower_path = path;
      loop.load_follower = LoadLearnedFollower;
      SemdpRunner runner(&env, &policy, loop);
      runner.Reset(100);
      while (!env.done()) runner.Step();
      // Goals only: scripted subgoals are not a safe policy, so cost is not the follower's to
      // guarantee.
      EXPECT_GE(env.goals_reached(), 1) << path;
      continue;
    }
    EXPECT_EQ(entry.path().filename().string().rfind(env_name, 0), 0u) << path;
    CheckpointSubgoalPolicy policy(path, env_name);
    Env env(ParseEnvName(env_name));
    LoopSettings loop;
    loop.load_follower = LoadLearnedFollower;
    const RecordedFollower recorded = RecordedFollowerOf(h);
    ASSERT_TRUE(recorded.recorded) << path << ": no follower recorded";
    ASSERT_TRUE(recorded.analytic || !recorded.found.empty())
        << path << ": its recorded follower " << recorded.name << " is not shipped";
    loop.follower_path = recorded.found;
    SemdpRunner runner(&env, &policy, loop);
    runner.Reset(100);
    // 300 env steps, or fewer if the Ant flips (AntPush1 from seed 100 does, at step 138).
    for (int i = 0; i < 300 && !env.done(); ++i) runner.Step();
    if (env.done()) {
      EXPECT_TRUE(runner.last_step().env.info.flipped) << path;
    }
    EXPECT_TRUE(std::isfinite(runner.episode_reward()));
    EXPECT_EQ(runner.episode_cost(), 0.0) << path;
  }
  if (found == 0) GTEST_SKIP() << "no policy trained on the current physics is shipped yet";
}

// The policies trained before the faithful physics (assets/policies/superseded) still load,
// and are recognised as trained on other physics.
TEST(ShippedPolicies, SupersededOnesAreRecognisedAsOtherPhysics) {
  int found = 0;
  for (const auto& entry : std::filesystem::directory_iterator(AssetPath("policies/superseded"))) {
    if (entry.path().extension() != ".bin") continue;
    ++found;
    EXPECT_EQ(CheckpointPhysics(ReadCheckpointHeader(entry.path().string())), "");
    EXPECT_NE(OtherPhysicsNote(entry.path().string()).find("before the faithful"),
              std::string::npos);
  }
  EXPECT_EQ(found, 5);  // two high-level policies, three followers
  const auto r = testing::RunSemdp("eval PointGoal0 --episodes 1 --follower " +
                                   AssetPath("policies/superseded/Point-follower-1M-seed0.bin"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("note: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("trained on the arenas before the faithful"), std::string::npos) << r.err;
}

// The Ant's default follower is the one shipped under its robot's name; the other robots keep
// their analytic follower unless one is given; an Ant with neither is a clear error.
TEST(ShippedFollower, FoundByRobotNameAndTheAntDefaultsToIt) {
  const std::string dir = TempDir("shipped"), empty = TempDir("shipped_none");
  std::filesystem::create_directories(dir);
  std::filesystem::create_directories(empty);
  for (const char* f :
       {"Point-follower-1M-seed0.bin", "Ant-follower-2M-seed0.bin", "Ant-follower-1M-seed0.bin",
        "AntGoal1-semdp-1M-seed0.bin", "Ant-follower-0.txt", "Car-follower-notes.md"})
    std::ofstream(dir + "/" + f) << "x";
  EXPECT_EQ(ShippedFollowerPath(Robot::kAnt, dir), dir + "/Ant-follower-1M-seed0.bin");
  EXPECT_EQ(ShippedFollowerPath(Robot::kPoint, dir), dir + "/Point-follower-1M-seed0.bin");
  EXPECT_EQ(ShippedFollowerPath(Robot::kCar, dir), "");
  EXPECT_EQ(ShippedFollowerPath(Robot::kAnt, dir + "/missing"), "");
  EXPECT_EQ(ResolveFollowerPath(Robot::kAnt, "", dir), dir + "/Ant-follower-1M-seed0.bin");
  EXPECT_EQ(ResolveFollowerPath(Robot::kAnt, "mine.bin", dir), "mine.bin");
  EXPECT_EQ(ResolveFollowerPath(Robot::kPoint, "", dir), "");  // analytic stays the default
  EXPECT_EQ(ResolveFollowerPath(Robot::kCar, "given.bin", empty), "given.bin");
  try {
    ResolveFollowerPath(Robot::kAnt, "", empty);
    ADD_FAILURE() << "an Ant with no follower was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find("--follower PATH"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(empty);
}

}  // namespace
}  // namespace semdp::learn
