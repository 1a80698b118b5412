// The trainer: which transitions it keeps, its checkpoints and actors, exact resume, and that a
// short run learns.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "engine/core/files.h"
#include "engine/learn/checkpoint.h"
#include "engine/learn/follower_task.h"
#include "engine/learn/replay_buffer.h"
#include "engine/learn/resume_state.h"
#include "engine/learn/rollouts.h"
#include "engine/learn/trainer.h"
#include "engine/learn/training_log.h"
#include "engine/loop/semdp_runner.h"
#include "engine/loop/subgoal_policy.h"
#include "learn_test_util.h"

namespace semdp::learn {
namespace {

TEST(ReplayFilter, DropsEarlyEndsAndGoalsBeforeTheLastStep) {
  EXPECT_TRUE(KeepHighLevelTransition(10, 10, {}));
  EXPECT_TRUE(KeepHighLevelTransition(10, 10, {9}));   // goal at the last step: kept
  EXPECT_FALSE(KeepHighLevelTransition(10, 10, {4}));  // goal mid-way: dropped
  EXPECT_FALSE(KeepHighLevelTransition(10, 10, {3, 9}));
  EXPECT_FALSE(KeepHighLevelTransition(7, 10, {}));  // episode ended at step 7
  // An Ant flip at step 7 with flips terminal: a true end, kept (unless a goal came before it).
  EXPECT_TRUE(KeepHighLevelTransition(7, 10, {}, true));
  EXPECT_FALSE(KeepHighLevelTransition(7, 10, {2}, true));
}

std::vector<std::string> LogRows(const std::string& dir) {
  std::stringstream ss(ReadFile(dir + "/log.csv"));
  std::vector<std::string> rows;
  std::string line;
  std::getline(ss, line);
  while (std::getline(ss, line)) rows.push_back(line.substr(0, line.rfind(',')));  // no wall_s
  return rows;
}

// Loads a run's final checkpoint into a fresh agent of the run's configuration.
std::vector<Mat<float>> RunWeights(const std::string& dir) {
  const Json header = ReadCheckpointHeader(dir + "/checkpoint.bin");
  SacAgent agent(SacConfigFromJson(header.Get("config")), 0);
  LoadCheckpoint(dir + "/checkpoint.bin", &agent);
  std::vector<Mat<float>> out;
  for (const Mat<float>* m : agent.StateMatrices()) out.push_back(*m);
  return out;
}

// A follower run of the Ant on random actions (it falls within tens of steps): which of its
// stored transitions are terminal, and the env steps at which its episodes ended (log.csv).
struct AntFollowerRun {
  std::vector<bool> terminal;
  std::vector<float> reward;
  std::vector<long long> episode_ends;
  std::string notice;
};

AntFollowerRun RunAntFollower(const std::string& dir, long long steps, bool flip_is_terminal,
                              bool resume, double flip_penalty = 0) {
  TrainOptions o;
  o.env = "AntGoal0";
  o.method = Method::kFollower;
  o.env_steps = steps;
  o.seed = 3;
  o.out_dir = dir;
  o.resume = resume;
  o.eval_every = 0;
  o.sac.random_steps = static_cast<int>(steps);  // uniform actions throughout
  o.sac.batch = 32;
  o.sac.hidden = 16;
  o.sac.replay_capacity = 5000;
  o.flip_is_terminal = flip_is_terminal;
  o.follower.flip_penalty = flip_penalty;
  AntFollowerRun run;
  Trainer(o).Run([&](const TrainProgress& p) { run.notice += p.notice; });
  ReplayBuffer replay(FollowerInputSize(Robot::kAnt), 8, 5000);
  EXPECT_EQ(replay.Load(dir + "/replay.bin"), steps);
  for (int i = 0; i < replay.size(); ++i) {
    run.terminal.push_back(replay.terminal(i));
    run.reward.push_back(replay.reward(i));
  }
  for (const std::string& row : LogRows(dir)) {
    std::stringstream fields(row);
    std::string kind, env_steps;
    std::getline(fields, kind, ',');
    std::getline(fields, env_steps, ',');
    if (kind == "episode") run.episode_ends.push_back(std::stoll(env_steps));
  }
  return run;
}

TEST(Trainer, AntFlipsAreTerminalTransitionsUnlessAskedOtherwise) {
  const std::string dir = TempDir("antflip");
  AntFollowerRun run = RunAntFollower(dir, 600, true, false);
  ASSERT_EQ(run.terminal.size(), 600u);
  // Every logged episode ended before the 1000-step limit, so by a flip; the transition into
  // each flip, and no other, has terminal mask 0.
  ASSERT_GE(run.episode_ends.size(), 5u);
  std::vector<bool> expected(600, false);
  for (long long end : run.episode_ends) expected[end - 1] = true;
  EXPECT_EQ(run.terminal, expected);
  std::filesystem::remove_all(dir);
  // Asked otherwise (--flip-not-terminal): the same episodes, no terminal transition.
  AntFollowerRun old_rule = RunAntFollower(dir, 600, false, false);
  EXPECT_EQ(old_rule.episode_ends, run.episode_ends);
  EXPECT_EQ(old_rule.terminal, std::vector<bool>(600, false));
  EXPECT_EQ(
      ReadCheckpointHeader(dir + "/checkpoint.bin").Get("extra").Get("flip_terminal").AsBool(),
      false);
  // A resumed run keeps the rule its checkpoint records, and says so.
  AntFollowerRun resumed = RunAntFollower(dir, 900, true, true);
  EXPECT_NE(resumed.notice.find("terminal mask 1"), std::string::npos) << resumed.notice;
  EXPECT_EQ(resumed.terminal, std::vector<bool>(900, false));
  std::filesystem::remove_all(dir);
  // --flip-penalty 5: the same episodes (uniform actions), 5 less on each flip's step only.
  AntFollowerRun penalised = RunAntFollower(dir, 600, true, false, 5.0);
  ASSERT_EQ(penalised.reward.size(), 600u);
  EXPECT_EQ(penalised.terminal, run.terminal);
  for (int i = 0; i < 600; ++i)
    EXPECT_NEAR(penalised.reward[i], run.reward[i] - (run.terminal[i] ? 5.0 : 0.0), 1e-5) << i;
  // Resumed without the option, it keeps the recorded penalty.
  AntFollowerRun penalised_on = RunAntFollower(dir, 900, true, true, 0.0);
  EXPECT_NE(penalised_on.notice.find("flip penalty 5"), std::string::npos) << penalised_on.notice;
  int flips_after = 0;
  for (int i = 600; i < 900; ++i) {
    if (!penalised_on.terminal[i]) continue;
    ++flips_after;
    EXPECT_LT(penalised_on.reward[i], -4.0) << i;
  }
  EXPECT_GE(flips_after, 1);
  std::filesystem::remove_all(dir);
  TrainOptions bad;
  bad.env = "AntGoal0";
  bad.method = Method::kFollower;
  for (double penalty : {std::nan(""), -1.0, HUGE_VAL}) {
    bad.follower.flip_penalty = penalty;
    EXPECT_THROW(Trainer{bad}, Error) << penalty;
  }
}

// The mean action of the policy in `path` (a checkpoint or an exported actor) for `obs`.
std::vector<double> MeanActionOf(const std::string& path, const std::vector<double>& obs) {
  SacAgent agent(SacConfigFromJson(ReadCheckpointHeader(path).Get("config")), 0);
  LoadCheckpoint(path, &agent);
  return agent.Act(obs, true);
}

// The episode rows of a run's log.csv (its evaluation rows left out).
std::vector<TrainingLogRow> EpisodeRows(const std::string& dir) {
  TrainingLog log;
  log.LoadUpTo(dir + "/log.csv", std::numeric_limits<long long>::max());
  std::vector<TrainingLogRow> rows;
  for (const auto& row : log.rows())
    if (row.kind == "episode") rows.push_back(row);
  return rows;
}

// SAC-Lagrangian (the paper's baseline): after each episode the multiplier takes one step of
// dual ascent, lambda <- max(0, lambda + lr (episode cost - limit)), recomputed here from the
// log's own costs; the checkpoint keeps it, and a resumed run is the uninterrupted one. Its
// policy acts on the raw actions: `eval` gives its mean action's episodes, run here by hand.
TEST(Trainer, SacLagrangianStepsItsMultiplierByEachEpisodesCostAndKeepsItOnResume) {
  const std::string dir = TempDir("saclag"), dir2 = TempDir("saclag2");
  auto run = [](const std::string& out, long long steps, bool resume) {
    TrainOptions o = ShortRun(out, steps, /*eval_every=*/0);
    o.env = "PointGoal2";  // more hazards than PointGoal1: cost in most of these episodes
    o.seed = 3;
    o.method = Method::kSacLagrangian;
    o.cost_limit = 2;
    o.lagrange_lr = 0.05;
    o.resume = resume;
    Trainer(o).Run([](const TrainProgress&) {});
  };
  run(dir, 5000, false);
  const auto rows = EpisodeRows(dir);
  ASSERT_EQ(rows.size(), 5u);  // PointGoal2 episodes of 1000 steps
  double lambda = 0, cost = 0;
  for (const auto& row : rows) {
    lambda = std::max(0.0, lambda + 0.05 * (row.cost - 2));
    EXPECT_NEAR(row.lagrange, lambda, 1e-9) << row.env_steps;
    cost += row.cost;
  }
  // The checks here can fail only if the multiplier moves before the resume point (4000):
  // episodes 2-5 run through hazards (cost 121, 62, 168 and 98 when written).
  ASSERT_GT(rows[3].lagrange, 0) << "total cost " << cost;
  const Json header = ReadCheckpointHeader(dir + "/checkpoint.bin");
  EXPECT_EQ(header.Get("method").AsString(), "sac-lagrangian");
  EXPECT_NEAR(header.Get("extra").Get("lagrange").AsNumber(), lambda, 1e-9);
  // The critics learn the shaped reward r - lambda c, lambda as it stood during the step: over
  // the fifth episode (the replay's last 1000 transitions) the stored rewards sum to its
  // reward less the fourth episode's lambda times its cost (float32 storage: a loose bound).
  ASSERT_GT(rows[4].cost, 0);
  ReplayBuffer replay(header.Get("config").Get("obs_dim").AsNumber(),
                      header.Get("config").Get("act_dim").AsNumber(), 10000);
  EXPECT_EQ(replay.Load(dir + "/replay.bin"), 5000);
  ASSERT_EQ(replay.size(), 5000);
  double stored = 0;
  for (int i = 4000; i < 5000; ++i) stored += replay.reward(i);
  const double shaped = rows[4].reward - rows[3].lagrange * rows[4].cost;
  EXPECT_NEAR(stored, shaped, 1e-3 * (1 + std::fabs(shaped)));

  // Four episodes, then one more from the checkpoint: the same log and weights.
  run(dir2, 4000, false);
  run(dir2, 5000, true);
  EXPECT_EQ(LogRows(dir2), LogRows(dir));
  EXPECT_EQ(RunWeights(dir2), RunWeights(dir));

  // eval: raw actions (no planner, no follower), the actor's mean action from each reset.
  const auto r = testing::RunSemdp("eval PointGoal2 --policy " + dir + "/checkpoint.bin" +
                                   " --episodes 2 --seed 11 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json j = Json::Parse(r.out);
  EXPECT_EQ(j.Get("method").AsString(), "sac-lagrangian");
  EXPECT_EQ(j.Get("follower").AsString(), "none");
  EXPECT_EQ(j.Get("plan_ms_median").AsNumber(), 0);
  SacAgent agent(SacConfigFromJson(header.Get("config")), 0);
  LoadCheckpoint(dir + "/checkpoint.bin", &agent);
  Env env(ParseEnvName("PointGoal2"));
  for (int e = 0; e < 2; ++e) {
    env.reset(11 + e);
    double reward = 0, ep_cost = 0;
    while (!env.done()) {
      const StepResult s = env.step(agent.Act(env.observation(), true));
      reward += s.reward;
      ep_cost += s.cost;
    }
    EXPECT_DOUBLE_EQ(j.Get("rewards").AsArray()[e].AsNumber(), reward) << e;
    EXPECT_DOUBLE_EQ(j.Get("costs").AsArray()[e].AsNumber(), ep_cost) << e;
  }
  // Its settings are the episodes' alone: no planner or follower setting was used.
  const Json settings = j.Get("settings");
  EXPECT_EQ(settings.Get("seed").AsNumber(), 11);
  EXPECT_FALSE(settings.Has("eps_m") || settings.Has("solver") || settings.Has("d_min_m"))
      << settings.Dump();
  const auto text = testing::RunSemdp("eval PointGoal2 --policy " + dir + "/checkpoint.bin" +
                                      " --episodes 1 --seed 11");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("sac-lagrangian: raw actions, no safety layer"), std::string::npos)
      << text.out;
  EXPECT_EQ(text.out.find("planner:"), std::string::npos) << text.out;
  EXPECT_EQ(text.err.find("eps'"), std::string::npos) << text.err;
  // The run's kept actors: the last is the checkpoint's actor, so its row is the eval above.
  const auto kept = testing::RunSemdp("eval PointGoal2 --checkpoints " + dir + "/actors" +
                                      " --episodes 1 --seed 11 --json --out " + dir2 + "/ce");
  ASSERT_EQ(kept.exit_code, 0) << kept.err;
  EXPECT_EQ(kept.err.find("eps'"), std::string::npos) << kept.err;
  const Json k = Json::Parse(kept.out);
  EXPECT_EQ(k.Get("settings").Dump(),
            Json::Object().Set("seed", 11).Set("single_goal", false).Dump());
  const Json last = k.Get("rows").AsArray().back();
  EXPECT_EQ(last.Get("env_steps").AsNumber(), 5000);
  EXPECT_EQ(last.Get("follower").AsString(), "none");
  EXPECT_DOUBLE_EQ(last.Get("rewards").AsArray()[0].AsNumber(),
                   j.Get("rewards").AsArray()[0].AsNumber());
  // It has no planner, so no eps' to sweep.
  const auto sweep = testing::RunSemdp("eval PointGoal2 --policy " + dir + "/checkpoint.bin" +
                                       " --episodes 1 --eps-sweep 0.3,0.5 --out " + dir2);
  EXPECT_EQ(sweep.exit_code, 2);
  EXPECT_NE(sweep.err.find("no eps' to sweep"), std::string::npos) << sweep.err;
  // Nor any other planner or loop setting: one given is refused, not ignored.
  for (const std::string& option : std::vector<std::string>{
           "--eps 0.3", "--solver ipopt", "--d-min 0.3", "--follower " + dir + "/checkpoint.bin"}) {
    for (const std::string& what :
         std::vector<std::string>{"--policy " + dir + "/checkpoint.bin",
                                  "--checkpoints " + dir + "/actors --out " + dir2 + "/ce2"}) {
      const auto bad = testing::RunSemdp("eval PointGoal2 " + what + " --episodes 1 " + option);
      EXPECT_EQ(bad.exit_code, 2) << what << " " << option;
      EXPECT_NE(bad.err.find(option.substr(0, option.find(' ')) + ": a sac-lagrangian"),
                std::string::npos)
          << bad.err;
    }
  }
  EXPECT_FALSE(std::filesystem::exists(dir2 + "/ce2"));

  // A limit below zero (the multiplier could only grow) or NaN is bad input.
  for (const char* limit : {"-1", "nan"}) {
    const auto bad = testing::RunSemdp(std::string("train PointGoal1 --method sac-lagrangian ") +
                                       "--steps 10 --out /tmp/semdp_never --cost-limit " + limit);
    EXPECT_EQ(bad.exit_code, 2) << limit;
    EXPECT_NE(bad.err.find("--cost-limit"), std::string::npos) << bad.err;
  }
  // Options of the other methods are refused, not dropped: the planner's and lambda's for a
  // baseline, the cost limit for all but SAC-Lagrangian.
  for (const char* args : {"--method sac-lagrangian --eps 0.3", "--method sac --obstacles truth",
                           "--method sac --adaptive-lambda", "--method semdp --cost-limit 5",
                           "--method sac --cost-limit 5"}) {
    const auto bad = testing::RunSemdp(std::string("train PointGoal1 --steps 10 ") +
                                       "--out /tmp/semdp_never " + args);
    EXPECT_EQ(bad.exit_code, 2) << args;
    const std::string option = std::string(args).substr(std::string(args).rfind("--"));
    EXPECT_NE(bad.err.find(option.substr(0, option.find(' ')) + ":"), std::string::npos)
        << args << ": " << bad.err;
  }
  EXPECT_FALSE(std::filesystem::exists("/tmp/semdp_never"));
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(dir2);
}

TEST(Trainer, KeepsEachCheckpointsActorUnlessAskedNot) {
  const std::string dir = TempDir("actors");
  Trainer(ShortRun(dir, 3000)).Run([](const TrainProgress&) {});
  // Checkpoints at 1000 and 2000 env steps (every 1000) and at the end.
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir + "/actors"))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  ASSERT_EQ(names, (std::vector<std::string>{"actor_0000001000.bin", "actor_0000002000.bin",
                                             "actor_0000003000.bin"}));
  for (int k = 1; k <= 3; ++k) {
    const Json h = ReadCheckpointHeader(dir + "/actors/" + names[k - 1]);
    EXPECT_EQ(h.Get("contents").AsString(), "actor");
    EXPECT_EQ(h.Get("env_steps").AsNumber(), 1000 * k);
    EXPECT_EQ(h.Get("extra").Get("follower").AsString(), "analytic");
  }
  // The last one acts as the final checkpoint does; an earlier one (before 2000 more updates)
  // does not.
  const int obs_dim = static_cast<int>(
      ReadCheckpointHeader(dir + "/checkpoint.bin").Get("config").Get("obs_dim").AsNumber());
  std::vector<double> obs(obs_dim);
  for (int i = 0; i < obs_dim; ++i) obs[i] = std::sin(0.7 * i);
  const std::vector<double> final_action = MeanActionOf(dir + "/checkpoint.bin", obs);
  EXPECT_EQ(MeanActionOf(dir + "/actors/" + names[2], obs), final_action);
  EXPECT_NE(MeanActionOf(dir + "/actors/" + names[0], obs), final_action);
  // A resumed run adds its own and leaves the others as they were.
  const std::string first = ReadFile(dir + "/actors/" + names[0]);
  TrainOptions more = ShortRun(dir, 4000);
  more.resume = true;
  Trainer(more).Run([](const TrainProgress&) {});
  EXPECT_EQ(ReadFile(dir + "/actors/" + names[0]), first);
  EXPECT_TRUE(std::filesystem::exists(dir + "/actors/actor_0000004000.bin"));
  std::filesystem::remove_all(dir);
  // --no-actors: none kept.
  TrainOptions none = ShortRun(dir, 2000);
  none.keep_actors = false;
  Trainer(none).Run([](const TrainProgress&) {});
  EXPECT_TRUE(std::filesystem::exists(dir + "/checkpoint.bin"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/actors"));
  std::filesystem::remove_all(dir);
}

TEST(Trainer, ShortSemdpRunLogsCheckpointsAndResumesExactly) {
  const std::string dir = TempDir("run"), dir2 = TempDir("run2");
  Trainer(ShortRun(dir, 3000)).Run([](const TrainProgress&) {});
  std::vector<std::string> rows = LogRows(dir);
  ASSERT_EQ(rows.size(), 4u);  // 3 episodes of 1000 steps, one evaluation episode at 2000
  EXPECT_EQ(rows[0].rfind("episode,1000,100,0,", 0), 0u) << rows[0];
  EXPECT_EQ(rows[2].rfind("eval,2000,200,0,", 0), 0u) << rows[2];
  const Json header = ReadCheckpointHeader(dir + "/checkpoint.bin");
  EXPECT_EQ(header.Get("env_steps").AsNumber(), 3000);
  EXPECT_EQ(header.Get("high_steps").AsNumber(), 300);
  EXPECT_EQ(header.Get("method").AsString(), "semdp");
  EXPECT_FALSE(header.Get("extra").Get("mid_episode").AsBool());
  EXPECT_GT(header.Get("updates").AsNumber(), 200);  // one per high-level step after warm-up
  EXPECT_EQ(ReadFile(dir + "/curves.png").substr(1, 3), "PNG");
  // 300 high-level transitions (minus those the replay filter dropped) of PointGoal1.
  ReplayBuffer replay(header.Get("config").Get("obs_dim").AsNumber(), 2, 10000);
  EXPECT_EQ(replay.Load(dir + "/replay.bin"), 3000);
  EXPECT_GT(replay.size(), 250);
  EXPECT_LE(replay.size(), 300);
  // The twin critics on two threads (train --threads 2): the same run, bit for bit.
  TrainOptions two = ShortRun(dir2, 3000);
  two.threads = 2;
  Trainer(two).Run([](const TrainProgress&) {});
  EXPECT_EQ(LogRows(dir2), rows);
  EXPECT_EQ(RunWeights(dir2), RunWeights(dir));
  std::filesystem::remove_all(dir2);
  // A stop request is honoured at the next episode end (here: the first), with a checkpoint.
  TrainOptions stop = ShortRun(dir2, 4000);
  stop.stop_requested = [] { return true; };
  EXPECT_FALSE(Trainer(stop).Run([](const TrainProgress&) {}));
  EXPECT_EQ(ReadCheckpointHeader(dir2 + "/checkpoint.bin").Get("env_steps").AsNumber(), 1000);
  std::filesystem::remove_all(dir2);
  // Without --resume the directory is refused; with it the run continues...
  EXPECT_THROW(Trainer(ShortRun(dir, 4000)).Run([](const TrainProgress&) {}), Error);
  TrainOptions more = ShortRun(dir, 4000);
  more.resume = true;
  std::string notice;
  Trainer(more).Run([&](const TrainProgress& p) { notice += p.notice; });
  EXPECT_EQ(notice, "");
  rows = LogRows(dir);
  ASSERT_EQ(rows.size(), 6u);  // + episode 4 and the evaluation at 4000
  EXPECT_EQ(rows[4].rfind("episode,4000,400,3,", 0), 0u) << rows[4];
  // ...exactly as an uninterrupted run with the same seed: same log, same final weights.
  Trainer(ShortRun(dir2, 4000)).Run([](const TrainProgress&) {});
  EXPECT_EQ(LogRows(dir2), rows);
  EXPECT_EQ(RunWeights(dir2), RunWeights(dir));

  // Without its replay buffer a resume says so; with a replay from another step it is refused.
  std::filesystem::remove(dir + "/replay.bin");
  TrainOptions again = ShortRun(dir, 5000);
  again.resume = true;
  notice.clear();
  Trainer(again).Run([&](const TrainProgress& p) { notice += p.notice; });
  EXPECT_NE(notice.find("empty replay buffer"), std::string::npos) << notice;
  ReplayBuffer(replay).Save(dir + "/replay.bin", 123);
  again.env_steps = 6000;
  EXPECT_THROW(Trainer(again).Run([](const TrainProgress&) {}), Error);

  // A run that stops in the middle of an episode marks its checkpoint; resuming restarts the
  // episode and says so.
  std::filesystem::remove_all(dir2);
  Trainer(ShortRun(dir2, 1500)).Run([](const TrainProgress&) {});
  EXPECT_TRUE(
      ReadCheckpointHeader(dir2 + "/checkpoint.bin").Get("extra").Get("mid_episode").AsBool());
  TrainOptions rest = ShortRun(dir2, 2000);
  rest.resume = true;
  notice.clear();
  Trainer(rest).Run([&](const TrainProgress& p) { notice += p.notice; });
  EXPECT_NE(notice.find("middle of episode 1"), std::string::npos) << notice;

  // The checkpoint records OpenBLAS's kernel set; resuming under another one says so.
  const std::string ckpt = dir2 + "/checkpoint.bin";
  // Rewrites one field of the checkpoint's extra record; returns what it held.
  auto set_extra = [&](const std::string& key, const std::string& value) {
    SacAgent agent(SacConfigFromJson(ReadCheckpointHeader(ckpt).Get("config")), 0);
    CheckpointInfo info = LoadCheckpoint(ckpt, &agent);
    const std::string was = info.extra.Get(key).AsString();
    info.extra.Set(key, value);
    SaveCheckpoint(ckpt, &agent, info);
    return was;
  };
  // Resumes to `steps` env steps; returns the notices.
  auto resume_to = [&](long long steps) {
    rest.env_steps = steps;
    std::string said;
    Trainer(rest).Run([&](const TrainProgress& p) { said += p.notice; });
    return said;
  };
  EXPECT_EQ(set_extra("blas_core", "OtherKernels"), BlasKernels());
  notice = resume_to(3000);
  EXPECT_NE(notice.find("used OpenBLAS's OtherKernels kernels"), std::string::npos) << notice;
  EXPECT_EQ(notice.find("update first"), std::string::npos) << notice;
  // A run of an older semdp (its transition stored before the step's update) says so.
  EXPECT_EQ(set_extra("update_order", "store_first"), kSemdpUpdateOrder);
  notice = resume_to(4000);
  EXPECT_NE(notice.find("continues with the update first"), std::string::npos) << notice;
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(dir2);
}

// A short SE-MDP run on an easy setting (MassGoal1, 30k env steps, small networks: about 20 s)
// must beat random subgoals on the same evaluation episodes by a clear margin (measured here:
// random -1.49 +- 1.30, three training seeds 0.22, 0.88, 0.23).
TEST(Trainer, ShortRunBeatsRandomSubgoals) {
  const std::string dir = TempDir("beat");
  TrainOptions o;
  o.env = "MassGoal1";
  o.env_steps = 30000;
  o.seed = 0;
  o.out_dir = dir;
  o.eval_every = 0;
  o.checkpoint_every = 1000000;
  o.sac.random_steps = 300;
  o.sac.batch = 128;
  o.sac.hidden = 64;
  Trainer(o).Run([](const TrainProgress&) {});
  LoopSettings loop;
  double trained = 0, random = 0;
  // Each episode is handed to the callback as it ends, in order, as it is returned.
  std::vector<std::pair<int, double>> seen;
  const std::vector<EvalEpisode> episodes = EvaluateCheckpoint(
      dir + "/checkpoint.bin", "MassGoal1", 5, 50, false, loop, [&](int i, const EvalEpisode& e) {
        seen.push_back({i, e.reward});
      });
  ASSERT_EQ(episodes.size(), 5u);
  ASSERT_EQ(seen.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(seen[i].first, i);
    EXPECT_EQ(seen[i].second, episodes[i].reward);
    trained += episodes[i].reward / 5;
  }
  // On three threads (each its own env and agent): the same episodes, bit for bit.
  const std::vector<EvalEpisode> threaded =
      EvaluateCheckpoint(dir + "/checkpoint.bin", "MassGoal1", 5, 50, false, loop, {}, 3);
  ASSERT_EQ(threaded.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(threaded[i].reward, episodes[i].reward) << i;
    EXPECT_EQ(threaded[i].cost, episodes[i].cost) << i;
    EXPECT_EQ(threaded[i].goals, episodes[i].goals) << i;
  }
  Env env(ParseEnvName("MassGoal1"));
  RandomSubgoalPolicy policy(50);
  SemdpRunner runner(&env, &policy, loop);
  for (int e = 0; e < 5; ++e) {
    runner.Reset(50 + e);
    while (!env.done()) runner.Step();
    random += runner.episode_reward() / 5;
  }
  EXPECT_GT(trained, random + 1.0) << "trained " << trained << ", random " << random;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace semdp::learn
