// semdp compare-evals: paired differences against sums done by hand, what makes two results
// not the same episodes, and the command on real `eval --json` output.
#include "engine/learn/eval_comparison.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "engine/core/error.h"
#include "engine/core/files.h"
#include "test_util.h"

namespace semdp::learn {
namespace {

// An eval result as `semdp eval --json` writes it, with only what a comparison reads.
std::string EvalJson(const std::string& env, const std::string& follower, double eps_m,
                     long long seed, const std::string& rewards, const std::string& costs,
                     const std::string& steps = "", int episodes = 4) {
  std::string s =
      "{\"env\":\"" + env + "\",\"policy\":\"p.bin\",\"episodes\":" + std::to_string(episodes) +
      ",\"follower\":\"" + follower + "\",\"settings\":{\"seed\":" + std::to_string(seed) +
      ",\"single_goal\":false,\"eps_m\":" + std::to_string(eps_m) + "},\"rewards\":[" + rewards +
      "],\"costs\":[" + costs + "]";
  if (!steps.empty()) s += ",\"steps\":[" + steps + "]";
  return s + "}";
}

TEST(PairedDifference, MeanStandardErrorAndCountsByHand) {
  // Differences 1, 0, 2, -1: mean 0.5; squared deviations 0.25 + 0.25 + 2.25 + 2.25 = 5, sample
  // variance 5 / 3, standard error sqrt(5 / 3) / sqrt(4).
  const PairedDifference d = Paired({1, 2, 3, 4}, {2, 2, 5, 3});
  EXPECT_DOUBLE_EQ(d.mean, 0.5);
  EXPECT_NEAR(d.se, std::sqrt(5.0 / 3.0) / 2.0, 1e-12);
  EXPECT_EQ(d.higher, 2);
  EXPECT_EQ(d.lower, 1);
  EXPECT_EQ(d.equal, 1);
  // One episode: no spread to judge by.
  const PairedDifference one = Paired({1}, {3});
  EXPECT_DOUBLE_EQ(one.mean, 2.0);
  EXPECT_DOUBLE_EQ(one.se, 0.0);
  EXPECT_THROW(Paired({1, 2}, {1}), Error);
  EXPECT_THROW(Paired({}, {}), Error);
}

TEST(EvalComparison, PairsEpisodesListsChangesAndCountsEarlyEnds) {
  const EvalRecord a = ParseEvalRecord(
      EvalJson("AntPush1", "f1.bin", 0.5, 1000, "1,2,3,4", "0,1,0,0", "1000,400,1000,1000"), "a");
  const EvalRecord b = ParseEvalRecord(
      EvalJson("AntPush1", "f2.bin", 0.4, 1000, "2,2,5,3", "0,0,2,0", "1000,1000,1000,300"), "b");
  const EvalComparison c = CompareEvals(a, b, 1000);
  EXPECT_EQ(c.episodes, 4);
  EXPECT_EQ(c.seed, 1000);
  ASSERT_EQ(c.changes.size(), 2u);  // the follower and eps', in that order; the policy is one
  EXPECT_EQ(c.changes[0].name, "follower");
  EXPECT_EQ(c.changes[0].a, "\"f1.bin\"");
  EXPECT_EQ(c.changes[0].b, "\"f2.bin\"");
  EXPECT_EQ(c.changes[1].name, "eps_m");
  EXPECT_DOUBLE_EQ(c.reward_a, 2.5);
  EXPECT_DOUBLE_EQ(c.reward_b, 3.0);
  EXPECT_DOUBLE_EQ(c.reward.mean, 0.5);
  EXPECT_NEAR(c.reward.se, std::sqrt(5.0 / 3.0) / 2.0, 1e-12);
  // Costs 0,1,0,0 -> 0,0,2,0: differences 0, -1, 2, 0, mean 0.25.
  EXPECT_DOUBLE_EQ(c.cost_a, 0.25);
  EXPECT_DOUBLE_EQ(c.cost_b, 0.5);
  EXPECT_DOUBLE_EQ(c.cost.mean, 0.25);
  EXPECT_EQ(c.cost.higher, 1);
  EXPECT_EQ(c.cost.lower, 1);
  EXPECT_EQ(c.cost.equal, 2);
  // One early end each, in different episodes: differences 0, -1, 0, 1, mean 0, sample
  // variance 2 / 3, standard error sqrt(2 / 3) / 2 = 0.408 (40.8 points).
  ASSERT_TRUE(c.has_early_ends);
  EXPECT_EQ(c.early_a, 1);
  EXPECT_EQ(c.early_b, 1);
  EXPECT_DOUBLE_EQ(c.early.mean, 0.0);
  EXPECT_NEAR(c.early.se, std::sqrt(2.0 / 3.0) / 2.0, 1e-12);
  const std::string text = EvalComparisonText(c, a, b);
  EXPECT_NE(text.find("follower: \"f1.bin\" -> \"f2.bin\""), std::string::npos) << text;
  EXPECT_NE(text.find("reward: A 2.500, B 3.000, B - A +0.500 (standard error 0.645"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("ended early: A 1, B 1 of 4, B - A +0.0 points (standard error 40.8)"),
            std::string::npos)
      << text;
  const Json j = EvalComparisonJson(c, a, b);
  EXPECT_DOUBLE_EQ(j.Get("reward_difference").Get("mean").AsNumber(), 0.5);
  EXPECT_EQ(j.Get("changes").size(), 2u);
  EXPECT_EQ(j.Get("ended_early_b").AsNumber(), 1);

  // Without steps in one of them (results written before `eval` listed them): no early ends.
  const EvalRecord old =
      ParseEvalRecord(EvalJson("AntPush1", "f1.bin", 0.5, 1000, "1,2,3,4", "0,1,0,0"), "old");
  EXPECT_FALSE(CompareEvals(old, b, 1000).has_early_ends);
  // Every episode ran its 1000 steps in both (a Car, say): one line says none ended early.
  const EvalRecord full = ParseEvalRecord(
      EvalJson("AntPush1", "f1.bin", 0.5, 1000, "1,2,3,4", "0,1,0,0", "1000,1000,1000,1000"),
      "full");
  const EvalComparison none = CompareEvals(full, full, 1000);
  ASSERT_TRUE(none.has_early_ends);
  EXPECT_EQ(none.early_a + none.early_b, 0);
  const std::string none_text = EvalComparisonText(none, full, full);
  EXPECT_NE(none_text.find("ended early: none in A or B\n"), std::string::npos) << none_text;
  EXPECT_EQ(none_text.find("points"), std::string::npos) << none_text;
  EXPECT_EQ(EvalComparisonJson(none, full, full).Get("ended_early_b").AsNumber(), 0);
  // The same result against itself: nothing changed, every difference zero.
  const EvalComparison same = CompareEvals(a, a, 1000);
  EXPECT_TRUE(same.changes.empty());
  EXPECT_EQ(same.reward.equal, 4);
  EXPECT_DOUBLE_EQ(same.reward.se, 0.0);
}

TEST(EvalComparison, RefusesResultsThatAreNotTheSameEpisodes) {
  const EvalRecord a =
      ParseEvalRecord(EvalJson("CarPush2", "f", 0.5, 1000, "1,2,3,4", "0,0,0,0"), "a.json");
  const auto message = [&](const EvalRecord& b) {
    try {
      CompareEvals(a, b, 1000);
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const std::string other_env =
      message(ParseEvalRecord(EvalJson("CarPush1", "f", 0.5, 1000, "1,2,3,4", "0,0,0,0"), "b"));
  EXPECT_NE(other_env.find("not the same episodes: environment CarPush2 against CarPush1"),
            std::string::npos)
      << other_env;
  const std::string other_seed =
      message(ParseEvalRecord(EvalJson("CarPush2", "f", 0.5, 1100, "1,2,3,4", "0,0,0,0"), "b"));
  EXPECT_NE(other_seed.find("first seed 1000 against 1100"), std::string::npos) << other_seed;
  const std::string fewer =
      message(ParseEvalRecord(EvalJson("CarPush2", "f", 0.5, 1000, "1,2", "0,0", "", 2), "b"));
  EXPECT_NE(fewer.find("4 episodes against 2"), std::string::npos) << fewer;
  std::string single = EvalJson("CarPush2", "f", 0.5, 1000, "1,2,3,4", "0,0,0,0");
  single.replace(single.find("\"single_goal\":false"), 19, "\"single_goal\":true");
  EXPECT_NE(message(ParseEvalRecord(single, "b")).find("first goal"), std::string::npos);
}

TEST(EvalComparison, RefusesWhatIsNotAnEvalResult) {
  const auto message = [](const std::string& text) {
    try {
      ParseEvalRecord(text, "x.json");
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const std::string good = EvalJson("CarPush2", "f", 0.5, 1000, "1,2,3,4", "0,0,0,0");
  EXPECT_EQ(ParseEvalRecord(good, "x.json").rewards.size(), 4u);
  EXPECT_NE(message("{\"env\":").find("x.json: malformed JSON"), std::string::npos);
  EXPECT_NE(message("[1,2]").find("not a JSON object"), std::string::npos);
  EXPECT_NE(
      message("{\"env\":\"CarPush2\",\"policy\":\"p\",\"settings\":{\"seed\":1},\"sweep\":[]}")
          .find("an eps' sweep"),
      std::string::npos);
  std::string no_rewards = good;
  no_rewards.replace(no_rewards.find("\"rewards\""), 9, "\"reward\"");
  EXPECT_NE(message(no_rewards).find("it has no \"rewards\""), std::string::npos);
  EXPECT_NE(message(EvalJson("CarPush2", "f", 0.5, 1000, "1,2,3", "0,0,0,0"))
                .find("\"rewards\" lists 3 episodes but \"episodes\" is 4"),
            std::string::npos);
  EXPECT_NE(
      message(EvalJson("CarPush2", "f", 0.5, 1000, "1,2,\"3\",4", "0,0,0,0")).find("not a number"),
      std::string::npos);
  EXPECT_NE(message(EvalJson("CarPush2", "f", 0.5, -3, "1,2,3,4", "0,0,0,0")).find("seed"),
            std::string::npos);
  std::string huge_seed = good;
  huge_seed.replace(huge_seed.find("\"seed\":1000"), 11, "\"seed\":1e19");
  EXPECT_NE(message(huge_seed).find("x.json: \"settings\".\"seed\" is not a whole number"),
            std::string::npos);
  EXPECT_NE(message(EvalJson("CarPush2", "f", 0.5, 1000, "", "", "", 0)).find("\"episodes\""),
            std::string::npos);
  // JSON has no NaN: a result holding one is malformed, not a number that poisons the means.
  EXPECT_NE(
      message(EvalJson("CarPush2", "f", 0.5, 1000, "1,NaN,3,4", "0,0,0,0")).find("malformed JSON"),
      std::string::npos);
}

// The command on two real evaluations of the same two episodes at different eps': its means
// are those `eval` printed, and bad input is one line and exit 2.
TEST(CompareEvalsCommand, ComparesRealEvaluationsAndRejectsBadInput) {
  const std::string dir = testing::FreshTempDir("compare_evals");
  auto r = testing::RunSemdp("eval MassGoal1 --episodes 2 --seed 3 --json > " + dir + "/a.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = testing::RunSemdp("eval MassGoal1 --episodes 2 --seed 3 --eps 0.3 --json > " + dir +
                        "/b.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json a = Json::Parse(ReadFile(dir + "/a.json"));
  const Json b = Json::Parse(ReadFile(dir + "/b.json"));
  r = testing::RunSemdp("compare-evals " + dir + "/a.json " + dir + "/b.json --json --out " + dir +
                        "/c.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json c = Json::Parse(r.out);
  EXPECT_EQ(c.Get("env").AsString(), "MassGoal1");
  EXPECT_EQ(c.Get("episodes").AsNumber(), 2);
  EXPECT_NEAR(c.Get("reward_a").AsNumber(), a.Get("reward_mean").AsNumber(), 1e-12);
  EXPECT_NEAR(c.Get("reward_b").AsNumber(), b.Get("reward_mean").AsNumber(), 1e-12);
  const double d0 = b.Get("rewards")[0].AsNumber() - a.Get("rewards")[0].AsNumber();
  const double d1 = b.Get("rewards")[1].AsNumber() - a.Get("rewards")[1].AsNumber();
  EXPECT_NEAR(c.Get("reward_difference").Get("mean").AsNumber(), (d0 + d1) / 2, 1e-12);
  // Two differences: sample deviation |d0 - d1| / sqrt(2), over sqrt(2).
  EXPECT_NEAR(c.Get("reward_difference").Get("se").AsNumber(), std::fabs(d0 - d1) / 2, 1e-12);
  ASSERT_EQ(c.Get("changes").size(), 1u);
  EXPECT_EQ(c.Get("changes")[0].Get("name").AsString(), "eps_m");
  EXPECT_EQ(Json::Parse(ReadFile(dir + "/c.json")).Dump(), c.Dump());
  r = testing::RunSemdp("compare-evals " + dir + "/a.json " + dir + "/b.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("eps_m: 0.5 -> 0.3"), std::string::npos) << r.out;

  r = testing::RunSemdp("eval MassGoal1 --episodes 2 --seed 4 --json > " + dir + "/other.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ofstream(dir + "/bad.json") << "{\"env\": \"MassGoal1\"";
  for (const std::string& bad :
       {dir + "/a.json " + dir + "/other.json", dir + "/a.json " + dir + "/bad.json",
        dir + "/a.json " + dir + "/missing.json", dir + "/a.json " + dir, dir + "/a.json /dev/zero",
        dir + "/a.json", dir + "/a.json " + dir + "/b.json --out " + dir,
        dir + "/a.json " + dir + "/b.json --bogus"}) {
    r = testing::RunSemdp("compare-evals " + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_EQ(testing::CountLines(r.err), 1) << bad << ": " << r.err;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace semdp::learn
