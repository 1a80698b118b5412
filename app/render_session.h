// The headless rendering pipeline shared by `screenshot`, `record` and `bench render`: an
// environment run by the SE-MDP loop (or, for a baseline's checkpoint, by its actor on the raw
// actions), an OSMesa context, the scene renderer and (with --ui) the debugger's panels.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/cli.h"
#include "app/cli/plan_options.h"
#include "engine/core/json.h"
#include "engine/loop/episode_driver.h"
#include "engine/loop/semdp_runner.h"
#include "ui/headless/osmesa_context.h"
#include "ui/panels/docked_panels.h"
#include "ui/panels/font_atlas.h"
#include "ui/panels/imgui_layer.h"
#include "ui/render/scene_renderer.h"

namespace semdp::app {

struct RenderChoice {
  int width = 640, height = 360;
  std::string camera = "follow";
  bool ui = false;
  bool quality = false;
  ui::OverlaySet overlays = ui::OverlaySet::All();
  std::string policy = "scripted";
  std::optional<Json> policy_header;  // a checkpoint's, read once; none for scripted, random
  uint64_t seed = 0;

  // The policy's training method: its checkpoint header's, "semdp" for scripted and random. A
  // baseline (sac, sac-lagrangian) drives the env on raw actions, with no planner to draw.
  std::string method() const;
};

// --size --camera --ui --quality --overlays --policy --seed, with their help.
std::vector<cli::Option> RenderOptions(const std::string& default_size);
// For a baseline's checkpoint, planner and loop options are bad input (with --ui its panels say
// there is no planner).
RenderChoice ParseRenderOptions(const cli::Command& cmd);
// The loop's settings for `choice`: the planner and loop options, and a checkpoint's recorded
// follower unless --follower names one (UseCheckpointFollower).
LoopSettings ParseRenderLoop(const cli::Command& cmd, const RenderChoice& choice);

class RenderSession {
 public:
  RenderSession(const EnvSpec& spec, const RenderChoice& render, const LoopSettings& loop);
  void Reset(uint64_t seed);
  void Step();  // one env step of the loop (or the baseline); precondition: !done()
  bool done() const { return env_.done(); }
  // Renders the current state; rgb rows bottom-up.
  void RenderFrame(std::vector<uint8_t>* rgb);
  ui::OverlayData Overlay() const;
  // The sidecar line of this frame (LoopFrameRecord or RawActionFrameRecord).
  Json FrameRecord(int frame) const;
  const Env& env() const { return env_; }
  // The SE-MDP loop; null for a baseline's checkpoint.
  SemdpRunner* runner() { return driver_->loop(); }
  ui::SceneRenderer& renderer() { return renderer_; }
  const RenderChoice& choice() const { return choice_; }

 private:
  RenderChoice choice_;
  Env env_;
  std::unique_ptr<EpisodeDriver> driver_;  // the loop and its subgoal policy, or a baseline
  ui::OsMesaContext gl_;
  ui::SceneRenderer renderer_;
  std::unique_ptr<ui::ImGuiLayer> imgui_;
  ui::PanelState panels_;  // the docked layout at its defaults
  int imgui_frames_ = 0;
  uint64_t seed_ = 0;  // of the episode being drawn
};

}  // namespace semdp::app
