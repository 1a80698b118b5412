// The interactive viewer and planning debugger in a window: a ViewerSession (the loop, GL-free)
// drawn by the same SceneRenderer and docked panels as the headless commands. main.cpp wires
// input -> Update -> Render (scene, in the view rectangle) -> BuildGui (the docked columns).
#pragma once
#include <mujoco/mujoco.h>

#include <cstdio>
#include <memory>
#include <string>

#include "ui/panels/docked_panels.h"
#include "ui/render/scene_renderer.h"
#include "ui/session/persisted_settings.h"
#include "ui/session/viewer_session.h"

namespace semdp::ui {

struct ViewerConfig {
  SessionConfig session;  // env, seed, policy, loop settings
  std::string log_path;   // one JSON line per frame when set
  bool quality = false;   // shadows, reflections, MSAA: about 5x slower under llvmpipe
};

class ViewerApp {
 public:
  ViewerApp(const ViewerConfig& config, const PersistedSettings& settings, int width, int height);
  ~ViewerApp();

  // ---- input (window pixels, y from the top) ----
  void MouseButton(bool left, bool down, double x, double y, bool shift);
  void MouseMove(double x, double y);
  void Scroll(double dy);
  void Key(ViewerKey key);
  void Set(const std::string& name, const std::string& value);  // throws on bad values
  void Resize(int width, int height);

  // ---- frame ----
  void Update(bool advance = true) { session_.Update(advance); }
  void Render();    // the scene into the view rectangle of the window's framebuffer
  void BuildGui();  // the docked panels (inside an ImGui frame); acts on their requests
  // Puts the --log file in place (until then it is LOG.partial, removed if the run fails).
  void FinishLog();
  void LogFrame(int frame);

  bool planning() const { return session_.planning(); }
  void set_frame_ms(double ms) { frame_ms_ = ms; }
  PersistedSettings settings() const;
  const ViewerSession& session() const { return session_; }
  // The rectangle the scene is drawn in this frame (window pixels, y from the top).
  PixelRect view() const { return layout_.view; }
  const DockLayout& view_layout() const { return layout_; }  // this frame's, set by Render

 private:
  bool FloorPoint(double x, double y, Vec2* world);
  void SwitchEnv(const std::string& name);  // another environment or robot, same window
  void ApplyRequests(const PanelRequests& r);
  void LayOut();  // the dock layout for this window size, and the scene's viewport

  ViewerSession session_;
  PersistedSettings persisted_;
  std::string log_path_;
  int width_, height_;
  std::unique_ptr<SceneRenderer> renderer_;
  OverlaySet overlays_;
  PanelState panels_;
  DockLayout layout_;
  bool rotating_ = false, panning_ = false;
  double last_x_ = 0, last_y_ = 0;
  FILE* log_ = nullptr;                            // writes log_path_ + ".partial" until FinishLog
  int hover_waypoint_ = -1, hover_obstacle_ = -1;  // from the last frame's panels
  OverlayData frame_data_;                         // built once per frame by Render
  double frame_ms_ = 0;                            // the last frame's wall time
};

}  // namespace semdp::ui
