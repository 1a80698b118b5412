// The viewer in a real window under xvfb-run, driven by --script: a drag picks the floor point
// under the pointer in the docked layout's view (checked against the top camera's geometry and
// the layout's sizes worked out by hand), with the columns shown or hidden, and replans;
// a what-if preview while paused leaves the simulation alone until committed; an eps' slider
// change changes the plan's clearance; a baseline's checkpoint runs eval's episode.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "engine/core/files.h"
#include "engine/core/json.h"
#include "engine/planner/plan_problem.h"
#include "test_util.h"

namespace semdp {
namespace {

// Runs the viewer on `script`; returns the log lines (one JSON object per frame).
std::vector<Json> RunViewer(const std::string& env, const std::string& script, int frames,
                            const std::string& extra = "") {
  const std::string script_path = testing::TempPath("view_script.txt"),
                    log = testing::TempPath("view_log.jsonl");
  WriteFileAtomic(script_path, script);
  const std::string cmd = "xvfb-run -a -s '-screen 0 1600x900x24' " + std::string(SEMDP_VIEWER) +
                          " " + env + " --fresh --camera top --size 1280x720 --frames " +
                          std::to_string(frames) + " --script " + script_path + " --log " + log +
                          " " + extra + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(status, 0) << cmd;
  std::vector<Json> lines;
  std::ifstream in(log);
  for (std::string line; std::getline(in, line);) lines.push_back(Json::Parse(line));
  std::remove(script_path.c_str());
  std::remove(log.c_str());
  return lines;
}

double X(const Json& point) {
  return point[0].AsNumber();
}
double Y(const Json& point) {
  return point[1].AsNumber();
}

// The top camera sits 7.5 m above the origin looking down, fovy 45 degrees: at the floor the
// view is 2 * 7.5 * tan(22.5 deg) = 6.213 m high and aspect times that wide. Pixel (px, py) of
// the window (y from the top) in a view at (vx, vy) of vw x vh pixels is the floor point below.
Vec2 TopCameraFloorPoint(double px, double py, double vx, double vy, double vw, double vh) {
  const double half_h = 7.5 * std::tan(22.5 * M_PI / 180);
  return {((px - vx) / vw - 0.5) * 2 * half_h * vw / vh, (0.5 - (py - vy) / vh) * 2 * half_h};
}

// Paused (key at frame 0), then a drag that ends at pixel (800, 300); with `keys` first.
void ExpectDragLandsUnderThePointer(const std::string& keys, const std::vector<double>& view) {
  const std::vector<Json> log = RunViewer(
      "PointGoal1",
      "0 key space\n" + keys + "5 down 700 400\n7 move 760 340\n9 move 800 300\n10 up 800 300\n",
      24);
  ASSERT_EQ(log.size(), 24u);
  const Json& after = log.back();
  // The view the scene was drawn in, as the layout's rules give it by hand.
  ASSERT_EQ(after.Get("view").size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(after.Get("view")[i].AsNumber(), view[i]) << i;
  const Vec2 e = TopCameraFloorPoint(800, 300, view[0], view[1], view[2], view[3]);
  // Plans are made on a worker thread: a script's events wait for them, so the drag is over by
  // the last frames whatever the solver's speed.
  ASSERT_FALSE(after.Get("planning").AsBool());
  ASSERT_TRUE(after.Has("mouse_target"));
  EXPECT_NEAR(X(after.Get("mouse_target")), e.x(), 0.03);
  EXPECT_NEAR(Y(after.Get("mouse_target")), e.y(), 0.03);
  // The drag replanned once per pointer event (three after the scripted first plan: the mouse
  // goes on with the episode's count) and the subgoal went where the pointer was (within the
  // policy's 2 m range of the robot, so unclipped here).
  EXPECT_EQ(log[4].Get("plans").AsNumber(), 1);
  EXPECT_EQ(after.Get("plans").AsNumber(), 1 + 3);
  EXPECT_NEAR(X(after.Get("subgoal_world")), e.x(), 0.03);
  EXPECT_NEAR(Y(after.Get("subgoal_world")), e.y(), 0.03);
  // Paused: nothing advanced.
  for (const Json& l : log) EXPECT_EQ(l.Get("sim_step").AsNumber(), 0);
}

// The docked layout at 1280x720: a 290 px left column, a 330 px right column and a 175 px
// strip leave the scene the rectangle (290, 0) 660 x 545; the drag lands under the pointer in it.
TEST(Viewer, DragPicksTheFloorPointUnderThePointerInTheDockedView) {
  ASSERT_EQ(std::system("command -v xvfb-run > /dev/null"), 0) << "xvfb-run is not installed";
  ExpectDragLandsUnderThePointer("", {290, 0, 660, 545});
}

// Tab hides the left column, Shift+Tab the right one and the strip: the view is the window.
TEST(Viewer, HiddenColumnsGiveTheViewTheWholeWindow) {
  ExpectDragLandsUnderThePointer("1 key tab\n2 key shift+tab\n", {0, 0, 1280, 720});
}

// A press on a column is the panel's, not the floor's: no subgoal is dragged.
TEST(Viewer, APressOnAColumnDragsNothing) {
  const std::vector<Json> log =
      RunViewer("PointGoal1", "0 key space\n5 down 100 300\n7 move 120 320\n8 up 120 320\n", 12);
  ASSERT_EQ(log.size(), 12u);
  EXPECT_FALSE(log.back().Has("mouse_target"));
  EXPECT_EQ(log.back().Get("plans").AsNumber(), 1);
  EXPECT_TRUE(log.back().Get("left_column").AsBool());
}

// The columns and the strip are resized by dragging their inner edges with the real pointer
// (xdotool under Xvfb, through GLFW and ImGui): the left edge from 290 to 380 px, the right
// column's from 950 to 900, the strip's top from 545 to 500. The view is what is left:
// x 380, width 1280 - 380 - 380 = 520, height 500.
TEST(Viewer, DraggingTheEdgesResizesTheColumnsAndTheView) {
  ASSERT_EQ(std::system("command -v xdotool > /dev/null"), 0) << "xdotool is not installed";
  const std::string log = testing::TempPath("view_resize.jsonl"),
                    script = testing::TempPath("view_resize.txt"),
                    driver = testing::TempPath("view_resize.sh");
  WriteFileAtomic(script, "# the pointer is driven from outside\n");
  // Each pointer event, then a pause of some frames so ImGui sees hover, press, motion, release.
  const std::string drag = [] {
    std::string d;
    for (const char* e :
         {"mousemove 290 300", "mousedown 1", "mousemove 330 300", "mousemove 380 300", "mouseup 1",
          "mousemove 950 300", "mousedown 1", "mousemove 920 300", "mousemove 900 300", "mouseup 1",
          "mousemove 600 545", "mousedown 1", "mousemove 600 520", "mousemove 600 500", "mouseup 1",
          "mousemove 600 200"})
      d += std::string("xdotool ") + e + "; sleep 0.3\n";
    return d;
  }();
  WriteFileAtomic(driver, std::string(SEMDP_VIEWER) +
                              " PointGoal1 --fresh --size 1280x720 --frames 400 --script " +
                              script + " --log " + log + " &\npid=$!\n" +
                              // Once the window draws (its log has lines), drive the pointer.
                              "for i in $(seq 200); do [ -s " + log +
                              ".partial ] && break; sleep 0.1; done\nsleep 1\n" + drag +
                              "wait $pid\n");
  const int status = std::system(
      ("xvfb-run -a -s '-screen 0 1280x720x24' sh " + driver + " > /dev/null 2>&1").c_str());
  ASSERT_EQ(status, 0);
  std::vector<Json> lines;
  std::ifstream in(log);
  for (std::string line; std::getline(in, line);) lines.push_back(Json::Parse(line));
  ASSERT_EQ(lines.size(), 400u);
  const Json& first = lines.front().Get("view");
  EXPECT_EQ(first[0].AsNumber(), 290);
  EXPECT_EQ(first[2].AsNumber(), 660);
  const Json& last = lines.back().Get("view");
  EXPECT_NEAR(last[0].AsNumber(), 380, 2);
  EXPECT_NEAR(last[2].AsNumber(), 520, 4);
  EXPECT_NEAR(last[3].AsNumber(), 500, 2);
  for (const std::string& f : {log, script, driver}) std::remove(f.c_str());
}

TEST(Viewer, WhatIfPreviewLeavesTheSimulationAloneUntilCommitted) {
  // Running, then paused at frame 10; a drag while paused is a preview: the simulation stays at
  // its step even after unpausing, until Enter commits; then it runs with the new subgoal.
  const std::vector<Json> log =
      RunViewer("PointGoal1",
                "10 key space\n12 down 800 300\n13 up 800 300\n15 key space\n25 key enter\n", 40);
  ASSERT_EQ(log.size(), 40u);
  const double paused_at = log[10].Get("sim_step").AsNumber();
  for (int f = 10; f < 25; ++f) EXPECT_EQ(log[f].Get("sim_step").AsNumber(), paused_at) << f;
  EXPECT_GT(log[39].Get("sim_step").AsNumber(), paused_at + 10);
  EXPECT_TRUE(log[24].Get("paused").AsBool());
  EXPECT_FALSE(log[30].Get("paused").AsBool());
}

TEST(Viewer, EpsSliderChangesThePlansClearance) {
  const std::vector<Json> log =
      RunViewer("PointGoal1", "0 key space\n5 set eps 0.3\n10 set eps 0.8\n", 14);
  ASSERT_EQ(log.size(), 14u);
  EXPECT_EQ(log[7].Get("eps").AsNumber(), 0.3);
  EXPECT_EQ(log[12].Get("eps").AsNumber(), 0.8);
  EXPECT_NE(log[7].Get("min_clearance").AsNumber(), log[12].Get("min_clearance").AsNumber());
}

// Run 50 steps, pause, scrub back to step 20: the scene shows exactly the recorded state of
// step 20 (robot position, reward so far, plan). Running on from there repeats the recorded
// future exactly, since nothing was changed.
TEST(Viewer, ScrubbingReproducesTheRecordedStateAndFuture) {
  const std::vector<Json> log =
      RunViewer("PointPush1", "50 key space\n52 set scrub 20\n55 key space\n", 70);
  ASSERT_EQ(log.size(), 70u);
  auto at_step = [&](int step, int from_frame) -> const Json* {
    for (size_t f = from_frame; f < log.size(); ++f)
      if (log[f].Get("sim_step").AsNumber() == step) return &log[f];
    return nullptr;
  };
  const Json* first = at_step(20, 0);
  const Json* scrubbed = at_step(20, 52);
  ASSERT_TRUE(first && scrubbed);
  EXPECT_EQ(first->Get("robot_xy").Dump(), scrubbed->Get("robot_xy").Dump());
  EXPECT_EQ(first->Get("episode_reward").AsNumber(), scrubbed->Get("episode_reward").AsNumber());
  EXPECT_EQ(first->Get("subgoal_world").Dump(), scrubbed->Get("subgoal_world").Dump());
  EXPECT_EQ(first->Get("plans").AsNumber(), scrubbed->Get("plans").AsNumber());
  const Json* again = at_step(30, 56);
  ASSERT_TRUE(again != nullptr);
  EXPECT_EQ(at_step(30, 0)->Get("robot_xy").Dump(), again->Get("robot_xy").Dump());
}

// A slow plan (ipopt, 300 waypoints, about half a second; no time limit, so a loaded machine
// cannot stop it) is made on the worker thread: the frames go on while it runs (the log marks
// them "planning"), the scene keeps the last finished plan, and the plan arrives. With a time
// limit the plan stops early and says so.
TEST(Viewer, SlowPlansRunBesideTheFramesAndHonourTheTimeLimit) {
  const std::vector<Json> log =
      RunViewer("PointPush1",
                "0 key space\n1 set time_limit 0\n2 set waypoints 300\n4 set solver ipopt\n", 50);
  ASSERT_EQ(log.size(), 50u);
  int planning_frames = 0, run = 0;
  double max_frame_ms = 0;
  for (const Json& l : log) {
    EXPECT_GT(l.Get("frame_ms").AsNumber(), 0);
    run = l.Get("planning").AsBool() ? run + 1 : 0;
    planning_frames = std::max(planning_frames, run);
    if (l.Get("planning").AsBool())
      max_frame_ms = std::max(max_frame_ms, l.Get("frame_ms").AsNumber());
  }
  EXPECT_GE(planning_frames, 3) << "the ipopt plan did not run beside the frames";
  std::printf("ipopt at 300 waypoints: %d frames drawn while planning, the slowest %.1f ms\n",
              planning_frames, max_frame_ms);
  EXPECT_FALSE(log.back().Get("planning").AsBool());
  EXPECT_EQ(log.back().Get("solver").AsString(), "ipopt");
  EXPECT_EQ(log.back().Get("plan_stopped").AsString(), "");
  const std::vector<Json> limited = RunViewer(
      "PointPush1", "0 key space\n2 set waypoints 300\n3 set time_limit 0.05\n4 set solver ipopt\n",
      30);
  ASSERT_EQ(limited.size(), 30u);
  EXPECT_EQ(limited.back().Get("solver").AsString(), "ipopt");
  EXPECT_EQ(limited.back().Get("plan_stopped").AsString(), "time limit");
  EXPECT_FALSE(limited.back().Get("planning").AsBool());
}

// A baseline's checkpoint in the window: its actor drives the robot on raw actions, and the
// episode is eval's episode of the same seed (its reward to the last bit), with no plan; the
// planner's and follower's options are refused for it.
TEST(Viewer, ABaselineRunsTheEpisodeEvalRuns) {
  const std::string baseline =
      ProjectRoot() + "/results/PointPush1-saclag-run-seed0/actor_0002000000.bin";
  const std::vector<Json> log =
      RunViewer("PointPush1", "0 set speed 20\n", 51, "--seed 1013 --policy " + baseline);
  const Json* end = nullptr;  // the frame at the episode's last step
  for (const Json& line : log) {
    EXPECT_EQ(line.Get("method").AsString(), "sac-lagrangian");
    EXPECT_EQ(line.Get("plans").AsNumber(), 0);
    EXPECT_FALSE(line.Has("lambda"));
    if (line.Get("sim_step").AsNumber() == 1000) end = &line;
  }
  ASSERT_NE(end, nullptr) << "the episode did not reach step 1000 in 51 frames";
  const auto eval = testing::RunSemdp("eval PointPush1 --policy " + baseline +
                                      " --seed 1013 --episodes 1 --json");
  ASSERT_EQ(eval.exit_code, 0) << eval.err;
  EXPECT_EQ(end->Get("episode_reward").AsNumber(),
            Json::Parse(eval.out).Get("rewards")[0].AsNumber());
  const auto refused =
      testing::RunShell("xvfb-run -a " + std::string(SEMDP_VIEWER) +
                        " PointPush1 --fresh --frames 2 --follower x --policy " + baseline);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--follower: a sac-lagrangian policy acts on raw actions"),
            std::string::npos)
      << refused.err;
}

TEST(Viewer, BadScriptIsAClearError) {
  const std::string script = testing::TempPath("view_bad.txt");
  WriteFileAtomic(script, "3 wiggle 1 2\n");
  const auto r = testing::RunShell("xvfb-run -a " + std::string(SEMDP_VIEWER) +
                                   " PointGoal1 --fresh --frames 2 --script " + script);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.txt:1: unknown event 'wiggle'"), std::string::npos) << r.err;
  std::remove(script.c_str());
}

// Hostile scripts and signals: a press on frame 0 (before any frame drew a camera), an absurd
// pointer, frame numbers past the limit, a directory or nothing as the script, oversized
// settings, an unknown rule at an episode's end; each is one line and exit 2 (or a clean run), with
// no --log left behind. SIGTERM ends the viewer with exit 130 and neither a log nor a .partial.
TEST(Viewer, HostileScriptsAndSignalsLeaveNothingHalfWritten) {
  const std::string script = testing::TempPath("view_hostile.txt"),
                    log = testing::TempPath("view_hostile.jsonl");
  const std::string viewer = "xvfb-run -a " + std::string(SEMDP_VIEWER) + " PointGoal1 --fresh ";
  WriteFileAtomic(script, "0 down 100 100\n1 move 120 110\n2 up 120 110\n");
  auto r = testing::RunShell(viewer + "--frames 4 --script " + script + " --log " + log);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(testing::CountLines(testing::RunShell("cat " + log).out), 4);
  std::remove(log.c_str());
  for (const std::string& bad :
       {std::string("0 move 1e308 5\n"), std::string("4294967296 key space\n"),
        std::string("1 set waypoints 1000000000\n"), std::string("1 set iterations -3\n"),
        std::string("1 set at_end sometimes\n")}) {
    WriteFileAtomic(script, bad);
    r = testing::RunShell(viewer + "--frames 4 --script " + script + " --log " + log);
    EXPECT_EQ(r.exit_code, 2) << bad << r.err;
    EXPECT_EQ(testing::CountLines(r.err), 1) << bad << r.err;
    EXPECT_FALSE(std::filesystem::exists(log)) << bad;
    EXPECT_FALSE(std::filesystem::exists(log + ".partial")) << bad;
  }
  r = testing::RunShell(viewer + "--frames 2 --at-end sometimes");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("unknown episode-end rule 'sometimes'"), std::string::npos) << r.err;
  for (const std::string& path : {testing::TempPath("view_missing.txt"), std::string("/tmp")}) {
    r = testing::RunShell(viewer + "--frames 2 --script " + path);
    EXPECT_EQ(r.exit_code, 2) << path << r.err;
  }
  // The viewer's own exit status, from a shell under xvfb-run: xvfb-run's cleanup itself
  // fails now and then (exit 5) after a child that exits with 130 (measured here: 2 of 6).
  // --frames bounds the run (minutes) should the signal miss it.
  r = testing::RunShell("(xvfb-run -a sh -c '" + std::string(SEMDP_VIEWER) +
                        " PointGoal1 --fresh --frames 3000 --log " + log +
                        "; echo rc=$?' & pid=$!; sleep 4; " +
                        "pkill -TERM -P $(pgrep -d, -P $pid) -x semdp-view; wait $pid)");
  EXPECT_NE(r.out.find("rc=130"), std::string::npos) << r.out << r.err;
  EXPECT_FALSE(std::filesystem::exists(log));
  EXPECT_FALSE(std::filesystem::exists(log + ".partial"));
  std::remove(script.c_str());
}

}  // namespace
}  // namespace semdp
