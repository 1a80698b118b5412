#include "ui/render/scene_renderer.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "engine/core/error.h"
#include "engine/core/files.h"
#include "ui/render/gl_headers.h"
#include "ui/render/heatmap_pass.h"
#include "ui/render/overlay_geoms.h"

namespace semdp::ui {

std::vector<std::string> CameraNames() {
  return {"follow", "fixednear", "fixedfar", "top"};
}

void CheckCameraName(const std::string& name, const std::string& what) {
  std::string valid;
  for (const std::string& n : CameraNames()) {
    if (n == name) return;
    valid += (valid.empty() ? "" : ", ") + n;
  }
  ThrowBadInput(what + "unknown camera '" + name + "' (valid: " + valid + ")");
}

RenderConfig OffscreenRenderConfig(int width, int height, const std::string& camera, bool quality) {
  RenderConfig c;  // the camera is checked where it is used: SetCamera
  c.width = width;
  c.height = height;
  c.camera = camera;
  c.quality = quality;
  c.offscreen = true;
  return c;
}

SceneRenderer::SceneRenderer(const mjModel* model, const RenderConfig& config)
    : model_(model), config_(config), view_{0, 0, config.width, config.height} {
  if (config.width < 16 || config.height < 16 || config.width > 8192 || config.height > 8192)
    ThrowBadInput("image size must be within 16..8192 pixels per side");
  mjv_defaultScene(&scn_);
  mjv_defaultCamera(&cam_);
  mjv_defaultOption(&opt_);
  mjr_defaultContext(&con_);
  mjv_makeScene(model, &scn_, model->ngeom + config.max_overlay_geoms);
  // The offscreen buffer's size and sampling come from the model: render from a shallow copy
  // with the sizes this renderer needs (mjr_makeContext only reads it).
  mjModel sized = *model;
  sized.vis.global.offwidth = std::max(config.width, model->vis.global.offwidth);
  sized.vis.global.offheight = std::max(config.height, model->vis.global.offheight);
  sized.vis.quality.offsamples = config.quality ? 4 : 0;
  // HUD text that stays readable without covering small frames.
  const int font_scale = config.height >= 1400  ? mjFONTSCALE_200
                         : config.height >= 700 ? mjFONTSCALE_150
                                                : mjFONTSCALE_100;
  mjr_makeContext(&sized, &con_, font_scale);
  scn_.flags[mjRND_SHADOW] = config.quality;
  scn_.flags[mjRND_REFLECTION] = config.quality;
  scn_.flags[mjRND_SKYBOX] = 1;
  heatmap_ = std::make_unique<HeatmapPass>(ProjectRoot() + "/shaders");
  half_extent_m_ = 0;
  for (int g = 0; g < model->ngeom; ++g)
    if (model->geom_type[g] == mjGEOM_PLANE)
      half_extent_m_ = std::max<double>(half_extent_m_, model->geom_size[3 * g]);
  if (half_extent_m_ <= 0) half_extent_m_ = 3.5;
}

SceneRenderer::~SceneRenderer() {
  heatmap_.reset();
  mjr_freeContext(&con_);
  mjv_freeScene(&scn_);
}

void SceneRenderer::SetCamera(const std::string& name, int robot_body) {
  follow_body_ = -1;
  if (name == "follow") {
    // A free camera re-aimed at the robot every frame (MuJoCo's tracking camera lags behind).
    cam_.type = mjCAMERA_FREE;
    follow_body_ = robot_body;
    cam_.distance = 5.0;
    cam_.elevation = -60;
    cam_.azimuth = 90;
  } else {
    CheckCameraName(name, "");
    const int id = mj_name2id(model_, mjOBJ_CAMERA, name.c_str());
    if (id < 0) ThrowBadInput("the arena has no camera '" + name + "'");
    cam_.type = mjCAMERA_FIXED;
    cam_.fixedcamid = id;
  }
  config_.camera = name;
}

void SceneRenderer::SetView(const mjrRect& v) {
  const int left = std::clamp(v.left, 0, config_.width - 1);
  const int bottom = std::clamp(v.bottom, 0, config_.height - 1);
  view_ = {left, bottom, std::clamp(v.width, 1, config_.width - left),
           std::clamp(v.height, 1, config_.height - bottom)};
}

void SceneRenderer::Render(const mjData* data, const OverlayData& d, const OverlaySet& on) {
  if (follow_body_ >= 0)
    for (int i = 0; i < 3; ++i) cam_.lookat[i] = data->xpos[3 * follow_body_ + i];
  // mjv_updateScene reads the data only; its signature is not const.
  mjv_updateScene(model_, const_cast<mjData*>(data), &opt_, nullptr, &cam_, mjCAT_ALL, &scn_);
  dropped_ = AddOverlayGeoms(d, on, &scn_);
  const mjrRect vp = viewport();
  mjr_setBuffer(config_.offscreen ? mjFB_OFFSCREEN : mjFB_WINDOW, &con_);
  if (vp.width != config_.width || vp.height != config_.height) {
    // Panels cover the rest of the frame; clear it so nothing stale shows between them.
    glViewport(0, 0, config_.width, config_.height);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.09f, 0.09f, 0.11f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
  mjr_render(vp, &scn_, &con_);
  last_camera_ = CameraMatricesOf(scn_, static_cast<double>(vp.width) / vp.height);
  // MuJoCo leaves texture unit 1 active; ImGui's OpenGL2 backend and our pass expect unit 0.
  glActiveTexture(GL_TEXTURE0);
  glViewport(vp.left, vp.bottom, vp.width, vp.height);
  if (on.on(Overlay::kHeatmap) && d.has_plan) {
    std::vector<Vec2> pts;
    for (const ObstacleMark& o : d.obstacles) pts.push_back(o.world);
    heatmap_->Draw(last_camera_, pts, d.eps_m, half_extent_m_);
  }
  if (on.on(Overlay::kHud)) DrawHud(d);
  glActiveTexture(GL_TEXTURE0);
}

void SceneRenderer::DrawHud(const OverlayData& d) {
  if (hud_lines_ == HudLines::kShort) {
    char text[256];
    std::snprintf(text, sizeof(text), "%d\n%.3f\n%.0f", d.step, d.episode_reward, d.episode_cost);
    std::string labels = "step\nreward\ncost", values = text;
    if (d.planning) {
      std::snprintf(text, sizeof(text), "\n%.0f ms, showing the last plan", d.planning_ms);
      labels += "\nplanning";
      values += text;
    }
    if (d.episode_end != EpisodeEnd::kNotEnded)
      labels += "\nended", values += "\n" + EpisodeEndText(d.episode_end);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport(), labels.c_str(), values.c_str(), &con_);
    return;
  }
  char values[512];
  std::snprintf(values, sizeof(values), "%s\n%s / %s\n%s\n%d\n%.3f\n%.0f", d.env_name.c_str(),
                d.policy_name.c_str(), d.solver_name.c_str(), d.follower_name.c_str(), d.step,
                d.episode_reward, d.episode_cost);
  std::string labels = "env\npolicy / solver\nfollower\nstep\nreward\ncost";
  std::string text = values;
  // The plan's lines only where there is a loop (a baseline or a bare env has no plan).
  if (d.has_loop) {
    std::snprintf(values, sizeof(values), "\n%s\n%d\n%.2f ms\n%s",
                  d.has_plan ? std::to_string(static_cast<long long>(d.plan_lambda)).c_str() : "-",
                  d.plan_rounds, d.plan_ms,
                  d.has_plan ? (std::to_string(d.min_clearance_m).substr(0, 5) + " m" +
                                (d.plan_feasible ? "" : " (!)"))
                                   .c_str()
                             : "-");
    labels += "\nlambda\nrounds\nsolve\nmin clearance";
    text += values;
  }
  // While a newer plan is being made the numbers are the last finished plan's: say so.
  if (d.planning) {
    char line[64];
    std::snprintf(line, sizeof(line), "\n%.0f ms, showing the last plan", d.planning_ms);
    labels += "\nplanning";
    text += line;
  }
  if (d.episode_end != EpisodeEnd::kNotEnded)
    labels += "\nended", text += "\n" + EpisodeEndText(d.episode_end);
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport(), labels.c_str(), text.c_str(), &con_);
}

void SceneRenderer::ReadPixels(std::vector<uint8_t>* rgb) {
  rgb->resize(3 * static_cast<size_t>(config_.width) * config_.height);
  mjr_readPixels(rgb->data(), nullptr, frame_rect(), &con_);
}

}  // namespace semdp::ui
