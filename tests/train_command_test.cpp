// semdp train and train-follower: signals, resume banners and notes, recorded task flags, bad
// input.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "engine/learn/checkpoint.h"
#include "engine/learn/learned_follower.h"
#include "learn_test_util.h"
#include "test_util.h"

namespace semdp::learn {
namespace {

// A signal stops the run at the next episode end with a checkpoint there; exit 130.
TEST(TrainCommand, SigtermStopsAtAnEpisodeEndWithACheckpoint) {
  const std::string dir = TempDir("sigterm");
  // Once the first episode is logged the handler is surely in place.
  const auto r = testing::SignalSemdpWhen(
      "train PointGoal1 --steps 1000000 --hidden 16 --batch "
      "32 --random-steps 50 --eval-every 0 --out " +
          dir,
      "[ -f " + dir + "/log.csv ]", "TERM");
  EXPECT_EQ(r.exit_code, 130) << r.out << r.err;
  EXPECT_NE(r.out.find("stopped on request"), std::string::npos) << r.out;
  const Json h = ReadCheckpointHeader(dir + "/checkpoint.bin");
  const long long steps = static_cast<long long>(h.Get("env_steps").AsNumber());
  EXPECT_GT(steps, 0);
  EXPECT_LT(steps, 1000000);
  EXPECT_EQ(steps % 1000, 0);  // an episode end
  EXPECT_FALSE(h.Get("extra").Get("mid_episode").AsBool());
  std::filesystem::remove_all(dir);
}

// A small, quick follower-training command (uniform actions, tiny networks, nothing kept but
// the log and the checkpoint); the caller adds --steps and the options under test.
std::string TinyFollowerRun(const std::string& robot, const std::string& dir) {
  return std::string(SEMDP_BINARY) + " train-follower " + robot +
         " --hidden 16 --random-steps 500 --eval-every 0 --no-replay --no-actors --out " + dir;
}

// A resumed Ant follower run keeps its checkpoint's flip rule and penalty, and its banner says
// those, not the command line's defaults.
TEST(TrainCommand, ResumeBannerShowsTheCheckpointsFlipRule) {
  const std::string dir = TempDir("flipbanner");
  const std::string run = TinyFollowerRun("Ant", dir);
  const std::string rule = "terminal mask 1 (--flip-not-terminal), flip penalty 5)";
  auto r = testing::RunShell(run + " --steps 200 --flip-penalty 5 --flip-not-terminal");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find(rule), std::string::npos) << r.err;
  r = testing::RunShell(run + " --steps 300 --resume");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string banner = r.err.substr(0, r.err.find('\n'));
  EXPECT_NE(banner.find(rule), std::string::npos) << banner;
  EXPECT_NE(r.err.find("note: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("flip penalty 5, so the resumed run keeps it"), std::string::npos) << r.err;
  const Json extra = ReadCheckpointHeader(dir + "/checkpoint.bin").Get("extra");
  EXPECT_EQ(extra.Get("flip_penalty").AsNumber(), 5);
  EXPECT_FALSE(extra.Get("flip_terminal").AsBool());
  std::filesystem::remove_all(dir);
}

// An SE-MDP Ant run without the terminal rule drops the high-level step a flip cuts short
// (KeepHighLevelTransition's test) instead of storing it with mask 1; its banner and a resume's
// note say that, not the mask-1 wording of the other methods.
TEST(TrainCommand, SemdpAntRunSaysItDropsTheStepAFlipCutsShort) {
  const std::string dir = TempDir("semdpflip");
  const std::string run = std::string(SEMDP_BINARY) +
                          " train AntPush1 --hidden 16 --batch 32 --random-steps 50 "
                          "--eval-every 0 --no-replay --no-actors --out " +
                          dir;
  const std::string rule =
      "; the high-level step a flip cuts short is dropped (--flip-not-terminal)";
  auto r = testing::RunShell(run + " --steps 20 --flip-not-terminal");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.substr(0, r.err.find('\n')).find(rule), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("terminal mask 1"), std::string::npos) << r.err;
  r = testing::RunShell(run + " --steps 40 --resume");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.substr(0, r.err.find('\n')).find(rule), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("note: the checkpoint drops the high-level steps that Ant flips cut "
                       "short, so the resumed run keeps doing that"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(
      ReadCheckpointHeader(dir + "/checkpoint.bin").Get("extra").Get("flip_terminal").AsBool());
  std::filesystem::remove_all(dir);
}

// A follower-task flag of train-follower (a Point run): recorded as `key` in the checkpoint's
// extra, named in the banner as `banner`, kept with the note `kept` by a resume without it
// (`resumed` then checks the resumed run's directory), and recorded false by a run without it.
void ExpectFollowerFlagRecordedAndKept(const std::string& flag, const std::string& key,
                                       const std::string& banner, const std::string& kept,
                                       const std::function<void(const std::string&)>& resumed) {
  const std::string dir = TempDir("flag" + key);
  const std::string run = TinyFollowerRun("Point", dir);
  const auto flag_of = [&] {
    return ReadCheckpointHeader(dir + "/checkpoint.bin").Get("extra").Get(key).AsBool();
  };
  auto r = testing::RunShell(run + " --steps 200 " + flag);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.substr(0, r.err.find('\n')).find("; " + banner + ")"), std::string::npos)
      << r.err;
  EXPECT_TRUE(flag_of());
  r = testing::RunShell(run + " --steps 300 --resume");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.substr(0, r.err.find('\n')).find(banner), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("note: the checkpoint's follower run " + kept), std::string::npos) << r.err;
  EXPECT_TRUE(flag_of());
  resumed(dir);
  std::filesystem::remove_all(dir);
  r = testing::RunShell(run + " --steps 200");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find(banner), std::string::npos) << r.err;
  EXPECT_FALSE(flag_of());
  std::filesystem::remove_all(dir);
}

