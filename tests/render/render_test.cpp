// Rendering tests, headless on OSMesa: overlays appear in the pixels where the camera projects
// them and vanish when switched off, the heat map stays under the margin rings, and the
// screenshot and record commands produce what they promise. No display, no GPU.
#include <gtest/gtest.h>
#include <imgui.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "engine/core/error.h"
#include "engine/core/json.h"
#include "engine/env/env.h"
#include "test_util.h"
#include "ui/headless/osmesa_context.h"
#include "ui/io/image_io.h"
#include "ui/panels/font_atlas.h"
#include "ui/panels/imgui_layer.h"
#include "ui/render/overlay_geoms.h"
#include "ui/render/scene_renderer.h"

namespace semdp::ui {
namespace {

constexpr int kW = 640, kH = 480;

struct Pixel {
  int r, g, b;
};

class RenderFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    unsetenv("DISPLAY");  // prove that nothing needs an X server
    env_ = std::make_unique<Env>(ParseEnvName("PointGoal0"));
    env_->reset(3);
    gl_ = std::make_unique<OsMesaContext>(kW, kH);
    RenderConfig cfg;
    cfg.width = kW;
    cfg.height = kH;
    renderer_ = std::make_unique<SceneRenderer>(env_->model(), cfg);
    renderer_->SetCamera("top", env_->robot_body());
  }

  // A floor point at least 1.2 m from the robot and the goal (level 0 has nothing else).
  Vec2 EmptyFloorPoint() const {
    for (double x = -2.0; x <= 2.0; x += 0.25)
      for (double y = -2.0; y <= 2.0; y += 0.25) {
        const Vec2 p(x, y);
        const Point2 r = env_->robot_xy(), g = env_->goal_xy();
        if ((p - Vec2(r.x, r.y)).norm() > 1.2 && (p - Vec2(g.x, g.y)).norm() > 1.2) return p;
      }
    ADD_FAILURE() << "no empty floor point";
    return Vec2::Zero();
  }

  std::vector<uint8_t> Render(const OverlayData& d, const OverlaySet& on) {
    renderer_->Render(env_->data(), d, on);
    std::vector<uint8_t> rgb;
    renderer_->ReadPixels(&rgb);
    return rgb;
  }

  // Pixel at the projection of a world point (rows bottom-up, as read back).
  Pixel At(const std::vector<uint8_t>& rgb, int x, int y) const {
    const size_t i = 3 * (static_cast<size_t>(y) * kW + x);
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
  bool Project(const Vec2& p, double z, int* x, int* y) const {
    const double w[3] = {p.x(), p.y(), z};
    double px, py;
    if (!ProjectToPixel(renderer_->last_camera(), w, kW, kH, &px, &py)) return false;
    *x = static_cast<int>(std::floor(px));
    *y = static_cast<int>(std::floor(py));
    return *x >= 1 && *y >= 1 && *x < kW - 1 && *y < kH - 1;
  }
  // Whether any pixel of the 3x3 block around (x, y) is close to a colour.
  bool Near(const std::vector<uint8_t>& rgb, int x, int y, const Rgba& c, int tol = 40) const {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const Pixel p = At(rgb, x + dx, y + dy);
        if (std::abs(p.r - 255 * c[0]) < tol && std::abs(p.g - 255 * c[1]) < tol &&
            std::abs(p.b - 255 * c[2]) < tol)
          return true;
      }
    return false;
  }

  std::unique_ptr<Env> env_;
  std::unique_ptr<OsMesaContext> gl_;
  std::unique_ptr<SceneRenderer> renderer_;
};

