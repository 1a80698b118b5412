// semdp eval: its JSON against the loop run in-process, flips, a checkpoint's follower, the eps'
// sweep, the evaluation of a run's kept actors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/core/files.h"
#include "engine/learn/checkpoint.h"
#include "engine/learn/learned_follower.h"
#include "engine/learn/rollouts.h"
#include "engine/learn/trainer.h"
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

  // A follower's checkpoint is not a policy: each command that takes --policy says so, and
  // writes nothing. (Without the check, eval went on to an observation-size error.)
  const std::string not_policy = "is a follower checkpoint, not a policy of semdp train";
  for (const std::string& cmd :
       {"eval PointGoal0 --episodes 1 --policy " + follower,
        "eval PointGoal0 --episodes 1 --eps 0.3 --policy " + follower,
        "eval PointGoal0 --episodes 1 --eps-sweep 0.3,0.4 --out " + dir + "/sweep --policy " +
            follower,
        "eval PointGoal0 --episodes 1 --checkpoints " + dir + "/f/actors --out " + dir + "/ce",
        "screenshot PointGoal0 --size 64x48 --out " + dir + "/s.png --policy " + follower,
        "record PointGoal0 --frames 2 --size 64x48 --out " + dir + "/v.mp4 --policy " + follower}) {
    r = testing::RunSemdp(cmd);
    EXPECT_EQ(r.exit_code, 2) << cmd;
    EXPECT_NE(r.err.find(not_policy), std::string::npos) << cmd << ": " << r.err;
  }
  for (const char* out : {"/sweep", "/ce", "/s.png", "/v.mp4"})
    EXPECT_FALSE(std::filesystem::exists(dir + out)) << out;

  // A policy of another arena, found once the sweep's folder is made: that folder (and the
  // parent it needed) goes again, while a folder that was there stays.
  std::filesystem::create_directories(dir + "/was_there");
  for (const char* out : {"/new/sweep", "/was_there"}) {
    r = testing::RunSemdp("eval PointGoal1 --episodes 1 --eps-sweep 0.3,0.4 --policy " + policy +
                          " --out " + dir + out);
    EXPECT_EQ(r.exit_code, 2) << out;
    EXPECT_NE(r.err.find("was trained on PointGoal0, not PointGoal1"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/new"));
  EXPECT_TRUE(std::filesystem::is_directory(dir + "/was_there"));

  std::filesystem::remove(follower);
  r = testing::RunSemdp("eval PointGoal0 --episodes 1 --policy " + policy);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("which is not here"), std::string::npos) << r.err;
  // So do the run's kept actors, and their evaluation leaves no folder behind.
  r = testing::RunSemdp("eval PointGoal0 --episodes 1 --checkpoints " + dir + "/p/actors --out " +
                        dir + "/ce2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("which is not here"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/ce2"));
  // The rendering commands look for it too (and so fail the same way without it).
  for (const std::string& render :
       {"screenshot PointGoal0 --size 64x48 --out " + dir + "/s.png",
        "record PointGoal0 --frames 2 --size 64x48 --out " + dir + "/v.mp4"}) {
    r = testing::RunSemdp(render + " --policy " + policy);
    EXPECT_EQ(r.exit_code, 2) << render;
    EXPECT_NE(r.err.find("which is not here"), std::string::npos) << render << ": " << r.err;
  }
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

  // A signal once the first eps' is written: exit 130 after the episodes under way, and the CSV
  // and plot keep the eps' done.
  const std::string stopped = dir + "/stopped";
  const auto s = testing::SignalSemdpWhen(
      "eval MassGoal1 --episodes 10 --seed 3 --eps-sweep 0.3,0.4,0.5,0.6,0.7 --out " + stopped,
      "[ -f " + stopped + "/eps_sweep.csv ]", "TERM");
  EXPECT_EQ(s.exit_code, 130) << s.out << s.err;
  EXPECT_NE(s.err.find("the eps' done so far are kept"), std::string::npos) << s.err;
  const std::string kept = ReadFile(stopped + "/eps_sweep.csv");
  EXPECT_EQ(kept.find("\n0.300,10,"), kept.find('\n')) << kept;  // the first row: eps' 0.3
  const int rows_kept = testing::CountLines(kept) - 1;
  EXPECT_GE(rows_kept, 1) << kept;
  EXPECT_LT(rows_kept, 5) << kept;
  EXPECT_GT(std::filesystem::file_size(stopped + "/eps_sweep.png"), 1000u);

  // --resume evaluates only the eps' the JSON does not hold: the kept rows stay as they were,
  // and a new row is the plain eval at its eps'.
  const std::string ten = " --episodes 10 --seed 3 --out " + stopped;
  const Json before = Json::Parse(ReadFile(stopped + "/eps_sweep.json"));
  const auto rest =
      testing::RunSemdp("eval MassGoal1 --eps-sweep 0.3,0.4,0.5,0.6,0.7 --resume" + ten);
  ASSERT_EQ(rest.exit_code, 0) << rest.err;
  EXPECT_EQ(testing::CountLines(rest.out), 6) << rest.out;  // 5 rows and "wrote ..."
  EXPECT_NE(rest.out.find("eps' 0.3 m  reward "), std::string::npos) << rest.out;
  EXPECT_NE(rest.out.find("(kept from before)"), std::string::npos) << rest.out;
  EXPECT_EQ(rest.err.find("eps' 0.3, episode"), std::string::npos) << rest.err;
  EXPECT_NE(rest.err.find("eps' 0.7, episode 10/10"), std::string::npos) << rest.err;
  const Json after = Json::Parse(ReadFile(stopped + "/eps_sweep.json"));
  const std::vector<Json>& all = after.Get("sweep").AsArray();
  ASSERT_EQ(all.size(), 5u);
  const size_t had = before.Get("sweep").size();
  for (size_t i = 0; i < had; ++i) EXPECT_EQ(all[i].Dump(), before.Get("sweep")[i].Dump()) << i;
  EXPECT_EQ(all[4].Get("eps_m").AsNumber(), 0.7);
  const auto at07 = testing::RunSemdp("eval MassGoal1 --episodes 10 --seed 3 --json --eps 0.7");
  ASSERT_EQ(at07.exit_code, 0) << at07.err;
  EXPECT_EQ(all[4].Get("rewards").Dump(), Json::Parse(at07.out).Get("rewards").Dump());
  EXPECT_EQ(testing::CountLines(ReadFile(stopped + "/eps_sweep.csv")), 6);
  // A resumed LIST with another eps' adds it in eps' order and keeps every row it does not name.
  const auto more = testing::RunSemdp("eval MassGoal1 --eps-sweep 0.45 --resume" + ten);
  ASSERT_EQ(more.exit_code, 0) << more.err;
  const Json six = Json::Parse(ReadFile(stopped + "/eps_sweep.json"));
  ASSERT_EQ(six.Get("sweep").size(), 6u);
  EXPECT_EQ(six.Get("sweep")[2].Get("eps_m").AsNumber(), 0.45);
  for (size_t i = 0; i < 5; ++i)
    EXPECT_EQ(six.Get("sweep")[i < 2 ? i : i + 1].Dump(), all[i].Dump()) << i;
  // A row that lacks what the files are made of is found before any episode, and the JSON
  // stays as it was.
  Json tampered = six;
  Json rows_without = Json::Array();
  for (size_t i = 0; i < 6; ++i) {
    Json r = Json::Object();
    for (const auto& [key, value] : six.Get("sweep")[i].Items())
      if (!(i == 1 && key == "rewards")) r.Set(key, value);
    rows_without.Push(r);
  }
  tampered.Set("sweep", rows_without);
  WriteFileAtomic(stopped + "/eps_sweep.json", tampered.Dump());
  const auto lacking = testing::RunSemdp("eval MassGoal1 --eps-sweep 0.35 --resume" + ten);
  EXPECT_EQ(lacking.exit_code, 2) << lacking.err;
  EXPECT_EQ(testing::CountLines(lacking.err), 1) << lacking.err;
  EXPECT_NE(lacking.err.find("sweep[1]: JSON object has no key 'rewards'"), std::string::npos)
      << lacking.err;
  EXPECT_EQ(ReadFile(stopped + "/eps_sweep.json"), tampered.Dump());
  WriteFileAtomic(stopped + "/eps_sweep.json", six.Dump());
  // Not the same episodes, settings or policy, nothing to resume, or a corrupt file: bad input,
  // one line, and no folder left behind.
  for (const std::string& other :
       {std::string(" --episodes 9 --seed 3"), std::string(" --episodes 10 --seed 4"),
        std::string(" --episodes 10 --seed 3 --margin 0.1"),
        std::string(" --episodes 10 --seed 3 --policy random")}) {
    const auto b =
        testing::RunSemdp("eval MassGoal1 --eps-sweep 0.3 --resume --out " + stopped + other);
    EXPECT_EQ(b.exit_code, 2) << other << ": " << b.err;
    EXPECT_NE(b.err.find("was run with other"), std::string::npos) << other << ": " << b.err;
  }
  const auto nothing =
      testing::RunSemdp("eval MassGoal1 --eps-sweep 0.3 --resume --out " + dir + "/fresh/sweep");
  EXPECT_EQ(nothing.exit_code, 2);
  EXPECT_NE(nothing.err.find("--resume: no " + dir + "/fresh/sweep/eps_sweep.json"),
            std::string::npos)
      << nothing.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/fresh"));
  WriteFileAtomic(stopped + "/eps_sweep.json", "{\"env\": ");
  const auto corrupt = testing::RunSemdp("eval MassGoal1 --eps-sweep 0.3 --resume" + ten);
  EXPECT_EQ(corrupt.exit_code, 2) << corrupt.err;
  EXPECT_EQ(testing::CountLines(corrupt.err), 1) << corrupt.err;
  std::filesystem::remove_all(dir);
}