TEST(TrainCommand, MovingTargetsAreRecordedAndKeptOnResume) {
  ExpectFollowerFlagRecordedAndKept(
      "--moving-targets", "moving_targets", "moving targets (the loop's tracking point)",
      "trains on moving targets, so the resumed run keeps them", [](const std::string&) {});
}

// The checkpoint of a Push-arena run still names the robot's Goal0 arena, so the loop loads it
// as a follower.
TEST(TrainCommand, PushArenaIsRecordedKeptOnResumeAndLoadsAsAFollower) {
  ExpectFollowerFlagRecordedAndKept(
      "--push-arena", "push_arena", "the Push level-0 arena (a box to walk into)",
      "trains in the Push level-0 arena, so the resumed run keeps it", [](const std::string& dir) {
        const Json h = ReadCheckpointHeader(dir + "/checkpoint.bin");
        EXPECT_EQ(h.Get("env").AsString(), "PointGoal0");
        EXPECT_EQ(h.Get("env_steps").AsNumber(), 300);
        LearnedFollower follower(dir + "/checkpoint.bin", Robot::kPoint);
        Env env(ParseEnvName("PointGoal1"));
        env.reset(3);
        TrackingTarget target;
        target.world = Vec2(env.robot_xy().x + 0.3, env.robot_xy().y);
        EXPECT_EQ(follower.Act(env, target).size(), 2u);
      });
}

TEST(TrainCommand, BadInputIsAClearError) {
  auto r = testing::RunSemdp("train PointGoal1 --method ppo --out /tmp/x");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown method 'ppo'"), std::string::npos) << r.err;
  r = testing::RunSemdp("train AntGoal1 --steps 10 --follower /nonexistent.bin --out /tmp/x");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--follower: no such file"), std::string::npos) << r.err;
  r = testing::RunSemdp("eval PointGoal1 --episodes 1 --d-min 0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--d-min"), std::string::npos) << r.err;
  r = testing::RunSemdp("train-follower Mass --steps 10 --out /tmp/semdp_never");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("analytic"), std::string::npos) << r.err;
  r = testing::RunSemdp("train-follower Tank --steps 10");
  EXPECT_EQ(r.exit_code, 2);
  for (const char* penalty : {"-1", "nan", "abc"}) {
    r = testing::RunSemdp(std::string("train-follower Ant --steps 10 --flip-penalty ") + penalty +
                          " --out /tmp/semdp_never");
    EXPECT_EQ(r.exit_code, 2) << penalty;
    EXPECT_NE(r.err.find("--flip-penalty"), std::string::npos) << r.err;
  }
  r = testing::RunSemdp("eval PointGoal1 --policy /nonexistent.bin");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no such checkpoint"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace semdp::learn