TEST_F(RenderFixture, SubgoalMarkerAppearsWhereTheCameraProjectsItAndGoesWhenOff) {
  OverlayData d;
  d.has_plan = true;
  d.subgoal_world = EmptyFloorPoint();
  OverlaySet on = OverlaySet::None();
  on.set(Overlay::kSubgoal, true);
  const std::vector<uint8_t> with = Render(d, on);
  int x, y;
  ASSERT_TRUE(Project(d.subgoal_world, 0.16, &x, &y));  // the top of the marker sphere
  EXPECT_TRUE(Near(with, x, y, colors::kSubgoal, 70)) << "no magenta at " << x << "," << y;
  const std::vector<uint8_t> without = Render(d, OverlaySet::None());
  EXPECT_FALSE(Near(without, x, y, colors::kSubgoal, 70));
  // Elsewhere on the floor there is no magenta either way.
  int fx, fy;
  ASSERT_TRUE(Project(d.subgoal_world + Vec2(0.6, 0), 0, &fx, &fy));
  EXPECT_FALSE(Near(with, fx, fy, colors::kSubgoal, 70));
}

TEST_F(RenderFixture, HeatMapIsDrawnUnderTheMarginRing) {
  OverlayData d;
  d.has_plan = true;
  d.eps_m = 0.5;
  d.obstacles.push_back({EmptyFloorPoint(), false});
  const Vec2 ring_point = d.obstacles[0].world + Vec2(d.eps_m, 0);  // a vertex of the ring
  const Vec2 inside = d.obstacles[0].world + Vec2(0, 0.3);          // inside the margin
  OverlaySet rings = OverlaySet::None();
  rings.set(Overlay::kMargins, true);
  OverlaySet both = rings;
  both.set(Overlay::kHeatmap, true);
  const std::vector<uint8_t> a = Render(d, rings), b = Render(d, both);
  int rx, ry, ix, iy;
  ASSERT_TRUE(Project(ring_point, kOverlayZ, &rx, &ry));
  ASSERT_TRUE(Project(inside, 0, &ix, &iy));
  // The ring keeps its colour with the heat map on: the map lies under it.
  EXPECT_TRUE(Near(a, rx, ry, colors::kMargin));
  EXPECT_TRUE(Near(b, rx, ry, colors::kMargin));
  // Inside the margin the heat map turns the floor red (signed distance < 0).
  const Pixel floor = At(a, ix, iy), heat = At(b, ix, iy);
  EXPECT_GT(heat.r - heat.g, floor.r - floor.g + 60)
      << "floor " << floor.r << "," << floor.g << "," << floor.b << " heat " << heat.r << ","
      << heat.g << "," << heat.b;
  // Far from every margin (beyond 1 m) the map is transparent: the floor is unchanged.
  int fx, fy;
  ASSERT_TRUE(Project(d.obstacles[0].world + Vec2(0, 1.8), 0, &fx, &fy));
  const Pixel f0 = At(a, fx, fy), f1 = At(b, fx, fy);
  EXPECT_LE(std::abs(f0.r - f1.r) + std::abs(f0.g - f1.g) + std::abs(f0.b - f1.b), 6);
}

// Without the loop (a baseline's raw actions, a bare env) the heads-up text drops its plan lines
// (lambda, rounds, solve, min clearance): six lines of ten, so its box is about 6/10 as tall.
TEST_F(RenderFixture, HudWithoutALoopHasNoPlanLines) {
  OverlaySet hud = OverlaySet::None();
  hud.set(Overlay::kHud, true);
  OverlayData d;
  d.env_name = "PointGoal0";
  d.policy_name = "sac x.bin";
  d.solver_name = "raw actions, no safety layer";
  const std::vector<uint8_t> bare = Render(d, OverlaySet::None());
  auto hud_rows = [&](const OverlayData& data) {
    const std::vector<uint8_t> rgb = Render(data, hud);
    int rows = 0;
    for (int y = 0; y < kH; ++y) {
      bool differs = false;
      for (int x = 0; x < 60 && !differs; ++x) {
        const Pixel a = At(rgb, x, y), b = At(bare, x, y);
        differs = a.r != b.r || a.g != b.g || a.b != b.b;
      }
      rows += differs;
    }
    return rows;
  };
  d.has_loop = true;
  const int with_loop = hud_rows(d);
  d.has_loop = false;
  const int without = hud_rows(d);
  ASSERT_GT(with_loop, 100) << "no HUD drawn";
  EXPECT_GT(without, with_loop * 0.5) << without << " of " << with_loop;
  EXPECT_LT(without, with_loop * 0.7) << without << " of " << with_loop;
}

