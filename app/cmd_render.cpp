// Headless rendering commands: `screenshot`, `record` and `bench render` (OSMesa, no display).
#include <cmath>
#include <cstdio>
#include <sstream>

#include "app/bench.h"
#include "app/cli/cli.h"
#include "app/cli/plan_options.h"
#include "app/commands.h"
#include "app/render_session.h"
#include "engine/core/clock.h"
#include "engine/core/error.h"
#include "engine/core/files.h"
#include "engine/core/json.h"
#include "engine/learn/learned_follower.h"
#include "engine/loop/frame_record.h"
#include "ui/io/image_io.h"

namespace semdp::app {
namespace {

std::vector<cli::Option> Merge(std::vector<cli::Option> a, const std::vector<cli::Option>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

int RunScreenshot(const Args& args) {
  cli::Command cmd("screenshot",
                   "Run ENV with the SE-MDP loop to step N and write one PNG, rendered headless\n"
                   "(OSMesa): the scene, the overlays and, with --ui, the debugger's panels.",
                   {"ENV"},
                   Merge(Merge({{"out", "FILE.png", "where to write the image (required)", ""},
                                {"steps", "N", "env steps before the frame (0..1000000)", "0"}},
                               RenderOptions("1280x720")),
                         Merge(PlannerOptions(), LoopOptions())));
  if (!cmd.Parse(args)) return 0;
  const EnvSpec spec = ParseEnvName(cmd.Positional(0));
  if (!cmd.Has("out")) ThrowBadInput("--out FILE.png is required");
  const std::string out = cmd.Get("out");
  ui::CheckWritable(out);
  const int steps = cmd.GetInt("steps", 0, 1000000);
  const RenderChoice choice = ParseRenderOptions(cmd);
  LoopSettings planner = ParseRenderLoop(cmd, choice);
  RenderSession session(spec, choice, planner);
  for (int i = 0; i < steps; ++i) {
    if (session.done()) ThrowBadInput("the episode ended at step " + std::to_string(i));
    session.Step();
  }
  SemdpRunner* loop = session.runner();  // null for a baseline: no plan to show
  if (loop != nullptr && !loop->has_plan()) loop->PlanNow();  // show the first plan
  std::vector<uint8_t> rgb;
  session.RenderFrame(&rgb);
  ui::WritePngAtomic(out, rgb, choice.width, choice.height);
  std::printf("wrote %s (%dx%d, %s step %d, overlays %s%s)\n", out.c_str(), choice.width,
              choice.height, spec.Name().c_str(), steps, choice.overlays.ToString().c_str(),
              choice.ui ? ", panels" : "");
  return 0;
}

int RunRecord(const Args& args) {
  cli::Command cmd(
      "record",
      "Record ENV run by the SE-MDP loop as an H.264 video through ffmpeg, headless (OSMesa),\n"
      "one frame per env step, and FILE.jsonl beside it: one JSON line per frame (step, time,\n"
      "reward, cost, lambda, rounds, min clearance, plan ms, subgoal, robot pose and up axis,\n"
      "goal, box, tracking target, action, flipped).",
      {"ENV"},
      Merge(Merge({{"out", "FILE.mp4", "where to write the video (required)", ""},
                   {"episodes", "N", "whole episodes to record (seeds S, S+1, ...; 1..1000)", "1"},
                   {"frames", "F", "record F frames instead of whole episodes (1..1000000)", ""},
                   {"fps", "R", "frames per second of the video (1..240)", "30"}},
                  RenderOptions("640x360")),
            Merge(PlannerOptions(), LoopOptions())));
  if (!cmd.Parse(args)) return 0;
  // Ctrl-C or SIGTERM: stop at the next frame; the unfinished video is removed (exit 130).
  // Installed first, so that a signal during the set-up is not lost (a background job of a
  // non-interactive shell starts with SIGINT ignored).
  InstallStopHandlers("\nrecord: stopping; the unfinished video is removed\n");
  const EnvSpec spec = ParseEnvName(cmd.Positional(0));
  if (!cmd.Has("out")) ThrowBadInput("--out FILE.mp4 is required");
  const std::string out = cmd.Get("out");
  const std::string sidecar = SidecarPath(out);
  const int episodes = cmd.GetInt("episodes", 1, 1000);
  const int frames_wanted = cmd.Has("frames") ? cmd.GetInt("frames", 1, 1000000) : -1;
  const int fps = cmd.GetInt("fps", 1, 240);
  const RenderChoice choice = ParseRenderOptions(cmd);
  // Everything that can fail cheaply fails before any work: ffmpeg, paths, sizes, robots.
  LoopSettings planner = ParseRenderLoop(cmd, choice);
  learn::ResolveFollowerPath(spec.robot, planner.follower_path, AssetPath("policies"));
  if (ui::FindOnPath("ffmpeg").empty())
    ThrowRuntime("ffmpeg is not installed (apt-get install ffmpeg)");
  ui::CheckWritable(out);
  ui::CheckWritable(sidecar);
  if (choice.width % 2 || choice.height % 2)
    ThrowBadInput("--size: width and height must be even for H.264");
  RenderSession session(spec, choice, planner);
  ThrowIfStopRequested();
  ui::VideoWriter video(out, choice.width, choice.height, fps);
  const int total = frames_wanted > 0 ? frames_wanted : episodes * kEpisodeSteps;
  std::ostringstream lines;
  std::vector<uint8_t> rgb;
  const double t0 = NowSeconds();
  int frame = 0, episode = 0;
  while (frame < total) {
    ThrowIfStopRequested();
    if (session.done()) {
      if (frames_wanted < 0 && ++episode >= episodes) break;
      session.Reset(choice.seed + static_cast<uint64_t>(episode));
    }
    session.Step();
    session.RenderFrame(&rgb);
    video.AddFrame(rgb);
    lines << session.FrameRecord(frame).Dump() << "\n";
    ++frame;
    if (frame % 25 == 0 || frame == total) {
      const double rate = frame / (NowSeconds() - t0);
      std::fprintf(stderr, "\rrecord: frame %d/%d, %.1f frames/s, ETA %.0f s   ", frame, total,
                   rate, (total - frame) / rate);
    }
  }
  std::fprintf(stderr, "\n");
  video.Finish();
  WriteFileAtomic(sidecar, lines.str());
  const double secs = NowSeconds() - t0;
  std::printf("wrote %s (%d frames, %dx%d, %d fps, %.1f s, %.1f frames/s) and %s\n", out.c_str(),
              frame, choice.width, choice.height, fps, secs, frame / secs, sidecar.c_str());
  return 0;
}

int BenchRender(const Args& args) {
  cli::Command cmd("bench render",
                   "Headless frames per second on PointPush1 with every overlay (and --ui\n"
                   "panels if asked): the scene alone as the baseline, then overlays, then the\n"
                   "whole recording frame (env step + plan + render + read-back).",
                   {},
                   {{"size", "WxH", "frame size, each side 16..8192", "640x360"},
                    {"frames", "F", "frames per measurement (10..100000)", "200"},
                    {"ui", "", "include the panels", ""},
                    {"json", "", "print {fps, size} and the parts as JSON", ""}});
  if (!cmd.Parse(args)) return 0;
  RenderChoice choice;
  cli::ParseSize(cmd.Get("size"), "--size", &choice.width, &choice.height);
  choice.ui = cmd.Has("ui");
  const int frames = cmd.GetInt("frames", 10, 100000);
  LoopSettings planner;
  RenderSession session(ParseEnvName("PointPush1"), choice, planner);
  std::vector<uint8_t> rgb;
  for (int i = 0; i < 20; ++i) session.Step();  // a plan and a path to draw

  auto measure = [&](const ui::OverlaySet& overlays, bool step) {
    std::vector<double> per_frame;
    for (int i = 0; i < frames; ++i) {
      const double t = NowSeconds();
      if (step) {
        if (session.done()) session.Reset(1);
        session.Step();
      }
      const ui::OverlayData d = session.Overlay();
      session.renderer().Render(session.env().data(), d, overlays);
      session.renderer().ReadPixels(&rgb);
      per_frame.push_back(NowSeconds() - t);
    }
    return 1.0 / Median(per_frame);
  };
  const double fps_scene = measure(ui::OverlaySet::None(), false);
  const double fps_overlays = measure(ui::OverlaySet::All(), false);
  // The recording frame, panels included when asked.
  std::vector<double> per_frame;
  for (int i = 0; i < frames; ++i) {
    const double t = NowSeconds();
    if (session.done()) session.Reset(1);
    session.Step();
    session.RenderFrame(&rgb);
    per_frame.push_back(NowSeconds() - t);
  }
  const double fps_full = 1.0 / Median(per_frame);
  const std::string size = std::to_string(choice.width) + "x" + std::to_string(choice.height);
  if (cmd.Has("json")) {
    Json j = Json::Object();
    j.Set("fps", fps_full)
        .Set("size", size)
        .Set("fps_scene_only", fps_scene)
        .Set("fps_scene_and_overlays", fps_overlays)
        .Set("ui", choice.ui);
    std::printf("%s\n", j.Dump().c_str());
  } else {
    std::printf(
        "bench render %s (llvmpipe via OSMesa, no shadows/reflections/MSAA), median of %d "
        "frames\n",
        size.c_str(), frames);
    std::printf("  scene only (baseline)          %7.1f frames/s\n", fps_scene);
    std::printf("  scene + all overlays           %7.1f frames/s  (%.2fx baseline)\n", fps_overlays,
                fps_overlays / fps_scene);
    std::printf("  recording frame%s %7.1f frames/s  (%.2fx baseline)\n",
                choice.ui ? " + panels        " : " (step+render)  ", fps_full,
                fps_full / fps_scene);
  }
  return 0;
}

}  // namespace semdp::app
