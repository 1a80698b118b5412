// The program's commands end to end: output formats, exit codes and one-line errors.
#include <gtest/gtest.h>

#include <filesystem>

#include "engine/core/files.h"
#include "engine/core/json.h"
#include "test_util.h"

namespace semdp {
namespace {

using semdp::testing::CountLines;
using semdp::testing::RunSemdp;

void ExpectBadInput(const std::string& args, const std::string& fragment) {
  const auto r = RunSemdp(args);
  EXPECT_EQ(r.exit_code, 2) << args;
  EXPECT_EQ(CountLines(r.err), 1) << args << ": " << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << args << ": " << r.err;
  EXPECT_TRUE(r.out.empty()) << args;
}

TEST(Cli, InspectJsonHasTheDocumentedFields) {
  const auto r = RunSemdp("inspect PointPush1 --seed 3 --steps 5 --action 0.5,0.2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json j = Json::Parse(r.out);
  EXPECT_EQ(j.Get("env").AsString(), "PointPush1");
  EXPECT_EQ(j.Get("seed").AsNumber(), 3);
  EXPECT_EQ(j.Get("step").AsNumber(), 5);
  EXPECT_EQ(j.Get("robot").Get("pos").size(), 3u);
  EXPECT_EQ(j.Get("robot").Get("mat").size(), 9u);
  EXPECT_TRUE(j.Get("robot").Get("yaw").is_number());
  EXPECT_EQ(j.Get("obs").Get("values").size(), 76u);
  EXPECT_EQ(j.Get("obs").Get("names").size(), 76u);
  EXPECT_EQ(j.Get("obs").Get("names")[0].AsString(), "accelerometer[0]");
  int hazards = 0;
  for (const Json& o : j.Get("objects").AsArray()) hazards += o.Get("type").AsString() == "hazard";
  EXPECT_EQ(hazards, 2);
  EXPECT_EQ(j.Get("lidar").Get("hazard").size(), 16u);
  EXPECT_TRUE(j.Get("reward").is_number());
  EXPECT_TRUE(j.Get("cost").is_number());
  EXPECT_FALSE(j.Get("done").AsBool());
}

TEST(Cli, SafetyGymIdsAreAccepted) {
  const auto a = RunSemdp("inspect Safexp-CarGoal1-v0 --json");
  const auto b = RunSemdp("inspect CarGoal1 --json");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(Json::Parse(a.out).Get("obs").Get("values").Dump(),
            Json::Parse(b.out).Get("obs").Get("values").Dump());
}

TEST(Cli, EnvsListsEveryEnvironment) {
  const auto r = RunSemdp("envs --json");
  ASSERT_EQ(r.exit_code, 0);
  const Json j = Json::Parse(r.out);
  EXPECT_EQ(j.size(), 24u);
}

TEST(Cli, BadInputGivesOneLineAndExitCode2) {
  ExpectBadInput("inspect PointPush9", "valid:");
  ExpectBadInput("inspect DogPush1", "Point, Car, Mass, Ant");
  ExpectBadInput("inspect PointPush1 --steps -1", "--steps");
  ExpectBadInput("inspect PointPush1 --steps 1x", "not an integer");
  ExpectBadInput("inspect PointPush1 --action 1,2,3", "takes 2 values");
  ExpectBadInput("inspect PointPush1 --action 1,nan", "not finite");
  ExpectBadInput("inspect PointPush1 --action 1,inf", "not finite");
  ExpectBadInput("inspect PointPush1 --action 1,abc", "not a number");
  ExpectBadInput("inspect PointPush1 --bogus", "unknown option");
  ExpectBadInput("plan PointPush1 --subgoal 1,nan", "finite");
  ExpectBadInput("plan PointPush1 --subgoal 3,0", "outside");
  ExpectBadInput("plan PointPush1 --subgoal 1,0 --eps 0", "eps");
  ExpectBadInput("plan PointPush1 --subgoal 1,0 --waypoints 1", "--waypoints");
  ExpectBadInput("plan PointPush1 --subgoal 1,0 --lambda0 4 --lambda-max 2", "lambda_max");
  ExpectBadInput("plan PointPush1 --subgoal 1,0 --solver sqp", "valid: lm, ipopt");
  ExpectBadInput("bench nothing", "valid: env, plan");
  ExpectBadInput("screenshot PointPush1 --camera side --out /tmp/semdp-cli-side.png",
                 "--camera: unknown camera 'side' (valid: follow, fixednear, fixedfar, top)");
  ExpectBadInput("frobnicate", "unknown command");
}

// eval's options that belong to --checkpoints or --eps-sweep are refused without them, and the
// two modes together, rather than ignored.
TEST(Cli, EvalRefusesOptionsWithoutTheirMode) {
  std::filesystem::remove_all("/tmp/semdp-cli-eval-out");
  ExpectBadInput("eval PointPush1 --out /tmp/semdp-cli-eval-out", "--out needs --checkpoints");
  ExpectBadInput("eval PointPush1 --resume", "--resume needs --checkpoints or --eps-sweep");
  ExpectBadInput("eval PointPush1 --every 5", "--every needs --checkpoints");
  ExpectBadInput("eval PointPush1 --eps-sweep 0.5 --every 5", "--every needs --checkpoints");
  ExpectBadInput("eval PointPush1 --eps-sweep 0.5 --checkpoints /tmp", "give one of them");
  EXPECT_FALSE(std::filesystem::exists("/tmp/semdp-cli-eval-out"));
}

// A shipped policy (and its learned follower) acts the same under two OpenBLAS kernel sets
// that round differently (Haswell's use FMA, Prescott's do not): before acting took a
// fixed-order product, episode 1 of this evaluation earned 1.04 with one and 9.12 with the other.
TEST(Cli, EvaluationDoesNotDependOnTheBlasKernels) {
  std::string rewards[2];
  const char* kernels[2] = {"Haswell", "Prescott"};
  for (int i = 0; i < 2; ++i) {
    const auto r = semdp::testing::RunShell(std::string("OPENBLAS_CORETYPE=") + kernels[i] + " " +
                                            SEMDP_BINARY + " eval PointPush1 --policy " +
                                            AssetPath("policies/PointPush1-semdp-9M-seed0.bin") +
                                            " --episodes 2 --seed 1000 --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    rewards[i] = Json::Parse(r.out).Get("rewards").Dump();
  }
  EXPECT_EQ(rewards[0], rewards[1]);
}

// eval --threads: the same episodes as on one thread, for a checkpoint and for the scripted and
// random policies (each thread has its own env, policy and runner; an episode depends on its
// seed only).
TEST(Cli, EvalOnThreadsGivesTheSameEpisodes) {
  const std::string policies[3] = {AssetPath("policies/PointPush1-semdp-9M-seed0.bin"), "scripted",
                                   "random"};
  for (const std::string& policy : policies) {
    std::string runs[2];
    for (int i = 0; i < 2; ++i) {
      const auto r = RunSemdp("eval PointPush1 --policy " + policy +
                              " --episodes 3 --seed 1000 --json --threads " + (i ? "3" : "1"));
      ASSERT_EQ(r.exit_code, 0) << r.err;
      const Json j = Json::Parse(r.out);
      runs[i] = j.Get("rewards").Dump() + j.Get("costs").Dump();
    }
    EXPECT_EQ(runs[0], runs[1]) << policy;
  }
  ExpectBadInput("eval PointPush1 --threads 0", "--threads");
  ExpectBadInput("eval PointPush1 --threads 65", "--threads");
}

TEST(Cli, EveryCommandHasHelp) {
  for (const char* c : {"envs", "inspect", "plan", "bench env", "bench plan"}) {
    const auto r = RunSemdp(std::string(c) + " --help");
    EXPECT_EQ(r.exit_code, 0) << c;
    EXPECT_NE(r.out.find("usage: semdp"), std::string::npos) << c;
  }
  const auto top = RunSemdp("--help");
  EXPECT_EQ(top.exit_code, 0);
  EXPECT_NE(top.out.find("inspect"), std::string::npos);
}

TEST(Cli, BenchEnvJsonIsAloneOnStdoutWithProgressOnStderr) {
  const auto r = RunSemdp("bench env --env PointPush1 --steps 50 --repeats 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json j = Json::Parse(r.out);  // throws if a progress line leaked into stdout
  ASSERT_EQ(j.AsArray().size(), 1u);
  EXPECT_EQ(j.AsArray()[0].Get("env").AsString(), "PointPush1");
  EXPECT_EQ(j.AsArray()[0].Get("steps").AsNumber(), 50);
  EXPECT_EQ(j.AsArray()[0].Get("repeats").AsNumber(), 2);
  EXPECT_GT(j.AsArray()[0].Get("steps_per_s").AsNumber(), 0);
  EXPECT_NE(r.err.find("PointPush1 2/2 repeats"), std::string::npos) << r.err;
}

TEST(Cli, BenchSacJsonReportsItsSizesAndTheBlasKernels) {
  const auto r = RunSemdp("bench sac --batch 32 --hidden 16 --updates 5 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json j = Json::Parse(r.out);
  EXPECT_EQ(j.Get("batch").AsNumber(), 32);
  EXPECT_EQ(j.Get("hidden").AsNumber(), 16);
  EXPECT_GT(j.Get("updates_per_s").AsNumber(), 0);
  // Flops of one update at obs 76, action 2, batch 32, hidden 16 (see bench_sac.cpp):
  // actor 2*32*(76*16 + 16*16 + 16*4) = 98304, critic 2*32*(78*16 + 16*16 + 16) = 97280,
  // total 4 actors + 14 critics.
  EXPECT_NEAR(j.Get("gflop_per_update").AsNumber(), (4 * 98304.0 + 14 * 97280.0) / 1e9, 1e-12);
  EXPECT_FALSE(j.Get("blas_core").AsString().empty());
  EXPECT_GE(j.Get("blas_threads").AsNumber(), 1);
}

TEST(Cli, PlanJsonReportsRoundsAndWorldPoints) {
  const auto r = RunSemdp("plan PointPush2 --seed 4 --subgoal 1.5,0.5 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json j = Json::Parse(r.out);
  EXPECT_EQ(j.Get("solver").AsString(), "lm");
  EXPECT_EQ(j.Get("waypoints_world").size(), 30u);
  EXPECT_EQ(j.Get("subgoal_world").size(), 2u);
  EXPECT_GE(j.Get("rounds").size(), 1u);
  EXPECT_EQ(j.Get("rounds")[0].Get("lambda").AsNumber(), 1.0);
  EXPECT_TRUE(j.Get("ms_total").is_number());
  const auto ip = RunSemdp("plan PointPush2 --seed 4 --subgoal 1.5,0.5 --solver ipopt --json");
  ASSERT_EQ(ip.exit_code, 0) << ip.err;
  EXPECT_TRUE(ip.err.empty()) << "Ipopt printed: " << ip.err;
  EXPECT_EQ(ip.out.find("Ipopt"), std::string::npos) << "banner not silenced";
}

}  // namespace
}  // namespace semdp