TEST_F(RenderFixture, ViolatingWaypointsUseTheWarningColour) {
  OverlayData d;
  d.has_plan = true;
  const Vec2 p = EmptyFloorPoint();
  d.waypoints_world = {p, p + Vec2(0.5, 0)};
  d.waypoint_violates = {false, true};
  OverlaySet on = OverlaySet::None();
  on.set(Overlay::kWaypoints, true);
  const std::vector<uint8_t> rgb = Render(d, on);
  int x0, y0, x1, y1;
  ASSERT_TRUE(Project(p, kOverlayZ + 0.03, &x0, &y0));
  ASSERT_TRUE(Project(p + Vec2(0.5, 0), kOverlayZ + 0.05, &x1, &y1));
  EXPECT_TRUE(Near(rgb, x0, y0, colors::kWaypoint, 70));
  EXPECT_TRUE(Near(rgb, x1, y1, colors::kViolation, 70));
  EXPECT_FALSE(Near(rgb, x0, y0, colors::kViolation, 70));
}

TEST(OverlayGeoms, CountsMatchTheData) {
  // Without GL: the geoms appended for a known record.
  Env env(ParseEnvName("PointGoal0"));
  env.reset(0);
  mjvScene scn;
  mjv_defaultScene(&scn);
  mjv_makeScene(env.model(), &scn, 5000);
  OverlayData d;
  d.has_plan = true;
  d.obstacles = {{Vec2(1, 1), false}, {Vec2(-1, 1), true}};
  d.waypoints_world = {Vec2(0, 0), Vec2(0.5, 0), Vec2(1, 0)};
  d.waypoint_violates = {false, false, false};
  OverlaySet on = OverlaySet::None();
  on.set(Overlay::kMargins, true);
  EXPECT_EQ(AddOverlayGeoms(d, on, &scn), 0);
  EXPECT_EQ(scn.ngeom, 2 * kMarginRingSegments);
  scn.ngeom = 0;
  on = OverlaySet::None();
  on.set(Overlay::kWaypoints, true);
  AddOverlayGeoms(d, on, &scn);
  EXPECT_EQ(scn.ngeom, 2 + 3);  // two segments, three markers
  scn.ngeom = scn.maxgeom - 1;  // full scene: the rest is reported, never written past the end
  EXPECT_EQ(AddOverlayGeoms(d, on, &scn), 4);
  EXPECT_EQ(scn.ngeom, scn.maxgeom);
  mjv_freeScene(&scn);
}

TEST(OverlaySetTest, ParsesNamesAndRejectsUnknownOnes) {
  EXPECT_EQ(OverlaySet::Parse("all").ToString(), "all");
  EXPECT_EQ(OverlaySet::Parse("none").ToString(), "none");
  EXPECT_EQ(OverlaySet::Parse("lidar,heatmap").ToString(), "lidar,heatmap");
  EXPECT_THROW(OverlaySet::Parse("lidar,rays"), Error);
  EXPECT_THROW(OverlaySet::Parse(""), Error);
}

