// Draws one frame of the arena: the MuJoCo scene, the overlay geoms, the clearance heat map and
// the heads-up text, into MuJoCo's offscreen buffer (headless) or the window. Shared by the
// headless commands and the viewer.
//
// Sections: config | SceneRenderer (setup, camera, frame, read-back).
#pragma once
#include <mujoco/mujoco.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ui/render/camera_math.h"
#include "ui/render/overlay_data.h"
#include "ui/render/overlay_set.h"

namespace semdp::ui {

class HeatmapPass;

// What the heads-up text says: everything, or (beside panels that show the rest) the step, the
// episode's reward and cost, and whether a plan is being made.
enum class HudLines { kAll, kShort };

struct RenderConfig {
  int width = 640, height = 360;
  // Shadows, reflections and multisampling cost 5x under llvmpipe; record mode turns them off.
  bool quality = false;
  bool offscreen = true;          // false: render to the window's framebuffer
  std::string camera = "follow";  // follow | fixednear | fixedfar | top
  int max_overlay_geoms = 12000;
};

// Camera names `--camera` takes.
std::vector<std::string> CameraNames();
// Throws a bad-input Error that starts with `what` (e.g. "--camera: ") and lists the valid names.
void CheckCameraName(const std::string& name, const std::string& what);
// Settings of one offscreen frame (record, screenshot, the Python renderer).
RenderConfig OffscreenRenderConfig(int width, int height, const std::string& camera, bool quality);

class SceneRenderer {
 public:
  // Precondition: a GL context is current. Throws semdp::Error for an unknown camera name or a
  // failed shader build.
  SceneRenderer(const mjModel* model, const RenderConfig& config);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  void SetCamera(const std::string& name, int robot_body);
  // Window mode: the framebuffer size changed (the offscreen buffer keeps its size). The
  // view goes back to the whole frame.
  void SetWindowSize(int width, int height) {
    config_.width = width;
    config_.height = height;
    view_ = {0, 0, width, height};
  }
  // The part of the frame the scene is drawn in (docked panels take the rest), in GL pixels
  // (from the bottom left); clipped to the frame, at least 1x1.
  void SetView(const mjrRect& view);
  void SetHudLines(HudLines lines) { hud_lines_ = lines; }
  mjrContext* context() { return &con_; }
  mjvCamera& camera() { return cam_; }
  mjvOption& options() { return opt_; }
  const RenderConfig& config() const { return config_; }

  // Builds the scene from `data` (the env's) and the overlays, and renders it.
  void Render(const mjData* data, const OverlayData& overlay, const OverlaySet& on);
  // After Render: the frame as RGB rows, bottom row first (as GL gives it).
  void ReadPixels(std::vector<uint8_t>* rgb);

  const mjvScene& scene() const { return scn_; }
  const CameraMatrices& last_camera() const { return last_camera_; }
  int overlay_geoms_dropped() const { return dropped_; }
  mjrRect viewport() const { return view_; }  // the scene's rectangle
  mjrRect frame_rect() const { return {0, 0, config_.width, config_.height}; }

 private:
  void DrawHud(const OverlayData& d);

  const mjModel* model_;
  RenderConfig config_;
  mjrRect view_;
  HudLines hud_lines_ = HudLines::kAll;
  mjvScene scn_;
  mjvCamera cam_;
  mjvOption opt_;
  mjrContext con_;
  std::unique_ptr<HeatmapPass> heatmap_;
  CameraMatrices last_camera_;
  int dropped_ = 0;
  int follow_body_ = -1;  // >= 0: the free camera looks at this body
  double half_extent_m_ = 3.5;
};

}  // namespace semdp::ui
