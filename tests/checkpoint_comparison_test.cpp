// semdp compare-evals on two checkpoint sweeps: which rows pair (intervals worked out by hand),
// their paired differences against sums done by hand, what is refused, and the command on the
// sweeps of two real training runs.
#include "engine/learn/checkpoint_comparison.h"

#include <gtest/gtest.h>
#include <stb_image.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "engine/core/error.h"
#include "engine/core/files.h"
#include "engine/learn/trainer.h"
#include "learn_test_util.h"
#include "test_util.h"

namespace semdp::learn {
namespace {

struct RowSpec {
  long long env_steps;
  std::string rewards, costs;
  int flipped = 0;
  std::string follower = "f.bin";
};

// A checkpoint_evals.json as `eval --checkpoints` writes it, with only what a comparison reads.
std::string SweepJson(const std::string& env, long long every, long long seed,
                      const std::vector<RowSpec>& rows, int episodes = 2,
                      const std::string& extra_setting = "") {
  std::string s = "{\"env\":\"" + env +
                  "\",\"checkpoints\":\"run/actors\",\"every\":" + std::to_string(every) +
                  ",\"episodes\":" + std::to_string(episodes) +
                  ",\"settings\":{\"seed\":" + std::to_string(seed) + ",\"single_goal\":false" +
                  extra_setting + "},\"rows\":[";
  for (size_t i = 0; i < rows.size(); ++i) {
    const RowSpec& r = rows[i];
    s += (i ? "," : "") + std::string("{\"policy\":\"run/actors/actor_") +
         std::to_string(r.env_steps) + ".bin\",\"env_steps\":" + std::to_string(r.env_steps) +
         ",\"follower\":\"" + r.follower + "\",\"flipped_episodes\":" + std::to_string(r.flipped) +
         ",\"rewards\":[" + r.rewards + "],\"costs\":[" + r.costs + "]}";
  }
  return s + "]}";
}

CheckpointEvals Sweep(const std::string& text, const std::string& source) {
  return CheckpointEvalsFromJson(Json::Parse(text), source);
}

// A: 500100, 1000200, 1500000 and the run's last actor 1700000 (in 1500000's interval).
// B: 500900, 1000000 and 2000050.
const std::vector<RowSpec> kRowsA = {{500100, "1,3", "0,2", 1},
                                     {1000200, "2,2", "0,0", 0},
                                     {1500000, "4,4", "1,0", 0},
                                     {1700000, "5,5", "0,0", 0}};
const std::vector<RowSpec> kRowsB = {
    {500900, "2,6", "0,0", 2}, {1000000, "1,2", "3,0", 0}, {2000050, "0,0", "0,0", 0}};

TEST(CheckpointComparison, PairsTheFirstRowOfEachIntervalAndDiffersByHand) {
  const CheckpointEvals a = Sweep(SweepJson("AntPush1", 500000, 1000, kRowsA), "a.json");
  const CheckpointEvals b = Sweep(SweepJson("AntPush1", 500000, 1000, kRowsB), "b.json");
  ASSERT_EQ(a.rows.size(), 4u);
  EXPECT_EQ(a.rows[0].flipped, 1);
  EXPECT_EQ(a.rows[0].eval.source, "a.json: rows[0]");
  EXPECT_EQ(a.every, 500000);
  const CheckpointComparison c = CompareCheckpointEvals(a, b, 0, 1000);
  EXPECT_EQ(c.every, 500000);  // the sweeps' own
  EXPECT_EQ(c.env, "AntPush1");
  EXPECT_EQ(c.episodes, 2);
  EXPECT_EQ(c.seed, 1000);
  EXPECT_TRUE(c.changes.empty());
  // Intervals 1 and 2 hold a row of both; 3 only A's two (1500000 and 1700000), 4 only B's.
  ASSERT_EQ(c.pairs.size(), 2u);
  EXPECT_EQ(c.pairs[0].interval_start, 500000);
  EXPECT_EQ(c.pairs[0].a, 0u);
  EXPECT_EQ(c.pairs[0].b, 0u);
  EXPECT_EQ(c.pairs[1].interval_start, 1000000);
  EXPECT_EQ(c.pairs[1].a, 1u);
  EXPECT_EQ(c.pairs[1].b, 1u);
  EXPECT_EQ(c.unpaired_a, (std::vector<long long>{1500000, 1700000}));
  EXPECT_EQ(c.unpaired_b, (std::vector<long long>{2000050}));
  // Interval 1: rewards 1,3 -> 2,6, differences 1 and 3: mean 2, sample deviation sqrt(2),
  // standard error sqrt(2) / sqrt(2) = 1. Costs 0,2 -> 0,0: differences 0, -2, mean -1, se 1.
  const EvalComparison& p0 = c.pairs[0].c;
  EXPECT_DOUBLE_EQ(p0.reward_a, 2.0);
  EXPECT_DOUBLE_EQ(p0.reward_b, 4.0);
  EXPECT_DOUBLE_EQ(p0.reward.mean, 2.0);
  EXPECT_NEAR(p0.reward.se, 1.0, 1e-12);
  EXPECT_EQ(p0.reward.higher, 2);
  EXPECT_DOUBLE_EQ(p0.cost.mean, -1.0);
  EXPECT_NEAR(p0.cost.se, 1.0, 1e-12);
  // Interval 2: rewards 2,2 -> 1,2: differences -1, 0, mean -0.5, se 0.5.
  EXPECT_DOUBLE_EQ(c.pairs[1].c.reward.mean, -0.5);
  EXPECT_NEAR(c.pairs[1].c.reward.se, 0.5, 1e-12);
  EXPECT_EQ(c.pairs[1].c.reward.equal, 1);

  const std::string text = CheckpointComparisonText(c, a, b);
  EXPECT_NE(text.find("AntPush1, 2 episodes per row (seeds 1000..1001), rows paired in "
                      "intervals of 500000 env steps"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("A: a.json (the actors in run/actors)"), std::string::npos) << text;
  EXPECT_NE(text.find("follower: f.bin in every row of both"), std::string::npos) << text;
  // The interval 1 line: steps, means, the difference with its standard error, the flips.
  EXPECT_NE(text.find("      500100       500900     2.000     4.000   +2.000 (1.000)     1.00"
                      "     0.00     -1.00 (1.00)        1  2"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("not paired (env steps): A 1500000, 1700000; B 2000050"), std::string::npos)
      << text;
  const Json j = CheckpointComparisonJson(c, a, b);
  ASSERT_EQ(j.Get("rows").size(), 2u);
  EXPECT_EQ(j.Get("rows")[1].Get("env_steps_a").AsNumber(), 1000200);
  EXPECT_EQ(j.Get("rows")[1].Get("env_steps_b").AsNumber(), 1000000);
  EXPECT_EQ(j.Get("rows")[0].Get("flipped_b").AsNumber(), 2);
  EXPECT_DOUBLE_EQ(j.Get("rows")[0].Get("reward_difference").Get("mean").AsNumber(), 2.0);
  EXPECT_EQ(j.Get("unpaired_a").size(), 2u);
  EXPECT_EQ(j.Get("every").AsNumber(), 500000);

  // Intervals of 1000000 instead: interval 0 holds 500100 and 500900; interval 1 holds A's
  // 1000200, 1500000 and 1700000 and B's 1000000; B's 2000050 is alone in interval 2.
  const CheckpointComparison wide = CompareCheckpointEvals(a, b, 1000000, 1000);
  ASSERT_EQ(wide.pairs.size(), 2u);
  EXPECT_EQ(wide.pairs[0].interval_start, 0);
  EXPECT_EQ(wide.pairs[1].a, 1u);
  EXPECT_EQ(wide.unpaired_a, (std::vector<long long>{1500000, 1700000}));
  EXPECT_EQ(wide.unpaired_b, (std::vector<long long>{2000050}));
  // Each against itself: every row pairs, every difference is zero, nothing is unpaired but the
  // last actor that shares its interval.
  const CheckpointComparison same = CompareCheckpointEvals(a, a, 0, 1000);
  ASSERT_EQ(same.pairs.size(), 3u);
  for (const CheckpointComparison::Pair& p : same.pairs) {
    EXPECT_EQ(p.a, p.b);
    EXPECT_DOUBLE_EQ(p.c.reward.mean, 0.0);
  }
  EXPECT_EQ(same.unpaired_a, (std::vector<long long>{1700000}));
}

TEST(CheckpointComparison, ListsChangedSettingsAndFollowers) {
  std::vector<RowSpec> rows_b = kRowsB;
  rows_b[1].follower = "g.bin";
  const CheckpointEvals a =
      Sweep(SweepJson("CarPush2", 500000, 1000, kRowsA, 2, ",\"eps_m\":0.5"), "a.json");
  const CheckpointEvals b =
      Sweep(SweepJson("CarPush2", 500000, 1000, rows_b, 2, ",\"eps_m\":0.4"), "b.json");
  const CheckpointComparison c = CompareCheckpointEvals(a, b, 0, 1000);
  ASSERT_EQ(c.changes.size(), 1u);  // eps'; the policies and followers are per row
  EXPECT_EQ(c.changes[0].name, "eps_m");
  const std::string text = CheckpointComparisonText(c, a, b);
  EXPECT_NE(text.find("eps_m: 0.5 -> 0.4"), std::string::npos) << text;
  EXPECT_NE(text.find("follower: not one for every row (A's rows have 1, B's 2;"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("flips"), std::string::npos) << text;  // a row of each has flips
  // No flips in either: no flip columns.
  std::vector<RowSpec> calm = kRowsA;
  calm[0].flipped = 0;
  std::vector<RowSpec> calm_b = kRowsB;
  calm_b[0].flipped = 0;
  const CheckpointEvals ca = Sweep(SweepJson("CarPush2", 500000, 1000, calm), "a");
  const CheckpointEvals cb = Sweep(SweepJson("CarPush2", 500000, 1000, calm_b), "b");
  const std::string calm_text =
      CheckpointComparisonText(CompareCheckpointEvals(ca, cb, 0, 1000), ca, cb);
  EXPECT_EQ(calm_text.find("flips"), std::string::npos) << calm_text;
  EXPECT_NE(calm_text.find("settings: the same"), std::string::npos) << calm_text;
}

// The figure's data by hand, from the rows above: each run's means at its own rows' steps, the
// paired difference at the mean of each pair's two steps with its band, and the runs named by
// their folders.
TEST(CheckpointComparison, PlotPanelsHoldEachRunsMeansAndThePairedDifference) {
  CheckpointEvals a = Sweep(SweepJson("AntPush1", 500000, 1000, kRowsA), "a.json");
  CheckpointEvals b = Sweep(SweepJson("AntPush1", 500000, 1000, kRowsB), "b.json");
  a.checkpoints = "runs/AntPush1-x-9M-0/actors/";
  b.checkpoints = "elsewhere";
  const std::vector<PlotPanel> panels =
      CheckpointComparisonPanels(CompareCheckpointEvals(a, b, 0, 1000), a, b);
  ASSERT_EQ(panels.size(), 3u);
  const PlotPanel& reward = panels[0];
  EXPECT_EQ(reward.title, "AntPush1 reward, 2 episodes per row (A blue, B orange)");
  ASSERT_EQ(reward.series.size(), 2u);
  EXPECT_EQ(reward.series[0].x, (std::vector<double>{500100, 1000200, 1500000, 1700000}));
  EXPECT_EQ(reward.series[0].y, (std::vector<double>{2, 2, 4, 5}));
  EXPECT_EQ(reward.series[1].x, (std::vector<double>{500900, 1000000, 2000050}));
  EXPECT_EQ(reward.series[1].y, (std::vector<double>{4, 1.5, 0}));
  EXPECT_EQ(reward.series[0].label, "");  // the legend is the cost panel's
  const PlotPanel& diff = panels[1];
  ASSERT_EQ(diff.series.size(), 4u);  // zero line, band below, band above, difference
  EXPECT_EQ(diff.series[3].x, (std::vector<double>{500500, 1000100}));
  EXPECT_EQ(diff.series[3].y, (std::vector<double>{2, -0.5}));
  // Standard errors 1 and 0.5 (worked out in the first test).
  EXPECT_EQ(diff.series[1].y, (std::vector<double>{1, -1}));
  EXPECT_EQ(diff.series[2].y, (std::vector<double>{3, 0}));
  EXPECT_EQ(diff.series[0].x, (std::vector<double>{500500, 1000100}));
  EXPECT_EQ(diff.series[0].y, (std::vector<double>{0, 0}));
  const PlotPanel& cost = panels[2];
  ASSERT_EQ(cost.series.size(), 2u);
  EXPECT_EQ(cost.series[0].y, (std::vector<double>{1, 0, 0.5, 0}));
  EXPECT_EQ(cost.series[1].y, (std::vector<double>{0, 1.5, 0}));
  EXPECT_EQ(cost.series[0].label, "A: AntPush1-x-9M-0");
  EXPECT_EQ(cost.series[1].label, "B: elsewhere");
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput) << e.what();
    return e.what();
  }
  return "(no error)";
}

TEST(CheckpointComparison, RefusesSweepsThatCannotBePaired) {
  const CheckpointEvals a = Sweep(SweepJson("AntPush1", 500000, 1000, kRowsA), "a.json");
  const auto compare = [&](const std::string& b_text, long long every = 0) {
    return ErrorOf([&] { CompareCheckpointEvals(a, Sweep(b_text, "b.json"), every, 1000); });
  };
  EXPECT_NE(compare(SweepJson("AntPush1", 250000, 1000, kRowsB))
                .find("a.json and b.json were run with --every 500000 and 250000: give --every N"),
            std::string::npos);
  // Another interval given: they pair.
  EXPECT_EQ(compare(SweepJson("AntPush1", 250000, 1000, kRowsB), 500000), "(no error)");
  const CheckpointEvals all_a = Sweep(SweepJson("AntPush1", 0, 1000, kRowsA), "a.json");
  EXPECT_NE(ErrorOf([&] {
              CompareCheckpointEvals(all_a, all_a, 0, 1000);
            }).find("hold every kept actor (--every 0): give --every N"),
            std::string::npos);
  EXPECT_NE(compare(SweepJson("AntPush1", 500000, 1000, {{3000000, "1,1", "0,0"}}))
                .find("have no interval of 500000 env steps with a row of both"),
            std::string::npos);
  EXPECT_NE(compare(SweepJson("AntPush2", 500000, 1000, kRowsB))
                .find("a.json and b.json are not the same episodes: environment AntPush1"),
            std::string::npos);
  EXPECT_NE(compare(SweepJson("AntPush1", 500000, 1100, kRowsB)).find("first seed 1000 against"),
            std::string::npos);
  EXPECT_NE(compare(SweepJson("AntPush1", 500000, 1000, {{500000, "1,1,1", "0,0,0"}}, 3))
                .find("2 episodes against 3"),
            std::string::npos);
}

TEST(CheckpointComparison, RefusesWhatIsNotACheckpointSweep) {
  const auto message = [](const std::string& text) {
    return ErrorOf([&] { CheckpointEvalsFromJson(Json::Parse(text), "x.json"); });
  };
  const std::string good = SweepJson("AntPush1", 500000, 1000, kRowsA);
  EXPECT_EQ(message(good), "(no error)");
  EXPECT_FALSE(IsCheckpointSweep(Json::Parse("{\"env\":\"AntPush1\",\"rows\":[]}")));
  EXPECT_TRUE(IsCheckpointSweep(Json::Parse(good)));
  EXPECT_NE(message("{\"env\":\"AntPush1\"}").find("x.json: not an `semdp eval --checkpoints`"),
            std::string::npos);
  EXPECT_NE(message(SweepJson("AntPush1", 500000, 1000, {})).find("\"rows\" is empty"),
            std::string::npos);
  EXPECT_NE(message(SweepJson("AntPush1", -5, 1000, kRowsA)).find("\"every\" is not a whole"),
            std::string::npos);
  // Out of step order: a sweep lists its rows by env steps.
  EXPECT_NE(
      message(SweepJson("AntPush1", 500000, 1000, {kRowsA[1], kRowsA[0]}))
          .find("x.json: rows[1]: env steps 500100 after 1000200: rows are not in step order"),
      std::string::npos);
  // A row's lists are checked as one evaluation's, and the message names the row.
  EXPECT_NE(message(SweepJson("AntPush1", 500000, 1000, {kRowsA[0], {1000000, "1", "0,0"}}))
                .find("x.json: rows[1]: \"rewards\" lists 1 episodes but \"episodes\" is 2"),
            std::string::npos);
  EXPECT_NE(message(SweepJson("AntPush1", 500000, 1000, {{500000, "1,1", "0,0", 3}}))
                .find("rows[0]: \"flipped_episodes\" is above \"episodes\""),
            std::string::npos);
  std::string no_policy = good;
  no_policy.replace(no_policy.find("\"policy\""), 8, "\"polixy\"");
  EXPECT_NE(message(no_policy).find("rows[0]: not an `semdp eval --checkpoints` result: it has no "
                                    "\"policy\""),
            std::string::npos);
  std::string not_object = good;
  not_object.replace(not_object.find("\"rows\":[") + 8, 0, "7,");
  EXPECT_NE(message(not_object).find("x.json: rows[0]: not an object"), std::string::npos);
}

// The command on the sweeps of two real runs (PointGoal1, seeds 4 and 5, 3000 and 2000 env
// steps, an actor kept every 1000): each line is the rows' own means and the mean of their
// per-episode differences; the third actor of the longer run has no partner; --plot draws the
// three panels. Bad input is one line and exit 2.
TEST(CompareEvalsCommand, PairsTheRowsOfTwoRealCheckpointSweeps) {
  const std::string dir = testing::FreshTempDir("compare_sweeps");
  TrainOptions first = ShortRun(dir + "/a", 3000, /*eval_every=*/0);
  Trainer(first).Run([](const TrainProgress&) {});
  TrainOptions second = ShortRun(dir + "/b", 2000, /*eval_every=*/0);
  second.seed = 5;
  Trainer(second).Run([](const TrainProgress&) {});
  for (const char* run : {"a", "b"}) {
    const auto r = testing::RunSemdp("eval PointGoal1 --checkpoints " + dir + "/" + run +
                                     "/actors --episodes 3 --seed 7 --threads 2 --out " + dir +
                                     "/" + run + "/sweep");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const std::string sa = dir + "/a/sweep/checkpoint_evals.json";
  const std::string sb = dir + "/b/sweep/checkpoint_evals.json";
  const Json ja = Json::Parse(ReadFile(sa)), jb = Json::Parse(ReadFile(sb));
  ASSERT_EQ(ja.Get("rows").size(), 3u);
  ASSERT_EQ(jb.Get("rows").size(), 2u);
  // The sweeps hold every actor (--every 0), so the interval is given.
  auto r = testing::RunSemdp("compare-evals " + sa + " " + sb + " --every 1000 --json --out " +
                             dir + "/c.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json c = Json::Parse(r.out);
  EXPECT_EQ(Json::Parse(ReadFile(dir + "/c.json")).Dump(), c.Dump());
  ASSERT_EQ(c.Get("rows").size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    const Json& row = c.Get("rows")[i];
    const Json& ra = ja.Get("rows")[i];
    const Json& rb = jb.Get("rows")[i];
    EXPECT_EQ(row.Get("env_steps_a").AsNumber(), 1000.0 * (i + 1));
    EXPECT_EQ(row.Get("env_steps_b").AsNumber(), 1000.0 * (i + 1));
    EXPECT_NEAR(row.Get("reward_a").AsNumber(), ra.Get("reward_mean").AsNumber(), 1e-12);
    EXPECT_NEAR(row.Get("reward_b").AsNumber(), rb.Get("reward_mean").AsNumber(), 1e-12);
    double sum = 0;
    for (size_t e = 0; e < 3; ++e)
      sum += rb.Get("rewards")[e].AsNumber() - ra.Get("rewards")[e].AsNumber();
    EXPECT_NEAR(row.Get("reward_difference").Get("mean").AsNumber(), sum / 3, 1e-12);
    EXPECT_EQ(row.Get("policy_a").AsString(), ra.Get("policy").AsString());
  }
  ASSERT_EQ(c.Get("unpaired_a").size(), 1u);
  EXPECT_EQ(c.Get("unpaired_a")[0].AsNumber(), 3000);
  EXPECT_EQ(c.Get("unpaired_b").size(), 0u);
  r = testing::RunSemdp("compare-evals " + sa + " " + sb + " --every 1000 --plot " + dir +
                        "/c.png");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("not paired (env steps): A 3000; B none"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wrote " + dir + "/c.png"), std::string::npos) << r.out;
  int w = 0, h = 0, n = 0;
  unsigned char* px = stbi_load((dir + "/c.png").c_str(), &w, &h, &n, 3);
  ASSERT_NE(px, nullptr);
  stbi_image_free(px);
  EXPECT_EQ(w, 900);  // three panels of 900 x 300
  EXPECT_EQ(h, 900);

  r = testing::RunSemdp("eval PointGoal1 --episodes 3 --seed 7 --json > " + dir + "/one.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ofstream(dir + "/bad.json") << "{\"checkpoints\": \"x\", \"rows\": [";
  for (const std::string& bad :
       {sa + " " + sb,  // both --every 0 and no --every
        sa + " " + sb + " --every 0", sa + " " + sb + " --every -5", sa + " " + sb + " --every x",
        sa + " " + dir + "/one.json --every 1000", dir + "/one.json " + dir + "/one.json --every 5",
        sa + " " + dir + "/bad.json --every 1000",
        dir + "/one.json " + dir + "/one.json --plot " + dir + "/p.png",
        sa + " " + sb + " --every 1000 --plot " + dir}) {
    r = testing::RunSemdp("compare-evals " + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_EQ(testing::CountLines(r.err), 1) << bad << ": " << r.err;
  }
  r = testing::RunSemdp("compare-evals " + sa + " " + dir + "/one.json --every 1000");
  EXPECT_NE(r.err.find("is a checkpoint sweep and " + dir + "/one.json one evaluation"),
            std::string::npos)
      << r.err;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace semdp::learn
