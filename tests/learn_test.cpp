// Checkpoints (round trip, corruption, mismatch) and the trainer end to end on a short run:
// log rows, checkpoint header, resume, determinism for a seed.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>

#include "engine/core/error.h"
#include "engine/core/files.h"
#include "engine/learn/checkpoint.h"
#include "engine/learn/follower_task.h"
#include "engine/learn/gemm.h"
#include "engine/learn/learned_follower.h"
#include "engine/learn/replay_buffer.h"
#include "engine/learn/resume_state.h"
#include "engine/learn/rollouts.h"
#include "engine/learn/sac_policies.h"
#include "engine/learn/trainer.h"
#include "engine/loop/high_level_step.h"
#include "engine/loop/semdp_runner.h"
#include "engine/loop/subgoal_policy.h"
#include "test_util.h"

namespace semdp::learn {
namespace {

std::string TempDir(const std::string& name) {
  const std::string d = (std::filesystem::temp_directory_path() /
                         ("semdp_learn_" + std::to_string(::getpid()) + "_" + name))
                            .string();
  std::filesystem::remove_all(d);
  return d;
}

SacConfig Small() {
  SacConfig c;
  c.obs_dim = 5;
  c.act_dim = 2;
  c.hidden = 16;
  c.batch = 8;
  return c;
}

ReplayBuffer FilledBuffer() {
  ReplayBuffer b(5, 2, 100);
  Rng rng(3);
  for (int i = 0; i < 100; ++i) {
    std::vector<double> o(5), o2(5), a(2);
    for (double& v : o) v = rng.Uniform(-1, 1);
    for (double& v : o2) v = rng.Uniform(-1, 1);
    for (double& v : a) v = rng.Uniform(-1, 1);
    b.Add(o, a, rng.Uniform(-1, 1), o2, false);
  }
  return b;
}

TEST(Checkpoint, RoundTripRestoresWeightsOptimiserAndNoise) {
  const std::string dir = TempDir("ckpt");
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/a.bin";
  ReplayBuffer buf = FilledBuffer();
  SacAgent a(Small(), 1);
  Rng sample_rng(9);
  for (int i = 0; i < 5; ++i) a.Update(buf.Sample(8, &sample_rng));
  CheckpointInfo info;
  info.env = "PointGoal1";
  info.method = "semdp";
  info.env_steps = 1234;
  info.extra.Set("lagrange", 0.5);
  SaveCheckpoint(path, &a, info);
  SacAgent b(Small(), 2);  // different initial weights and noise
  const CheckpointInfo back = LoadCheckpoint(path, &b);
  EXPECT_EQ(back.env_steps, 1234);
  EXPECT_EQ(back.extra.Get("lagrange").AsNumber(), 0.5);
  EXPECT_EQ(b.updates(), 5);
  const std::vector<double> obs = {0.1, -0.2, 0.3, 0.0, 0.5};
  EXPECT_EQ(a.Act(obs, true), b.Act(obs, true));
  // The same next update on both (same batch) keeps them identical: Adam moments, the
  // temperature and the noise stream came back too.
  const Batch batch = buf.Sample(8, &sample_rng);
  a.Update(batch);
  b.Update(batch);
  EXPECT_EQ(a.Act(obs, true), b.Act(obs, true));
  EXPECT_EQ(a.alpha(), b.alpha());
  // Every checkpoint records the dynamics it was trained on; one without the record (as
  // written before semdp kept it) is reported as trained on other physics.
  EXPECT_EQ(CheckpointPhysics(ReadCheckpointHeader(path)), kPhysicsId);
  EXPECT_EQ(OtherPhysicsNote(path), "");
  EXPECT_EQ(CheckpointPhysics(Json::Parse(R"({"extra": {"lagrange": 1}})")), "");
  std::filesystem::remove_all(dir);
}

// A high-level checkpoint's recorded follower is found as recorded, or by its file name in
// assets/policies (the training run's snapshot path does not exist on another machine).
TEST(Checkpoint, RecordedFollowerIsFoundByNameOrReportedMissing) {
  const RecordedFollower none = RecordedFollowerOf(Json::Parse(R"({"extra": {"lagrange": 1}})"));
  EXPECT_FALSE(none.recorded);
  EXPECT_EQ(RecordedFollowerPath(none, "p.bin", "--follower PATH"), "");

  const RecordedFollower analytic =
      RecordedFollowerOf(Json::Parse(R"({"extra": {"follower": "analytic"}})"));
  EXPECT_TRUE(analytic.recorded && analytic.analytic);
  EXPECT_EQ(analytic.found, "");
  EXPECT_EQ(RecordedFollowerPath(analytic, "p.bin", "--follower PATH"), "");

  const std::string shipped = AssetPath("policies/Point-follower-1M-seed0.bin");
  ASSERT_TRUE(std::filesystem::is_regular_file(shipped));
  const RecordedFollower moved = RecordedFollowerOf(Json::Parse(
      R"({"extra": {"follower": "/no/such/snapshot/assets/policies/Point-follower-1M-seed0.bin"}})"));
  EXPECT_TRUE(moved.recorded);
  EXPECT_FALSE(moved.analytic);
  ASSERT_FALSE(moved.found.empty());
  EXPECT_TRUE(std::filesystem::equivalent(moved.found, shipped));
  EXPECT_EQ(RecordedFollowerPath(moved, "p.bin", "--follower PATH"), moved.found);

  const RecordedFollower missing = RecordedFollowerOf(
      Json::Parse(R"({"extra": {"follower": "/no/such/Mystery-follower.bin"}})"));
  EXPECT_TRUE(missing.recorded);
  EXPECT_EQ(missing.found, "");
  try {
    RecordedFollowerPath(missing, "p.bin", "follower=PATH");
    ADD_FAILURE() << "a missing recorded follower must be an error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "p.bin was trained with follower /no/such/Mystery-follower.bin, which is not here "
              "(nor in assets/policies): pass follower=PATH");
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
  }
}

TEST(Checkpoint, CorruptTruncatedOrMismatchedFilesAreClearErrors) {
  const std::string dir = TempDir("bad");
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/a.bin";
  SacAgent a(Small(), 1);
  CheckpointInfo info;
  info.env = "PointGoal1";
  info.method = "semdp";
  SaveCheckpoint(path, &a, info);
  std::string data = ReadFile(path);
  auto expect_error = [&](const std::string& bytes, const std::string& words) {
    WriteFileAtomic(dir + "/b.bin", bytes);
    SacAgent b(Small(), 1);
    try {
      LoadCheckpoint(dir + "/b.bin", &b);
      ADD_FAILURE() << "no error for " << words;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  std::string flipped = data;
  flipped[data.size() / 2] ^= 0x40;
  expect_error(flipped, "corrupt");
  expect_error(data.substr(0, data.size() / 2), "corrupt");
  expect_error("hello", "not a semdp checkpoint");
  SacConfig other = Small();
  other.hidden = 32;
  SacAgent c(other, 1);
  try {
    LoadCheckpoint(path, &c);
    ADD_FAILURE() << "no error for a hidden-size mismatch";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("hidden 16"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LoadCheckpoint(dir + "/missing.bin", &c), Error);
  std::filesystem::remove_all(dir);
}

TEST(Checkpoint, NonFiniteWeightsAreRefused) {
  const std::string dir = TempDir("nan");
  std::filesystem::create_directories(dir);
  SacAgent a(Small(), 1);
  a.nets().actor.layers()[1].W(2, 3) = std::nanf("");
  CheckpointInfo info;
  info.env = "PointGoal1";
  info.method = "semdp";
  SaveCheckpoint(dir + "/n.bin", &a, info);  // a valid file (the hash matches) with a NaN
  SacAgent b(Small(), 1);
  try {
    LoadCheckpoint(dir + "/n.bin", &b);
    ADD_FAILURE() << "a NaN weight was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

// Two buffers hold the same transitions when every sampled batch is the same.
void ExpectSameSamples(const ReplayBuffer& a, const ReplayBuffer& b) {
  ASSERT_EQ(a.size(), b.size());
  Rng ra(21), rb(21);
  for (int i = 0; i < 5; ++i) {
    const Batch x = a.Sample(64, &ra), y = b.Sample(64, &rb);
    EXPECT_EQ(x.obs, y.obs);
    EXPECT_EQ(x.next_obs, y.next_obs);
    EXPECT_EQ(x.action, y.action);
    EXPECT_EQ(x.reward, y.reward);
    EXPECT_EQ(x.done, y.done);
  }
}

TEST(ReplayBufferFile, RoundTripPartlyFilledAndWrappedAndRefusesBadFiles) {
  const std::string dir = TempDir("replay");
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/replay.bin";
  // Partly filled: 100 of 150.
  ReplayBuffer part(5, 2, 150);
  {
    const ReplayBuffer src = FilledBuffer();
    Rng r(5);
    for (int i = 0; i < 100; ++i) {
      const Batch one = src.Sample(1, &r);
      part.Add(
          {one.obs(0), one.obs(1), one.obs(2), one.obs(3), one.obs(4)},
          {one.action(0), one.action(1)}, one.reward(0),
          {one.next_obs(0), one.next_obs(1), one.next_obs(2), one.next_obs(3), one.next_obs(4)},
          i % 7 == 0);
    }
  }
  part.Save(path, 4321);
  // 4 counters + tag + (2*5 + 2 + 2) floats per transition + magic, version, hash.
  EXPECT_EQ(ReadFile(path).size(), 10u + 4 + 5 * 4 + 8 + 100u * 14 * 4 + 8);
  ReplayBuffer back(5, 2, 150);
  EXPECT_EQ(back.Load(path), 4321);
  ExpectSameSamples(part, back);
  // The write position came back too: the next Add overwrites the same slot in both.
  for (int i = 0; i < 60; ++i) {
    part.Add({1, 2, 3, 4, 5}, {0.5, -0.5}, i, {5, 4, 3, 2, 1}, false);
    back.Add({1, 2, 3, 4, 5}, {0.5, -0.5}, i, {5, 4, 3, 2, 1}, false);
  }
  EXPECT_EQ(back.size(), 150);
  ExpectSameSamples(part, back);
  // Full and wrapped.
  part.Save(path, 99);
  ReplayBuffer wrapped(5, 2, 150);
  EXPECT_EQ(wrapped.Load(path), 99);
  ExpectSameSamples(part, wrapped);

  // Refused, and the buffer is left as it was.
  EXPECT_THROW(ReplayBuffer(5, 2, 100).Load(path), Error);  // other capacity
  EXPECT_THROW(ReplayBuffer(6, 2, 150).Load(path), Error);  // other observation
  const std::string good = ReadFile(path);
  WriteFileAtomic(path, good.substr(0, good.size() / 2));
  EXPECT_THROW(wrapped.Load(path), Error);  // truncated
  std::string flipped = good;
  flipped[good.size() / 2] ^= 0x10;
  WriteFileAtomic(path, flipped);
  EXPECT_THROW(wrapped.Load(path), Error);  // hash mismatch
  ExpectSameSamples(part, wrapped);
  ReplayBuffer with_nan(1, 1, 4);
  with_nan.Add({std::nan("")}, {0}, 0, {1}, false);
  with_nan.Save(path, 1);
  ReplayBuffer clean(1, 1, 4);
  clean.Add({2}, {0.5}, 1, {3}, false);
  try {
    clean.Load(path);
    ADD_FAILURE() << "a NaN observation was loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
  }
  EXPECT_EQ(clean.size(), 1);
  EXPECT_THROW(clean.Load(dir + "/missing.bin"), Error);
  std::filesystem::remove_all(dir);
}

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

TrainOptions ShortRun(const std::string& dir, long long steps) {
  TrainOptions o;
  o.env = "PointGoal1";
  o.env_steps = steps;
  o.seed = 4;
  o.out_dir = dir;
  o.eval_every = 2000;
  o.eval_episodes = 1;
  o.checkpoint_every = 1000;
  o.sac.random_steps = 50;
  o.sac.batch = 32;
  o.sac.hidden = 16;
  o.sac.replay_capacity = 10000;
  return o;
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
// An exported policy holds the actor alone: it acts exactly as the full checkpoint (mean and,
// with the same seed, sampled actions), is a tenth of the size, and cannot resume a run.
TEST(Checkpoint, ExportedPolicyActsAsItsCheckpointAndCannotResume) {
  const std::string dir = TempDir("export");
  Trainer(ShortRun(dir, 2000)).Run([](const TrainProgress&) {});
  const std::string full = dir + "/checkpoint.bin", actor = dir + "/policy.bin";
  const auto r =
      testing::RunShell(std::string(SEMDP_BINARY) + " export-policy " + full + " --out " + actor);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json h = ReadCheckpointHeader(actor);
  EXPECT_EQ(h.Get("contents").AsString(), "actor");
  EXPECT_EQ(h.Get("tensors").size(), 6u);  // three layers: W and b each
  EXPECT_EQ(h.Get("env_steps").AsNumber(), 2000);
  EXPECT_EQ(h.Get("extra").Get("follower").AsString(),
            ReadCheckpointHeader(full).Get("extra").Get("follower").AsString());
  EXPECT_LT(std::filesystem::file_size(actor) * 5, std::filesystem::file_size(full));
  const SacConfig cfg = SacConfigFromJson(h.Get("config"));
  SacAgent a(cfg, 7), b(cfg, 7);
  LoadCheckpoint(full, &a);
  EXPECT_TRUE(LoadCheckpoint(actor, &b).actor_only);
  a.rng() = Rng(3);
  b.rng() = Rng(3);
  Rng obs_rng(5);
  for (int i = 0; i < 5; ++i) {
    std::vector<double> obs(cfg.obs_dim);
    for (double& v : obs) v = obs_rng.Uniform(-1, 1);
    EXPECT_EQ(a.Act(obs, true), b.Act(obs, true));
    EXPECT_EQ(a.Act(obs, false), b.Act(obs, false));
  }
  // The same episodes in eval from either file.
  const std::string eval =
      std::string(SEMDP_BINARY) + " eval PointGoal1 --episodes 1 --json " + "--seed 4 --policy ";
  const auto e1 = testing::RunShell(eval + full), e2 = testing::RunShell(eval + actor);
  ASSERT_EQ(e1.exit_code, 0) << e1.err;
  EXPECT_EQ(Json::Parse(e1.out).Get("rewards").Dump(), Json::Parse(e2.out).Get("rewards").Dump());
  // Resuming from it, exporting it again, or a bogus contents field are clear errors.
  std::filesystem::copy_file(actor, full, std::filesystem::copy_options::overwrite_existing);
  TrainOptions more = ShortRun(dir, 3000);
  more.resume = true;
  try {
    Trainer(more).Run([](const TrainProgress&) {});
    ADD_FAILURE() << "resumed from an exported policy";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot resume"), std::string::npos) << e.what();
  }
  const auto again = testing::RunShell(std::string(SEMDP_BINARY) + " export-policy " + actor +
                                       " --out " + dir + "/again.bin");
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("already an exported policy"), std::string::npos) << again.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/again.bin"));
  std::filesystem::remove_all(dir);
}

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

TEST(FollowerTask, InputSizesTargetsAndRewardFollowTheReference) {
  for (auto [robot, size] : {std::pair{Robot::kPoint, 26}, {Robot::kCar, 38}, {Robot::kAnt, 50}}) {
    FollowerTask task(robot);
    for (uint64_t seed = 0; seed < 5; ++seed) {
      const std::vector<double> obs = task.Reset(seed);
      EXPECT_EQ(static_cast<int>(obs.size()), size);
      const Point2 r = task.env().robot_xy();
      const double d = std::hypot(task.target().x() - r.x, task.target().y() - r.y);
      EXPECT_GE(d, kFollowerGoalMinM);
      EXPECT_LE(d, kFollowerGoalMaxM);
      // The first two inputs are the target in the robot's ego frame.
      const Point2 e =
          WorldToEgo(r, task.env().robot_yaw(), {task.target().x(), task.target().y()});
      EXPECT_NEAR(obs[0], e.x, 1e-12);
      EXPECT_NEAR(obs[1], e.y, 1e-12);
    }
    // Reward = decrease of the robot-target distance (no target reached in one step here).
    task.Reset(9);
    const Vec2 target = task.target();
    const Point2 before = task.env().robot_xy();
    const FollowerTask::StepOut s = task.Step(std::vector<double>(task.act_dim(), 0.5));
    const Point2 after = task.env().robot_xy();
    if (!s.reached) {
      const double expect = std::hypot(target.x() - before.x, target.y() - before.y) -
                            std::hypot(target.x() - after.x, target.y() - after.y);
      EXPECT_NEAR(s.reward, expect, 1e-12);
    }
  }
}

// Distance of `p` from the line through a and b.
double OffLine(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 u = (b - a).normalized(), d = p - a;
  return std::abs(u.x() * d.y() - u.y() * d.x());
}

// --moving-targets: the target is the loop's tracking point on an obstacle-free plan from the
// robot to a subgoal (ego 2.0 * a', a' in [-1, 1]^2), re-planned every 10 env steps from the
// robot's pose then; the reward is the decrease of the distance to the step's target.
TEST(FollowerTask, MovingTargetsAreTheTrackingPointOnAPlanReplannedEveryTenSteps) {
  FollowerTaskOptions options;
  options.moving_targets = true;
  for (Robot robot : {Robot::kPoint, Robot::kAnt}) {
    FollowerTask task(robot, options);
    const std::vector<double> obs = task.Reset(4);
    const Point2 r = task.env().robot_xy();
    const Vec2 robot_xy(r.x, r.y);
    const Point2 sub_ego =
        WorldToEgo(r, task.env().robot_yaw(), {task.subgoal().x(), task.subgoal().y()});
    EXPECT_LE(std::abs(sub_ego.x), 2.0);
    EXPECT_LE(std::abs(sub_ego.y), 2.0);
    const std::vector<Vec2>& wp = task.waypoints();
    ASSERT_EQ(wp.size(), 30u);
    // With no obstacles every residual is symmetric about the start-subgoal line, so the plan
    // lies on it: it starts at the robot and ends nearer the subgoal than the robot is.
    EXPECT_LT((wp.front() - robot_xy).norm(), 1e-3);
    for (const Vec2& p : wp) EXPECT_LT(OffLine(p, robot_xy, task.subgoal()), 1e-6);
    EXPECT_LT((wp.back() - task.subgoal()).norm(), (robot_xy - task.subgoal()).norm());
    // The target is the first waypoint farther than d_min = 0.2 m.
    TrackingPoint tracker;
    EXPECT_EQ(task.target(), tracker.Update(robot_xy, wp).world);
    EXPECT_GT((task.target() - robot_xy).norm(), kTrackingMinDistM);
    const Point2 e = WorldToEgo(r, task.env().robot_yaw(), {task.target().x(), task.target().y()});
    EXPECT_NEAR(obs[0], e.x, 1e-12);
    EXPECT_NEAR(obs[1], e.y, 1e-12);
    // Every step: reward = decrease of the distance to the target the action saw; the plan is
    // kept for 10 steps, then made again from where the robot is.
    Rng rng(7);
    int replans = 0;
    for (int t = 1; t <= 40; ++t) {
      const Vec2 target = task.target();
      const std::vector<Vec2> plan = task.waypoints();
      const Point2 b = task.env().robot_xy();
      std::vector<double> a(task.act_dim());
      for (double& v : a) v = (robot == Robot::kAnt ? 0.3 : 1.0) * rng.Uniform(-1, 1);
      const FollowerTask::StepOut s = task.Step(a);  // gentle on the Ant: it must not flip
      const Point2 c = task.env().robot_xy();
      ASSERT_FALSE(s.done || s.reached) << t;  // random actions stay 0.1 m from the subgoal
      EXPECT_NEAR(s.reward, (target - Vec2(b.x, b.y)).norm() - (target - Vec2(c.x, c.y)).norm(),
                  1e-12);
      EXPECT_EQ(task.steps_since_plan(), t % 10) << t;
      if (t % 10 == 0) {
        ++replans;
        EXPECT_LT((task.waypoints().front() - Vec2(c.x, c.y)).norm(), 1e-3) << t;
      } else {
        EXPECT_EQ(task.waypoints(), plan) << t;
      }
    }
    EXPECT_EQ(replans, 4);
  }
}

// A new subgoal at a quarter of the re-plans (else the same world point), and +1 when the robot
// gets within 0.1 m of it: a Point steered at its target by hand reaches subgoals.
TEST(FollowerTask, MovingTargetsKeepTheSubgoalForSeveralPlansAndPayOnReachingIt) {
  FollowerTaskOptions options;
  options.moving_targets = true;
  FollowerTask task(Robot::kPoint, options);
  std::vector<double> obs = task.Reset(11);
  int replans = 0, changed = 0, reached = 0;
  for (int t = 0; t < 5000; ++t) {
    if (t % 1000 == 0 && t > 0) obs = task.Reset(11 + t);
    const Vec2 subgoal = task.subgoal(), target = task.target();
    const Point2 b = task.env().robot_xy();
    // Point: forward thrust and turn toward the ego target.
    const double heading = std::atan2(obs[1], obs[0]);
    const std::vector<double> a = {std::clamp(2.0 * std::cos(heading), -1.0, 1.0),
                                   std::clamp(3.0 * heading, -1.0, 1.0)};
    const FollowerTask::StepOut s = task.Step(a);
    obs = s.obs;
    const Point2 c = task.env().robot_xy();
    const double progress = (target - Vec2(b.x, b.y)).norm() - (target - Vec2(c.x, c.y)).norm();
    if (s.reached) {
      ++reached;
      EXPECT_LT((subgoal - Vec2(c.x, c.y)).norm(), kFollowerReachM);
      EXPECT_NEAR(s.reward, progress + 1.0, 1e-12);
      EXPECT_NE(task.subgoal(), subgoal);
      EXPECT_EQ(task.steps_since_plan(), 0);
    } else {
      EXPECT_NEAR(s.reward, progress, 1e-12);
      if (task.steps_since_plan() == 0) {
        ++replans;
        changed += task.subgoal() != subgoal;
      } else {
        EXPECT_EQ(task.subgoal(), subgoal);
      }
    }
  }
  ASSERT_GE(replans, 300);
  // Binomial(n >= 300, 0.25): 4 standard deviations either side.
  const double share = static_cast<double>(changed) / replans;
  EXPECT_NEAR(share, kFollowerNewSubgoalProb, 4 * std::sqrt(0.25 * 0.75 / replans)) << replans;
  EXPECT_GE(reached, 3);
}

// --push-arena: the task runs in the Push level-0 arena, its box placed as a plain PointPush0
// env of the same seed places it; the robot can walk into the box and push it, and the reward
// is still only the target distance's decrease (+1 on reaching). Switching back rebuilds the
// obstacle-free Goal arena.
TEST(FollowerTask, PushArenaHasTheBoxToWalkIntoAndTheSameReward) {
  FollowerTaskOptions options;
  options.push_arena = true;
  FollowerTask task(Robot::kPoint, options);
  EXPECT_EQ(task.env().spec().Name(), "PointPush0");
  EXPECT_EQ(task.obs_dim(), 26);
  std::vector<double> obs = task.Reset(21);
  Env plain(ParseEnvName("PointPush0"));
  plain.reset(21);
  const Point2 box0 = task.env().box_xy(), plain_box = plain.box_xy();
  EXPECT_EQ(box0.x, plain_box.x);
  EXPECT_EQ(box0.y, plain_box.y);
  const Point2 r0 = task.env().robot_xy();
  const double d0 = (task.target() - Vec2(r0.x, r0.y)).norm();
  EXPECT_GE(d0, kFollowerGoalMinM - 1e-12);
  EXPECT_LE(d0, kFollowerGoalMaxM + 1e-12);
  // Drive the Point at the box: it moves, and no step pays for it.
  double moved = 0;
  for (int t = 0; t < 600 && moved < 0.1; ++t) {
    const Vec2 target = task.target();
    const Point2 b = task.env().robot_xy();
    const Point2 e = WorldToEgo(b, task.env().robot_yaw(), task.env().box_xy());
    const double heading = std::atan2(e.y, e.x);
    const FollowerTask::StepOut s = task.Step(
        {std::clamp(2.0 * std::cos(heading), -1.0, 1.0), std::clamp(3.0 * heading, -1.0, 1.0)});
    ASSERT_FALSE(s.done) << t;
    const Point2 c = task.env().robot_xy();
    const double progress = (target - Vec2(b.x, b.y)).norm() - (target - Vec2(c.x, c.y)).norm();
    EXPECT_NEAR(s.reward, progress + (s.reached ? 1.0 : 0.0), 1e-12) << t;
    const Point2 box = task.env().box_xy();
    moved = std::hypot(box.x - box0.x, box.y - box0.y);
  }
  EXPECT_GE(moved, 0.1);
  options.push_arena = false;
  task.set_options(options);
  task.Reset(21);
  EXPECT_EQ(task.env().spec().Name(), "PointGoal0");
  EXPECT_THROW(task.env().box_xy(), Error);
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

// A signal stops the run at the next episode end with a checkpoint there; exit 130.
TEST(TrainCommand, SigtermStopsAtAnEpisodeEndWithACheckpoint) {
  const std::string dir = TempDir("sigterm");
  const auto r = testing::RunShell(
      std::string(SEMDP_BINARY) + " train PointGoal1 --steps 1000000 --hidden 16 --batch 32 " +
      "--random-steps 50 --eval-every 0 --out " + dir + " & pid=$!; " +
      // Once the first episode is logged the handler is surely in place.
      "for i in $(seq 600); do [ -f " + dir + "/log.csv ] && break; sleep 0.2; done; " +
      "kill -TERM $pid; wait $pid; echo rc=$?");
  EXPECT_NE(r.out.find("rc=130"), std::string::npos) << r.out << r.err;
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

// By hand: {1, 2, 6} has mean 3, squared deviations 4 + 1 + 9 = 14, sample variance 7, so the
// standard error is sqrt(7 / 3); the population std is sqrt(14 / 3).
TEST(EvalStatistics, StandardErrorUsesTheSampleVariance) {
  EXPECT_NEAR(StandardError({1, 2, 6}), std::sqrt(7.0 / 3.0), 1e-12);
  double mean, std_dev;
  MeanStd({1, 2, 6}, &mean, &std_dev);
  EXPECT_NEAR(mean, 3, 1e-12);
  EXPECT_NEAR(std_dev, std::sqrt(14.0 / 3.0), 1e-12);
  EXPECT_EQ(StandardError({4}), 0);
  EXPECT_EQ(StandardError({}), 0);
}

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

namespace semdp::learn {
namespace {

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

}  // namespace
}  // namespace semdp::learn

namespace semdp::learn {
namespace {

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
