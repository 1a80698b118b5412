// The actors a run keeps: found by their headers' env steps, thinned to one per interval.
#include "engine/learn/kept_actors.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/core/error.h"
#include "engine/learn/checkpoint.h"
#include "engine/learn/trainer.h"
#include "learn_test_util.h"

namespace semdp::learn {
namespace {

std::vector<long long> StepsOf(const std::vector<KeptActor>& actors) {
  std::vector<long long> steps;
  for (const KeptActor& a : actors) steps.push_back(a.env_steps);
  return steps;
}

std::vector<KeptActor> AtSteps(const std::vector<long long>& steps) {
  std::vector<KeptActor> actors;
  for (long long s : steps)
    actors.push_back({"actor_" + std::to_string(s) + ".bin", s, "semdp", Json::Object()});
  return actors;
}

// Thinning by hand: a run keeps actors at the first episode end past each 250,000 env steps
// and where it was stopped (here 1,381,593).
TEST(KeptActors, ThinKeepsTheFirstPastEachMultipleAndTheLast) {
  const std::vector<KeptActor> kept =
      AtSteps({250903, 500132, 750100, 1000133, 1250000, 1381593, 1500476, 1600000});
  EXPECT_EQ(StepsOf(ThinKeptActors(kept, 0)), StepsOf(kept));
  EXPECT_EQ(StepsOf(ThinKeptActors(kept, -5)), StepsOf(kept));
  EXPECT_EQ(StepsOf(ThinKeptActors(kept, 500000)),
            (std::vector<long long>{500132, 1000133, 1500476, 1600000}));
  EXPECT_EQ(StepsOf(ThinKeptActors(kept, 1000000)), (std::vector<long long>{1000133, 1600000}));
  // The last is kept once, also when it starts its own interval.
  EXPECT_EQ(StepsOf(ThinKeptActors(AtSteps({250000, 600000, 1000000}), 500000)),
            (std::vector<long long>{600000, 1000000}));
  // Nothing reaches the first multiple: the last alone.
  EXPECT_EQ(StepsOf(ThinKeptActors(AtSteps({100, 200}), 500000)), (std::vector<long long>{200}));
  EXPECT_TRUE(ThinKeptActors({}, 1000).empty());
}

// A real run's actors (1000, 2000, 3000 env steps), by their headers' steps, whatever else
// lies beside them; bad directories and files are bad input.
TEST(KeptActors, ListsARunsActorsByTheirHeaders) {
  const std::string dir = TempDir("kept_actors");
  Trainer(ShortRun(dir, 3000, /*eval_every=*/0)).Run([](const TrainProgress&) {});
  const std::string actors = dir + "/actors";
  // A renamed copy sorts by its header's steps (2000), not its name.
  std::filesystem::copy_file(actors + "/actor_0000002000.bin", actors + "/actor_copy.bin");
  std::ofstream(actors + "/notes.txt") << "not an actor\n";
  const std::vector<KeptActor> listed = ListKeptActors(actors);
  EXPECT_EQ(StepsOf(listed), (std::vector<long long>{1000, 2000, 2000, 3000}));
  EXPECT_EQ(std::filesystem::path(listed[1].path).filename(), "actor_0000002000.bin");
  EXPECT_EQ(std::filesystem::path(listed[2].path).filename(), "actor_copy.bin");
  for (const KeptActor& a : listed) {
    EXPECT_EQ(a.method, "semdp") << a.path;
    // The header it carries is the file's own, so callers need not read it again.
    EXPECT_EQ(a.header.Dump(), ReadCheckpointHeader(a.path).Dump()) << a.path;
  }
  std::filesystem::remove(actors + "/actor_copy.bin");

  EXPECT_THROW(ListKeptActors(dir + "/missing"), Error);
  const std::string empty = TempDir("kept_actors_empty");
  std::filesystem::create_directories(empty);
  EXPECT_THROW(ListKeptActors(empty), Error);
  std::ofstream(empty + "/actor_0000000100.bin") << "SEMDPCKPT\ngarbage";
  EXPECT_THROW(ListKeptActors(empty), Error);
  std::filesystem::remove_all(empty);
  // An actor of another environment among them.
  TrainOptions other = ShortRun(dir + "/other", 1000);
  other.env = "PointGoal0";
  other.eval_every = 0;
  Trainer(other).Run([](const TrainProgress&) {});
  std::filesystem::copy_file(dir + "/other/actors/actor_0000001000.bin",
                             actors + "/actor_0000001001.bin");
  try {
    ListKeptActors(actors);
    ADD_FAILURE() << "no error for two environments";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("PointGoal0"), std::string::npos) << e.what();
  }
  std::filesystem::remove(actors + "/actor_0000001001.bin");
  // A baseline's actor of the same environment among them: its evaluation has other settings.
  TrainOptions sac = ShortRun(dir + "/sac", 1000, /*eval_every=*/0);
  sac.method = Method::kSac;
  Trainer(sac).Run([](const TrainProgress&) {});
  std::filesystem::copy_file(dir + "/sac/actors/actor_0000001000.bin",
                             actors + "/actor_0000001002.bin");
  try {
    ListKeptActors(actors);
    ADD_FAILURE() << "no error for two methods";
  } catch (const Error& e) {
    // Either file may be listed first: "X is a sac actor, the others semdp" or the reverse.
    EXPECT_NE(std::string(e.what()).find(" sac"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace semdp::learn