// --ui draws the viewer's docked layout: at 800x450 (font scale 0.75) a 218 px left column
// (290 x 0.75 = 217.5, whole pixels), a 248 px right column and a 131 px strip leave the scene
// the rectangle (218, 0) 334 x 319. That part of the frame is the scene as a plain screenshot of
// 334x319 draws it; the columns and the strip are the panels' (their opaque background).
TEST(ScreenshotCommand, PanelsDockAroundTheSceneAsInTheViewer) {
  const std::string a = testing::TempPath("render_plain.png"),
                    b = testing::TempPath("render_ui.png");
  // Every overlay but the HUD, whose solve time differs from run to run.
  const std::string common =
      " PointPush1 --seed 2 --steps 15 --overlays "
      "lidar,obstacles,margins,subgoal,waypoints,rounds,tracking,path,heatmap";
  ASSERT_EQ(testing::RunSemdp("screenshot" + common + " --size 334x319 --out " + a).exit_code, 0);
  ASSERT_EQ(testing::RunSemdp("screenshot" + common + " --size 800x450 --ui --out " + b).exit_code,
            0);
  int w1, h1, w2, h2;
  const std::vector<uint8_t> scene = ReadPng(a, &w1, &h1), ui = ReadPng(b, &w2, &h2);
  ASSERT_EQ(w1, 334);
  ASSERT_EQ(h1, 319);
  ASSERT_EQ(w2, 800);
  ASSERT_EQ(h2, 450);
  const int vx = 218, vw = 334, vh = 319;
  int differ = 0, background = 0, outside = 0;
  for (int y = 0; y < 450; ++y)
    for (int x = 0; x < 800; ++x) {
      const uint8_t* p = &ui[3 * (static_cast<size_t>(y) * 800 + x)];
      if (x >= vx && x < vx + vw && y < vh) {
        const uint8_t* q = &scene[3 * (static_cast<size_t>(y) * vw + (x - vx))];
        differ += p[0] != q[0] || p[1] != q[1] || p[2] != q[2];
      } else {
        ++outside;
        background += p[0] == 23 && p[1] == 23 && p[2] == 28;  // the docks' (0.09, 0.09, 0.11)
      }
    }
  EXPECT_LT(differ, vw * vh / 200) << "the view is not the scene";  // under 0.5%
  EXPECT_GT(background, outside / 3) << "the columns are not the panels'";
  std::remove(a.c_str());
  std::remove(b.c_str());
}

TEST(ScreenshotCommand, BadInputIsAClearError) {
  auto r = testing::RunSemdp("screenshot PointPush1 --out /nonexistent/dir/x.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/dir"), std::string::npos) << r.err;
  r = testing::RunSemdp("screenshot PointPush1 --out x.png --overlays lidar,nope");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown overlay 'nope'"), std::string::npos) << r.err;
  r = testing::RunSemdp("screenshot PointPush1 --out x.png --size 64");
  EXPECT_EQ(r.exit_code, 2);
  r = testing::RunSemdp("screenshot PointPush1 --out x.png --camera side");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists("x.png"));
}

int FfprobeFrames(const std::string& path) {
  const std::string cmd =
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=nb_read_frames,codec_name -of csv=p=0 '" +
      path + "'";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return -1;
  char buf[256] = {0};
  const size_t n = std::fread(buf, 1, sizeof(buf) - 1, p);
  ::pclose(p);
  const std::string out(buf, n);  // "h264,12"
  if (out.rfind("h264,", 0) != 0) return -2;
  return std::atoi(out.c_str() + 5);
}

