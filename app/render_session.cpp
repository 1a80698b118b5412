#include "app/render_session.h"

#include <cstdio>
#include <filesystem>

#include "engine/core/error.h"
#include "engine/learn/checkpoint.h"
#include "engine/learn/make_episode_driver.h"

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
  ui::CheckCameraName(c.camera, "--camera: ");
  c.ui = cmd.Has("ui");
  c.quality = cmd.Has("quality");
  c.overlays = ui::OverlaySet::Parse(cmd.Get("overlays"));
  c.policy = cmd.Get("policy");
  if (std::filesystem::is_regular_file(c.policy)) {
    c.policy_header = learn::ReadCheckpointHeader(c.policy);
    learn::RequireTrainedPolicy(c.policy, *c.policy_header);
    NoteOtherPhysics(c.policy, *c.policy_header);
  }
  if (learn::IsBaselineMethod(c.method())) RefusePlannerOptions(cmd, "a " + c.method() + " policy");
  c.seed = static_cast<uint64_t>(cmd.GetInt64("seed", 0));
  return c;
}

LoopSettings ParseRenderLoop(const cli::Command& cmd, const RenderChoice& choice) {
  LoopSettings loop = ParsePlannerOptions(cmd);
  ParseLoopOptions(cmd, &loop);
  if (choice.policy_header) UseCheckpointFollower(choice.policy, *choice.policy_header, &loop);
  return loop;
}

std::string RenderChoice::method() const {
  return learn::PolicyMethodOf(policy_header ? &*policy_header : nullptr);
}

RenderSession::RenderSession(const EnvSpec& spec, const RenderChoice& render,
                             const LoopSettings& loop)
    : choice_(render),
      env_(spec),
      gl_(render.width, render.height),
      renderer_(env_.model(), ui::OffscreenRenderConfig(render.width, render.height, render.camera,
                                                        render.quality)) {
  driver_ = learn::MakeEpisodeDriver(&env_, render.policy,
                                     render.policy_header ? &*render.policy_header : nullptr,
                                     render.seed, loop);
  renderer_.SetCamera(render.camera, env_.robot_body());
  if (render.ui) imgui_ = std::make_unique<ui::ImGuiLayer>();
  std::snprintf(panels_.env_field.data(), panels_.env_field.size(), "%s", spec.Name().c_str());
  Reset(render.seed);
}

void RenderSession::Reset(uint64_t seed) {
  seed_ = seed;
  driver_->Reset(seed);
}

void RenderSession::Step() {
  driver_->Step();
}

ui::OverlayData RenderSession::Overlay() const {
  return ui::OverlayDataFrom(*driver_);
}

Json RenderSession::FrameRecord(int frame) const {
  return driver_->FrameRecord(frame);
}

void RenderSession::RenderFrame(std::vector<uint8_t>* rgb) {
  ui::OverlayData data = Overlay();
  ui::DockLayout layout;
  if (imgui_) {
    // The viewer's docked layout: the scene in the view rectangle, the panels around it.
    layout = ui::ComputeDockLayout(choice_.width, choice_.height, panels_.dock);
    const ui::GlPixelRect v = ui::ToGlPixels(layout.view, choice_.height);
    renderer_.SetView({v.left, v.bottom, v.width, v.height});
    renderer_.SetHudLines(ui::HudLines::kShort);
  }
  renderer_.Render(env_.data(), data, choice_.overlays);
  if (imgui_) {
    ui::OverlaySet shown = choice_.overlays;
    ui::PanelData panel_data = ui::PanelDataFrom(*driver_, data);
    panel_data.seed = seed_;
    ui::UseFontScale(layout.font_scale);
    // ImGui lays new windows out over their first frame: the first image is drawn twice.
    for (int pass = imgui_frames_ == 0 ? 0 : 1; pass < 2; ++pass) {
      imgui_->BeginFrame(choice_.width, choice_.height, 1.0f / 30.0f);
      ui::PanelRequests ignored;  // headless frames are pictures: nothing to click
      ui::DrawDockedPanels(panel_data, layout, &shown, &panels_, &ignored);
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
