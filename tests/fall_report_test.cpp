// The fall report (semdp summarize-falls): hand-built sidecars whose falls, activities and counts
// are worked out below, and the command on the same file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "engine/core/error.h"
#include "engine/core/files.h"
#include "engine/core/json.h"
#include "engine/loop/fall_report.h"
#include "test_util.h"

namespace semdp {
namespace {

// One sidecar line of an Ant (0.1 s per env step) at x_m along the line y = 0.2. A plan starts
// every 10 steps (1, 11, ...) unless `planned` says otherwise (0 or 1).
std::string Line(uint64_t seed, int step, double x_m, double up_z, double torso_z, bool target_last,
                 double subgoal_x, bool flipped, double subgoal_y = 0.0, int planned = -1) {
  Json j = Json::Object();
  j.Set("frame", step)
      .Set("episode_seed", static_cast<unsigned long long>(seed))
      .Set("step", step)
      .Set("time_s", 0.1 * step)
      .Set("robot", Json(std::vector<double>{x_m, 0.2, torso_z}))
      .Set("robot_up_z", up_z)
      .Set("planned", planned < 0 ? step % 10 == 1 : planned == 1)
      .Set("subgoal", Json(std::vector<double>{subgoal_x, subgoal_y}))
      .Set("target_last", target_last)
      .Set("flipped", flipped);
  return j.Dump() + "\n";
}

// Walking speed at a frame is the distance over the last 5 steps (fewer at the start) / time.
// Episode 1 (seed 5, 120 steps): the subgoal never moves (anchored at step 1). Steps 1-40 walk
// 0.02 m a step (0.2 m/s; the first frame 0); 41-120 target the plan's end: 41-50 are
// "plan_end" (less than 50 steps since step 1), 51-120 "parked" (70). At step 120 the torso is
// at 0.079 m, upright: a sink that began at 120, parked, at speed 0 (it stands still from 40).
// Episode 2 (seed 6, 30 steps): the subgoal jumps 0.5 m at steps 11 and 21; target_last from 21.
// x = 0.04 m per step up to step 24: steps 1-20 walk at 0.4 m/s (the first frame 0). Tilt 0.7
// at 25, back to 0.9 at 26, then 0.6, 0.2, -0.5, -0.9 (flipped) at 27-30: the fall's last
// tilted run begins at 27, at the plan's end 6 steps after the subgoal moved: a tip that began
// in "plan_end", at the speed of step 26: (0.96 - 0.84) m / 0.5 s = 0.24 m/s.
// Episode 3 (seed 6 again, steps 1-10: a new episode since the step went back): 10 walking
// steps at 0.7 m/s (the first frame 0), no fall.
// Episode 4 (seed 7, 10 steps): as episode 3, but the torso sinks to 0.07 m at step 10: a sink
// while walking at 0.7 m/s (five steps of 0.07 m over 0.5 s before step 10). Its second plan,
// at step 6, turns to a subgoal at (0.35, 2.0): from the robot at (0.42, 0.2) that is about
// 92 degrees against about -6 for the first plan's (2, 0) from (0.07, 0.2), a turn of about 98.
// Walking by speed band: < 0.3 m/s: 40 + 1 + 1 + 1 = 43; 0.3-0.6: 19; >= 0.6: 9 + 9 = 18, with
// episode 4's fall. By plan turn: episodes 1-3 and steps 1-5 of episode 4 turn less than 15
// degrees (the turns of episode 1 grow from 3 to 9 degrees as the robot passes below its
// subgoal; episode 2's subgoals are nearer than 0.25 m until step 21, which has no plan before it
// to turn from): 40 + 20 + 10 + 5 = 75 steps; steps 6-10 of episode 4 turn 90 or more, with its
// fall.
std::string HandSidecar() {
  std::string s;
  for (int t = 1; t <= 120; ++t)
    s += Line(5, t, 0.02 * std::min(t, 40), 1.0, t == 120 ? 0.079 : 0.14, t > 40, 1.0, t == 120);
  for (int t = 1; t <= 30; ++t) {
    const double up[] = {0.7, 0.9, 0.6, 0.2, -0.5, -0.9};
    const double u = t < 25 ? 1.0 : up[t - 25];
    s += Line(6, t, 0.04 * std::min(t, 24), u, t == 30 ? 0.06 : 0.15, t > 20, 0.5 * ((t - 1) / 10),
              t == 30);
  }
  for (int t = 1; t <= 10; ++t) s += Line(6, t, 0.07 * t, 0.99, 0.15, false, 2.0, false);
  for (int t = 1; t <= 10; ++t)
    s += Line(7, t, 0.07 * t, 0.99, t == 10 ? 0.07 : 0.15, false, t < 6 ? 2.0 : 0.35, t == 10,
              t < 6 ? 0.0 : 2.0, t == 1 || t == 6 ? 1 : 0);
  return s;
}

TEST(FallReport, ClassifiesFallsAndActivitiesOnAHandBuiltSidecar) {
  const FallReport r = ReadFallReport(HandSidecar());
  ASSERT_EQ(r.episodes.size(), 4u);
  const EpisodeFall& a = r.episodes[0];
  EXPECT_EQ(a.seed, 5u);
  EXPECT_EQ(a.steps, 120);
  EXPECT_TRUE(a.flipped);
  EXPECT_FALSE(a.tipped);
  EXPECT_EQ(a.fall_start_step, 120);
  EXPECT_EQ(a.activity_at_fall, LoopActivity::kParked);
  EXPECT_EQ(a.steps_in[0], 40);
  EXPECT_EQ(a.steps_in[1], 10);
  EXPECT_EQ(a.steps_in[2], 70);
  EXPECT_DOUBLE_EQ(a.min_torso_z_m, 0.079);
  EXPECT_DOUBLE_EQ(a.speed_at_fall_mps, 0);
  const EpisodeFall& b = r.episodes[1];
  EXPECT_EQ(b.seed, 6u);
  EXPECT_TRUE(b.flipped);
  EXPECT_TRUE(b.tipped);
  EXPECT_EQ(b.fall_start_step, 27);
  EXPECT_EQ(b.activity_at_fall, LoopActivity::kPlanEnd);
  EXPECT_EQ(b.steps_in[0], 20);
  EXPECT_EQ(b.steps_in[1], 10);
  EXPECT_EQ(b.steps_in[2], 0);
  EXPECT_NEAR(b.speed_at_fall_mps, 0.24, 1e-12);
  const EpisodeFall& c = r.episodes[2];
  EXPECT_EQ(c.steps, 10);
  EXPECT_FALSE(c.flipped);
  EXPECT_EQ(c.steps_in[0], 10);
  const EpisodeFall& d = r.episodes[3];
  EXPECT_TRUE(d.flipped);
  EXPECT_FALSE(d.tipped);
  EXPECT_EQ(d.fall_start_step, 10);
  EXPECT_EQ(d.activity_at_fall, LoopActivity::kWalking);
  EXPECT_NEAR(d.speed_at_fall_mps, 0.7, 1e-12);
  const double first = std::atan2(0.0 - 0.2, 2.0 - 0.07),
               second = std::atan2(2.0 - 0.2, 0.35 - 0.42);
  EXPECT_NEAR(d.turn_at_fall_deg, (second - first) * 180 / M_PI, 1e-9);
  EXPECT_NEAR(d.turn_at_fall_deg, 98.1, 0.1);
  EXPECT_EQ(r.tips, 1);
  EXPECT_EQ(r.sinks, 2);
  EXPECT_EQ(r.steps_in[0], 80);
  EXPECT_EQ(r.steps_in[1], 20);
  EXPECT_EQ(r.steps_in[2], 70);
  EXPECT_EQ(r.walking_steps_at_speed[0], 43);
  EXPECT_EQ(r.walking_steps_at_speed[1], 19);
  EXPECT_EQ(r.walking_steps_at_speed[2], 18);
  EXPECT_EQ(r.walking_falls_at_speed[0], 0);
  EXPECT_EQ(r.walking_falls_at_speed[1], 0);
  EXPECT_EQ(r.walking_falls_at_speed[2], 1);
  EXPECT_EQ(r.walking_steps_at_turn[0], 75);
  EXPECT_EQ(r.walking_steps_at_turn[1], 0);
  EXPECT_EQ(r.walking_steps_at_turn[2], 0);
  EXPECT_EQ(r.walking_steps_at_turn[3], 5);
  EXPECT_EQ(r.walking_falls_at_turn[0], 0);
  EXPECT_EQ(r.walking_falls_at_turn[3], 1);
  EXPECT_EQ(r.falls_in[0], 1);
  EXPECT_EQ(r.falls_in[1], 1);
  EXPECT_EQ(r.falls_in[2], 1);
  // Per 1000 steps: walking 1 / 80 = 12.50, plan_end 1 / 20 = 50, parked 1 / 70 = 14.29, and
  // walking at 0.6 m/s or more 1 / 18 = 55.56.
  const std::string summary = FallReportSummary(r);
  EXPECT_NE(summary.find("4 episodes, 3 ended by a fall: 1 tipped over, 2 sank upright"),
            std::string::npos)
      << summary;
  for (const char* row :
       {"walking        80 env steps,   1 falls began there (12.50 per 1000)",
        "plan_end       20 env steps,   1 falls began there (50.00 per 1000)",
        "parked         70 env steps,   1 falls began there (14.29 per 1000)",
        "walking < 0.3 m/s        43 env steps,   0 falls", "walking 0.3-0.6 m/s      19 env steps",
        "walking >= 0.6 m/s       18 env steps,   1 falls began there (55.56 per 1000)",
        "walking, plan turned < 15 deg        75 env steps,   0 falls",
        "walking, plan turned >= 90 deg        5 env steps,   1 falls began there (200.00 per "
        "1000)"})
    EXPECT_NE(summary.find(row), std::string::npos) << row << "\n" << summary;
  const std::string csv = FallReportCsv(r);
  EXPECT_NE(csv.find("\n5,120,1,sink,120,parked,40,10,70,0.0790,0.000,0.0\n"), std::string::npos)
      << csv;
  EXPECT_NE(csv.find("\n6,30,1,tip,27,plan_end,20,10,0,0.0600,0.240,0.0\n"), std::string::npos)
      << csv;
  EXPECT_NE(csv.find("\n6,10,0,,0,,10,0,0,0.1500,,\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n7,10,1,sink,10,walking,10,0,0,0.0700,0.700,98.1\n"), std::string::npos)
      << csv;
}

TEST(FallReport, RejectsWhatIsNotALoopSidecarNamingTheLine) {
  auto message = [](const std::string& text) {
    try {
      ReadFallReport(text);
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string good = Line(1, 1, 0.0, 1.0, 0.14, false, 0.0, false);
  EXPECT_EQ(message(good + "{not json\n").rfind("line 2: ", 0), 0u) << message(good + "{not");
  EXPECT_NE(message(good + "[1, 2]\n").find("line 2: not a JSON object"), std::string::npos);
  // An environment run without the loop has no plan, so no target.
  Json no_plan = Json::Parse(good);
  Json stripped = Json::Object();
  for (const auto& [k, v] : no_plan.Items())
    if (k != "target_last") stripped.Set(k, v);
  EXPECT_NE(message(good + stripped.Dump()).find("line 2: no \"target_last\""), std::string::npos);
  // A baseline's frame (`record` of a sac checkpoint): raw actions, null planner fields.
  Json baseline = Json::Object();
  for (const auto& [k, v] : no_plan.Items())
    if (k != "planned" && k != "target_last" && k != "subgoal") baseline.Set(k, v);
  baseline.Set("lambda", nullptr).Set("action", Json(std::vector<double>{0.1, -0.2}));
  EXPECT_NE(message(good + baseline.Dump()).find("line 2: a baseline's frame"), std::string::npos)
      << message(good + baseline.Dump());
  // Today's sidecars say who chose the actions: `method` decides, whatever the other fields.
  Json sac = Json::Parse(Line(1, 2, 0.0, 1.0, 0.14, false, 0.0, false));
  sac.Set("method", "sac-lagrangian");
  EXPECT_NE(message(good + sac.Dump()).find("line 2: a baseline's frame"), std::string::npos);
  Json loop = Json::Parse(Line(1, 2, 0.0, 1.0, 0.14, false, 0.0, false));
  loop.Set("method", "semdp");
  EXPECT_EQ(message(good + loop.Dump()), "no error");
  baseline.Set("method", "semdp");  // a loop line with a null lambda (before its first plan)
  EXPECT_EQ(message(good + baseline.Dump()).find("a baseline's frame"), std::string::npos);
  EXPECT_NE(message(Line(1, 0, 0.0, 1.0, 0.14, false, 0.0, false)).find("line 1: step below 1"),
            std::string::npos);
  Json huge_step = Json::Parse(Line(1, 2, 0.0, 1.0, 0.14, false, 0.0, false));
  huge_step.Set("step", 3e10);
  EXPECT_NE(message(good + huge_step.Dump()).find("line 2: step below 1 or above 1e9"),
            std::string::npos);
  Json nan_pose = Json::Parse(Line(1, 2, 0.0, 1.0, 0.14, false, 0.0, false));
  nan_pose.Set("robot_up_z", std::nan(""));  // written as null: not a number
  EXPECT_NE(message(good + nan_pose.Dump()).find("line 2: "), std::string::npos);
  Json nan_subgoal = Json::Parse(Line(1, 2, 0.0, 1.0, 0.14, false, 0.0, false));
  nan_subgoal.Set("subgoal", Json(std::vector<double>{std::nan(""), 0.0}));
  EXPECT_NE(message(good + nan_subgoal.Dump()).find("line 2: "), std::string::npos);
  EXPECT_EQ(message("\n  \n"), "no frames in the sidecar");
}

TEST(SummarizeFallsCommand, PrintsTheSummaryWritesTheCsvAndRejectsBadInput) {
  const std::string dir = testing::FreshTempDir("falls");
  std::ofstream(dir + "/run.jsonl") << HandSidecar();
  const std::string semdp = std::string(SEMDP_BINARY) + " summarize-falls ";
  auto r = testing::RunShell(semdp + dir + "/run.jsonl --out " + dir + "/falls.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const FallReport report = ReadFallReport(HandSidecar());
  EXPECT_EQ(r.out, FallReportSummary(report) + "wrote " + dir + "/falls.csv (4 episodes)\n");
  EXPECT_EQ(ReadFile(dir + "/falls.csv"), FallReportCsv(report));
  std::ofstream(dir + "/bad.jsonl") << "{\"frame\": 0}\n";
  for (const std::string& bad : {dir + "/missing.jsonl", dir + "/bad.jsonl", dir,
                                 dir + "/run.jsonl --out " + dir + "/nodir/x.csv"}) {
    r = testing::RunShell(semdp + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << bad << ": " << r.err;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace semdp