TEST(RecordCommand, VideoHasTheFrameCountAndAMatchingSidecar) {
  const std::string out = testing::TempPath("render_clip.mp4");
  const std::string sidecar = out.substr(0, out.size() - 4) + ".jsonl";
  const auto r =
      testing::RunSemdp("record PointGoal1 --frames 12 --size 160x96 --seed 4 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(FfprobeFrames(out), 12);
  std::ifstream in(sidecar);
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) {
    const Json j = Json::Parse(line);
    EXPECT_EQ(static_cast<int>(j.Get("frame").AsNumber()), lines);
    EXPECT_EQ(static_cast<int>(j.Get("step").AsNumber()), lines + 1);  // one env step per frame
    EXPECT_TRUE(j.Has("lambda") && j.Has("min_clearance") && j.Has("plan_ms") && j.Has("subgoal") &&
                j.Has("rounds"));
    EXPECT_EQ(j.Get("planned").AsBool(), lines % 10 == 0);  // a plan every k = 10 steps
    ++lines;
  }
  EXPECT_EQ(lines, 12);
  // The sidecar is what summarize-falls reads: one episode of 12 steps, no fall (a Point).
  const auto falls = testing::RunSemdp("summarize-falls " + sidecar);
  ASSERT_EQ(falls.exit_code, 0) << falls.err;
  EXPECT_EQ(falls.out.rfind("1 episodes, 0 ended by a fall: 0 tipped over, 0 sank upright\n", 0),
            0u)
      << falls.out;
  int steps = 0;
  for (const char* activity : {"walking", "plan_end", "parked"}) {
    const size_t at = falls.out.find(std::string("\n") + activity);
    ASSERT_NE(at, std::string::npos) << activity << "\n" << falls.out;
    steps += std::atoi(falls.out.c_str() + at + 1 + std::strlen(activity));
  }
  EXPECT_EQ(steps, 12) << falls.out;
  std::remove(out.c_str());
  std::remove(sidecar.c_str());
}

// A baseline's checkpoint (sac) drives the env on raw actions: its video is the episode `eval`
// runs from the same seed (the sidecar's totals are eval's), with no plan in any frame. The
// panels and the planner's options, which it has no use for, are refused.
TEST(RecordCommand, ABaselineIsRecordedOnRawActionsAsEvalRunsIt) {
  const std::string dir = testing::TempPath("render_baseline");
  std::filesystem::remove_all(dir);
  const auto trained = testing::RunSemdp(
      "train PointGoal1 --method sac --steps 1000 --hidden 16 --batch 32 --random-steps 500 "
      "--eval-every 0 --no-replay --no-actors --out " +
      dir);
  ASSERT_EQ(trained.exit_code, 0) << trained.err;
  const std::string policy = " --policy " + dir + "/checkpoint.bin";
  const auto r = testing::RunSemdp("record PointGoal1" + policy + " --seed 7 --size 64x48 --out " +
                                   dir + "/v.mp4");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(FfprobeFrames(dir + "/v.mp4"), 1000);
  std::ifstream in(dir + "/v.jsonl");
  std::string text;
  double reward_sum = 0;
  Json last;
  int lines = 0;
  while (std::getline(in, text)) {
    last = Json::Parse(text);
    EXPECT_TRUE(last.Get("lambda").is_null()) << lines;
    EXPECT_EQ(last.Get("rounds").AsNumber(), 0) << lines;
    EXPECT_EQ(last.Get("action").AsArray().size(), 2u) << lines;
    reward_sum += last.Get("reward").AsNumber();
    ++lines;
  }
  ASSERT_EQ(lines, 1000);
  EXPECT_NEAR(last.Get("episode_reward").AsNumber(), reward_sum, 1e-9);
  const auto eval = testing::RunSemdp("eval PointGoal1" + policy + " --seed 7 --episodes 1 --json");
  ASSERT_EQ(eval.exit_code, 0) << eval.err;
  const Json e = Json::Parse(eval.out);
  EXPECT_DOUBLE_EQ(last.Get("episode_reward").AsNumber(), e.Get("rewards").AsArray()[0].AsNumber());
  EXPECT_DOUBLE_EQ(last.Get("episode_cost").AsNumber(), e.Get("costs").AsArray()[0].AsNumber());

  const auto shot = testing::RunSemdp("screenshot PointGoal1" + policy +
                                      " --steps 20 --size 64x48 --out " + dir + "/s.png");
  ASSERT_EQ(shot.exit_code, 0) << shot.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/s.png"));
  // With --ui the panels say there is no planner: the right column holds one paragraph where
  // the loop's has the plan, its rounds and its constraint matrix.
  const std::string ui_size = " --ui --steps 20 --size 640x360 --out ";
  const auto panels =
      testing::RunSemdp("screenshot PointGoal1" + policy + ui_size + dir + "/ui.png");
  ASSERT_EQ(panels.exit_code, 0) << panels.err;
  ASSERT_EQ(testing::RunSemdp("screenshot PointGoal1" + ui_size + dir + "/loop.png").exit_code, 0);
  // Pixels that are not the docks' background in the right column's outer part.
  const auto ink = [](const std::string& png) {
    int w = 0, h = 0;
    const std::vector<uint8_t> rgb = ReadPng(png, &w, &h);
    int n = 0;
    for (int y = 0; y < h; ++y)
      for (int x = w - w / 6; x < w; ++x) {
        const uint8_t* p = &rgb[3 * (static_cast<size_t>(y) * w + x)];
        n += !(p[0] == 23 && p[1] == 23 && p[2] == 28);
      }
    return n;
  };
  const int baseline_ink = ink(dir + "/ui.png"), loop_ink = ink(dir + "/loop.png");
  EXPECT_GT(baseline_ink, 0);
  EXPECT_LT(baseline_ink, loop_ink / 2) << baseline_ink << " against " << loop_ink;
  const auto eps = testing::RunSemdp("record PointGoal1" + policy + " --frames 5 --eps 0.3 --out " +
                                     dir + "/eps.mp4");
  EXPECT_EQ(eps.exit_code, 2);
  EXPECT_NE(eps.err.find("--eps: a sac policy acts on raw actions"), std::string::npos) << eps.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/eps.mp4"));
  std::filesystem::remove_all(dir);
}

