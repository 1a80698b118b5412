#include "app/render_session.h"

#include "engine/core/error.h"
#include "engine/learn/sac_policies.h"

namespace semdp::app {

std::vector<cli::Option> RenderOptions(const std::string& default_size) {
  std::string cameras;
  for (const std::string& c : ui::CameraNames()) cameras += (cameras.empty() ? "" : "|") + c;
  std::string overlays = "all|none|";
  for (const std::string& o : ui::OverlayNames()) overlays += o + ",";
  overlays.pop_back();
  return {{"policy", "NAME|PATH", "who picks subgoals: scripted | random | a train checkpoint",
           "scripted"},
          {"seed", "S", "reset seed", "0"},
          {"size", "WxH", "image size in pixels, each side 16..8192", default_size},
          {"camera", "NAME", cameras, "follow"},
          {"ui", "", "draw the debugger's panels (the viewer's ImGui code)", ""},
          {"quality", "", "shadows, reflections and 4x MSAA (about 5x slower)", ""},
          {"overlays", "LIST", "comma-separated overlays, all or none: " + overlays, "all"}};
}

RenderChoice ParseRenderOptions(const cli::Command& cmd) {
  RenderChoice c;
  cli::ParseSize(cmd.Get("size"), "--size", &c.width, &c.height);
  c.camera = cmd.Get("camera");
  bool known = false;
  for (const std::string& n : ui::CameraNames()) known = known || n == c.camera;
  if (!known) ThrowBadInput("--camera: unknown camera '" + c.camera + "'");
  c.ui = cmd.Has("ui");
  c.quality = cmd.Has("quality");
  c.overlays = ui::OverlaySet::Parse(cmd.Get("overlays"));
  c.policy = cmd.Get("policy");
  NoteOtherPhysics(c.policy);
  c.seed = static_cast<uint64_t>(cmd.GetInt64("seed", 0));
  return c;
}

namespace {

ui::RenderConfig ConfigFrom(const RenderChoice& c) {
  ui::RenderConfig r;
  r.width = c.width;
  r.height = c.height;
  r.quality = c.quality;
  r.camera = c.camera;
  return r;
}

}  // namespace

RenderSession::RenderSession(const EnvSpec& spec, const RenderChoice& render,
                             const PlannerChoice& planner)
    : choice_(render),
      env_(spec),
      policy_(learn::MakeAnySubgoalPolicy(render.policy, render.seed, spec.Name())),
      runner_(&env_, policy_.get(), LoopSettingsFrom(planner)),
      gl_(render.width, render.height),
      renderer_(env_.model(), ConfigFrom(render)) {
  renderer_.SetCamera(render.camera, env_.robot_body());
  if (render.ui) imgui_ = std::make_unique<ui::ImGuiLayer>();
  Reset(render.seed);
}

void RenderSession::Reset(uint64_t seed) {
  runner_.Reset(seed);
  history_.Clear();
}

void RenderSession::Step() {
  runner_.Step();
  history_.Append(runner_);
}

void RenderSession::RenderFrame(std::vector<uint8_t>* rgb) {
  const ui::OverlayData data = Overlay();
  renderer_.Render(env_.data(), data, choice_.overlays);
  if (imgui_) {
    ui::OverlaySet shown = choice_.overlays;
    ui::PanelLayout layout;
    layout.width_px = std::min(330.0f, 0.45f * static_cast<float>(choice_.width));
    for (int pass = imgui_frames_ == 0 ? 0 : 1; pass < 2; ++pass) {
      imgui_->BeginFrame(choice_.width, choice_.height, 1.0f / 30.0f);
      ui::DrawDebugPanels(runner_, data, history_, &shown, layout,
                          static_cast<float>(choice_.width), static_cast<float>(choice_.height));
      if (pass == 0)
        imgui_->DiscardFrame();
      else
        imgui_->EndFrame();
    }
    ++imgui_frames_;
  }
  renderer_.ReadPixels(rgb);
}

}  // namespace semdp::app