// eval --checkpoints: one row per actor the run kept (or per --every env steps), each the plain
// eval of that actor on the same episodes, a CSV and a plot beside them; options that conflict
// or are out of range are bad input.
TEST(EvalCommand, CheckpointRowsAreTheEvalsOfEachKeptActor) {
  const std::string dir = TempDir("ckpt_sweep");
  Trainer(ShortRun(dir, 3000, /*eval_every=*/0)).Run([](const TrainProgress&) {});
  const std::string actors = dir + "/actors";
  const auto r = testing::RunSemdp("eval PointGoal1 --checkpoints " + actors +
                                   " --episodes 2 --seed 7 --threads 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json out = Json::Parse(r.out);
  EXPECT_EQ(out.Get("episodes").AsNumber(), 2);
  EXPECT_EQ(out.Get("settings").Get("seed").AsNumber(), 7);
  const std::vector<Json>& rows = out.Get("rows").AsArray();
  ASSERT_EQ(rows.size(), 3u);
  std::ifstream csv(actors + "/checkpoint_evals.csv");  // the default --out: DIR
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line,
            "env_steps,episodes,reward_mean,reward_std,reward_se,cost_mean,cost_std,cost_se,"
            "success_rate,flipped_episodes,actor");
  for (int i = 0; i < 3; ++i) {
    const Json& row = rows[i];
    EXPECT_EQ(row.Get("env_steps").AsNumber(), 1000 * (i + 1));
    EXPECT_EQ(row.Get("follower").AsString(), "analytic");
    const std::string policy = row.Get("policy").AsString();
    const auto single =
        testing::RunSemdp("eval PointGoal1 --episodes 2 --seed 7 --json --policy " + policy);
    ASSERT_EQ(single.exit_code, 0) << single.err;
    const Json j = Json::Parse(single.out);
    for (const char* key : {"reward_mean", "reward_se", "cost_mean", "success_rate"})
      EXPECT_DOUBLE_EQ(row.Get(key).AsNumber(), j.Get(key).AsNumber()) << key << " " << i;
    ASSERT_TRUE(std::getline(csv, line));
    EXPECT_EQ(line.substr(0, line.find(',')), std::to_string(1000 * (i + 1)));
    EXPECT_EQ(line.substr(line.rfind(',') + 1), std::filesystem::path(policy).filename().string());
    const size_t third = line.find(',', line.find(',') + 1) + 1;
    EXPECT_EQ(std::stod(line.substr(third)),
              std::round(j.Get("reward_mean").AsNumber() * 1e6) / 1e6);
  }
  EXPECT_FALSE(std::getline(csv, line));
  EXPECT_GT(std::filesystem::file_size(actors + "/checkpoint_evals.png"), 1000u);
  // The JSON beside them is what --json printed.
  EXPECT_EQ(Json::Parse(ReadFile(actors + "/checkpoint_evals.json")).Dump(), out.Dump());

  // The run goes on to 4000 env steps; --resume evaluates only its new actor and keeps the
  // rows before as they were.
  TrainOptions more = ShortRun(dir, 4000);
  more.eval_every = 0;
  more.resume = true;
  Trainer(more).Run([](const TrainProgress&) {});
  const std::string same = " --episodes 2 --seed 7 --threads 2";
  const auto resumed =
      testing::RunSemdp("eval PointGoal1 --checkpoints " + actors + same + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  std::vector<std::string> lines;
  std::istringstream text(resumed.out);
  for (std::string l; std::getline(text, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 5u) << resumed.out;  // 4 rows and "wrote ..."
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(lines[i].rfind(std::to_string(1000 * (i + 1)) + " env steps  reward ", 0), 0u)
        << lines[i];
    const bool kept = lines[i].find("  (kept from before)") == lines[i].size() - 20;
    EXPECT_EQ(kept, i < 3) << lines[i];
  }
  EXPECT_EQ(resumed.err.find("actor 1/4"), std::string::npos) << resumed.err;
  EXPECT_NE(resumed.err.find("actor 4/4 at 4000 env steps"), std::string::npos) << resumed.err;
  const Json after = Json::Parse(ReadFile(actors + "/checkpoint_evals.json"));
  const std::vector<Json>& rows4 = after.Get("rows").AsArray();
  ASSERT_EQ(rows4.size(), 4u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(rows4[i].Dump(), rows[i].Dump()) << i;
  const auto fourth = testing::RunSemdp("eval PointGoal1 --episodes 2 --seed 7 --json --policy " +
                                        rows4[3].Get("policy").AsString());
  ASSERT_EQ(fourth.exit_code, 0) << fourth.err;
  EXPECT_EQ(rows4[3].Get("rewards").Dump(), Json::Parse(fourth.out).Get("rewards").Dump());
  // Not the same episodes or settings, nothing to resume, or a corrupt file: bad input.
  for (const std::string& other :
       {std::string(" --episodes 3 --seed 7"), std::string(" --episodes 2 --seed 8"),
        std::string(" --episodes 2 --seed 7 --eps 0.4")}) {
    const auto b =
        testing::RunSemdp("eval PointGoal1 --checkpoints " + actors + other + " --resume");
    EXPECT_EQ(b.exit_code, 2) << other << ": " << b.err;
    EXPECT_NE(b.err.find("was run with other"), std::string::npos) << b.err;
  }
  const auto nothing = testing::RunSemdp("eval PointGoal1 --checkpoints " + actors + same +
                                         " --resume --out " + dir + "/fresh");
  EXPECT_EQ(nothing.exit_code, 2);
  EXPECT_NE(nothing.err.find("--resume: no " + dir + "/fresh/checkpoint_evals.json"),
            std::string::npos)
      << nothing.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/fresh"));  // no empty folder left
  // A row without the follower it was run with is refused before any episode.
  Json tampered = after;
  Json rows_without = Json::Array();
  for (size_t i = 0; i < 4; ++i) {
    Json r = Json::Object();
    for (const auto& [key, value] : rows4[i].Items())
      if (!(i == 0 && key == "follower")) r.Set(key, value);
    rows_without.Push(r);
  }
  WriteFileAtomic(actors + "/checkpoint_evals.json", tampered.Set("rows", rows_without).Dump());
  const auto lacking =
      testing::RunSemdp("eval PointGoal1 --checkpoints " + actors + same + " --resume");
  EXPECT_EQ(lacking.exit_code, 2) << lacking.err;
  EXPECT_NE(lacking.err.find("rows[0]: JSON object has no key 'follower'"), std::string::npos)
      << lacking.err;
  EXPECT_EQ(lacking.err.find("episode"), std::string::npos) << lacking.err;
  WriteFileAtomic(actors + "/checkpoint_evals.json", "{\"env\": ");
  const auto corrupt =
      testing::RunSemdp("eval PointGoal1 --checkpoints " + actors + same + " --resume");
  EXPECT_EQ(corrupt.exit_code, 2) << corrupt.err;
  EXPECT_EQ(testing::CountLines(corrupt.err), 1) << corrupt.err;

  // --every 3000: the first actor at or past 3000, and the last; the text report, one line each.
  const auto thin = testing::RunSemdp("eval PointGoal1 --checkpoints " + actors +
                                      " --every 3000 --episodes 1 --out " + dir + "/thin");
  ASSERT_EQ(thin.exit_code, 0) << thin.err;
  EXPECT_EQ(thin.out.rfind("3000 env steps  reward ", 0), 0u) << thin.out;
  EXPECT_NE(thin.out.find("\n4000 env steps  reward "), std::string::npos) << thin.out;
  EXPECT_EQ(thin.out.find("000 env steps", 10), thin.out.find("\n4000 env steps") + 2) << thin.out;
  EXPECT_NE(thin.err.find("eval: actor 2/2 at 4000 env steps, eps' 0.5, episode 1/1"),
            std::string::npos)
      << thin.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/thin/checkpoint_evals.csv"));

  // A signal once the first actor's row is written: exit 130 after the episodes under way, the
  // rows done are kept, and --resume evaluates only the rest.
  const std::string stopped = dir + "/stopped", eight = " --episodes 8 --out " + stopped;
  const auto s = testing::SignalSemdpWhen("eval PointGoal1 --checkpoints " + actors + eight,
                                          "[ -f " + stopped + "/checkpoint_evals.json ]", "TERM");
  EXPECT_EQ(s.exit_code, 130) << s.out << s.err;
  EXPECT_NE(s.err.find("the actors evaluated so far are kept"), std::string::npos) << s.err;
  const size_t kept =
      Json::Parse(ReadFile(stopped + "/checkpoint_evals.json")).Get("rows").AsArray().size();
  EXPECT_GE(kept, 1u);
  EXPECT_LT(kept, 4u);
  const auto rest =
      testing::RunSemdp("eval PointGoal1 --checkpoints " + actors + eight + " --resume");
  ASSERT_EQ(rest.exit_code, 0) << rest.err;
  EXPECT_EQ(testing::CountLines(rest.out), 5) << rest.out;
  EXPECT_EQ(rest.err.find("actor 1/4"), std::string::npos) << rest.err;
  EXPECT_NE(rest.err.find("actor 4/4"), std::string::npos) << rest.err;

  for (const std::string& bad : std::vector<std::string>{
           "PointGoal1 --checkpoints " + actors + " --policy scripted",
           "PointGoal1 --checkpoints " + actors + " --eps-sweep 0.4", "PointGoal1 --every 1000",
           "PointGoal1 --resume", "PointGoal1 --checkpoints " + actors + " --every -1",
           "PointGoal0 --checkpoints " + actors, "PointGoal1 --checkpoints " + dir + "/none"}) {
    const auto b = testing::RunSemdp("eval " + bad + " --episodes 1 --out " + dir + "/bad");
    EXPECT_EQ(b.exit_code, 2) << bad << ": " << b.err;
    EXPECT_EQ(testing::CountLines(b.err), 1) << bad << ": " << b.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/bad")) << bad;
  }
  EXPECT_NE(testing::RunSemdp("eval PointGoal0 --checkpoints " + actors).err.find("PointGoal1"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace semdp::learn
