// The training log's episode windows (semdp summarize-log), against sums done by hand.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/core/error.h"
#include "engine/core/files.h"
#include "engine/learn/episode_windows.h"
#include "test_util.h"

namespace semdp::learn {
namespace {

TrainingLogRow Row(const char* kind, long long env_steps, double reward, double cost, int goals) {
  TrainingLogRow r;
  r.kind = kind;
  r.env_steps = env_steps;
  r.reward = reward;
  r.cost = cost;
  r.goals = goals;
  return r;
}

// Episodes end at 40, 100, 1100, 2100 and 2500 env steps (lengths 40, 60, 1000, 1000, 400); an
// evaluation row in between must not count. Windows of 1000 steps:
//   (0, 1000]:    40 and 60 steps, both early; reward (1 + 3) / 2 = 2; goals 2 + 4 in 100 steps
//   (1000, 2000]: 1000 steps, full; reward 10, cost 5; 20 goals in 1000 steps
//   (2000, 3000]: 1000 and 400 steps; reward (6 + 0) / 2 = 3, cost (1 + 0) / 2 = 0.5;
//                 30 goals in 1400 steps = 21.43 per 1000
TrainingLog HandLog() {
  TrainingLog log;
  log.Add(Row("episode", 40, 1, 0, 2));
  log.Add(Row("episode", 100, 3, 0, 4));
  log.Add(Row("eval", 100, 99, 99, 99));
  log.Add(Row("episode", 1100, 10, 5, 20));
  log.Add(Row("episode", 2100, 6, 1, 30));
  log.Add(Row("episode", 2500, 0, 0, 0));
  return log;
}

TEST(EpisodeWindows, CountsLengthsAndMeansPerWindowAsByHand) {
  const std::vector<EpisodeWindow> w = EpisodeWindows(HandLog(), 1000, 1000);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w[0].from_env_steps, 0);
  EXPECT_EQ(w[0].to_env_steps, 1000);
  EXPECT_EQ(w[0].episodes, 2);
  EXPECT_EQ(w[0].ended_early, 2);
  EXPECT_EQ(w[0].full_length, 0);
  EXPECT_DOUBLE_EQ(w[0].steps_mean, 50);
  EXPECT_DOUBLE_EQ(w[0].reward_mean, 2);
  EXPECT_DOUBLE_EQ(w[0].goals_per_1000_steps, 60);
  EXPECT_EQ(w[1].episodes, 1);
  EXPECT_EQ(w[1].full_length, 1);
  EXPECT_DOUBLE_EQ(w[1].cost_mean, 5);
  EXPECT_DOUBLE_EQ(w[1].goals_per_1000_steps, 20);
  EXPECT_EQ(w[2].from_env_steps, 2000);
  EXPECT_EQ(w[2].episodes, 2);
  EXPECT_EQ(w[2].full_length, 1);
  EXPECT_EQ(w[2].ended_early, 1);
  EXPECT_DOUBLE_EQ(w[2].steps_mean, 700);
  EXPECT_DOUBLE_EQ(w[2].reward_mean, 3);
  EXPECT_DOUBLE_EQ(w[2].cost_mean, 0.5);
  EXPECT_NEAR(w[2].goals_per_1000_steps, 30.0 / 1400 * 1000, 1e-12);
  // An episode ending exactly on a window's edge belongs to the window it closes.
  const std::vector<EpisodeWindow> half = EpisodeWindows(HandLog(), 1100, 1000);
  ASSERT_EQ(half.size(), 3u);
  EXPECT_EQ(half[0].episodes, 3);
  EXPECT_EQ(half[1].episodes, 1);
  EXPECT_EQ(half[2].episodes, 1);
  // A window with no episode is kept, with zeros.
  TrainingLog gap;
  gap.Add(Row("episode", 500, 1, 0, 1));
  gap.Add(Row("episode", 2500, 1, 0, 1));
  const std::vector<EpisodeWindow> g = EpisodeWindows(gap, 1000, 1000);
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[1].episodes, 0);
  EXPECT_EQ(g[1].steps_mean, 0);
}

TEST(EpisodeWindows, RejectsBadWindowsAndLogsThatGoBack) {
  EXPECT_THROW(EpisodeWindows(HandLog(), 0, 1000), Error);
  EXPECT_THROW(EpisodeWindows(HandLog(), 1000, 0), Error);
  TrainingLog back;
  back.Add(Row("episode", 500, 0, 0, 0));
  back.Add(Row("episode", 400, 0, 0, 0));
  EXPECT_THROW(EpisodeWindows(back, 1000, 1000), Error);
  EXPECT_TRUE(EpisodeWindows(TrainingLog(), 1000, 1000).empty());
}

// The command writes the CSV of the same windows; bad input is one line and exit 2.
TEST(SummarizeLogCommand, WritesTheWindowsAndRejectsBadInput) {
  const std::string dir = testing::FreshTempDir("summarize");
  HandLog().Write(dir + "/log.csv", dir + "/curves.png");
  const std::string semdp = std::string(SEMDP_BINARY) + " summarize-log ";
  auto r = testing::RunShell(semdp + dir + "/log.csv --every 1000 --out " + dir + "/w.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("5 episodes in 3 windows of 1000 env steps"), std::string::npos) << r.out;
  EXPECT_EQ(ReadFile(dir + "/w.csv"), EpisodeWindowsCsv(EpisodeWindows(HandLog(), 1000, 1000)));
  EXPECT_NE(ReadFile(dir + "/w.csv").find("2000,3000,2,700.0,1,1,3.000,0.500,21.4\n"),
            std::string::npos);
  r = testing::RunShell(semdp + dir + "/log.csv --every 1000");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, ReadFile(dir + "/w.csv"));
  std::ofstream(dir + "/bad.csv") << "not,a,log\n";
  for (const std::string& bad : {dir + "/log.csv --every 0", dir + "/log.csv --every x",
                                 dir + "/missing.csv", dir + "/bad.csv", dir + " --every 10"}) {
    r = testing::RunShell(semdp + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << bad << ": " << r.err;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace semdp::learn
