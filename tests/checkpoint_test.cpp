// Checkpoints, exported policies and replay-buffer files: round trips and bad files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "engine/core/error.h"
#include "engine/core/files.h"
#include "engine/learn/checkpoint.h"
#include "engine/learn/replay_buffer.h"
#include "learn_test_util.h"
#include "test_util.h"

namespace semdp::learn {
namespace {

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

}  // namespace
}  // namespace semdp::learn