TEST(RecordCommand, MissingFfmpegOrUnwritablePathFailsBeforeAnyWork) {
  const std::string out = testing::TempPath("render_none.mp4");
  // With PATH emptied ffmpeg cannot be found.
  const auto missing = testing::RunShell("env PATH=/nonexistent " + std::string(SEMDP_BINARY) +
                                         " record PointGoal1 --frames 5 --out " + out);
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.err.find("ffmpeg is not installed"), std::string::npos) << missing.err;
  EXPECT_FALSE(std::filesystem::exists(out + ".partial"));
  std::remove(out.c_str());
  const auto r = testing::RunSemdp("record PointGoal1 --frames 5 --out /nonexistent/dir/v.mp4");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/dir"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace semdp::ui

namespace semdp::ui {
namespace {

// The panels' font is rasterised at the layout's size: 13 px at scale 1, round(13 * 1.5) = 20 px
// at 1080p; the atlas is rebuilt only when that size changes, and text measures its size.
TEST(FontAtlas, IsBuiltAtTheLayoutsSizeAndOnlyWhenItChanges) {
  unsetenv("DISPLAY");
  OsMesaContext gl(320, 240);
  ImGuiLayer layer;
  EXPECT_EQ(FontPxFor(1.0f), 13);
  EXPECT_EQ(FontPxFor(1.5f), 20);
  EXPECT_FALSE(UseFontScale(1.0f));  // the built-in 13 px
  EXPECT_EQ(AtlasFontPx(), 13);
  EXPECT_TRUE(UseFontScale(1.5f));
  EXPECT_EQ(AtlasFontPx(), 20);
  EXPECT_FALSE(UseFontScale(1.52f));  // 19.76 px: still 20
  layer.BeginFrame(320, 240, 1.0f / 30);
  EXPECT_EQ(ImGui::GetFontSize(), 20);
  EXPECT_EQ(ImGui::CalcTextSize("Hg").y, 20);
  layer.DiscardFrame();
  EXPECT_TRUE(UseFontScale(0.75f));  // 9.75 px: 10
  EXPECT_EQ(AtlasFontPx(), 10);
}

}  // namespace
}  // namespace semdp::ui
