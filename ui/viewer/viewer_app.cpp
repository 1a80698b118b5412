#include "ui/viewer/viewer_app.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/core/error.h"
#include "engine/core/files.h"
#include "engine/core/json.h"

namespace semdp::ui {

namespace {

// The session as the persisted settings left it (eps', solver, policy, at an end) unless given.
SessionConfig WithSettings(SessionConfig c, const PersistedSettings& s) {
  c.loop.eps_m = s.eps_m;
  c.loop.solver = ParseSolverName(s.solver);
  c.loop.planner.time_limit_s = kViewerPlanTimeLimitS;
  c.policy = s.policy;
  c.at_end = ParseAtEpisodeEnd(s.at_end);
  return c;
}

}  // namespace

ViewerApp::ViewerApp(const ViewerConfig& config, const PersistedSettings& settings, int width,
                     int height)
    : session_(WithSettings(config.session, settings)),
      persisted_(settings),
      width_(std::max(width, 1)),
      height_(std::max(height, 1)) {
  overlays_ = OverlaySet::Parse(settings.overlays);
  panels_.dock.left_shown = settings.left_column;
  panels_.dock.right_shown = settings.right_column;
  panels_.dock.left_w_px = settings.left_width_px;
  panels_.dock.right_w_px = settings.right_width_px;
  panels_.dock.bottom_h_px = settings.bottom_height_px;
  std::snprintf(panels_.env_field.data(), panels_.env_field.size(), "%s",
                session_.env().name().c_str());
  std::snprintf(panels_.follower_field.data(), panels_.follower_field.size(), "%s",
                config.session.loop.follower_path.c_str());
  RenderConfig rc;
  rc.width = width_;
  rc.height = height_;
  rc.offscreen = false;
  rc.quality = config.quality;
  renderer_ = std::make_unique<SceneRenderer>(session_.env().model(), rc);
  renderer_->SetCamera(settings.camera, session_.env().robot_body());
  LayOut();
  if (!config.log_path.empty()) {
    // Written beside, renamed into place by FinishLog: a stopped run leaves no partial log.
    CheckOutputPath(config.log_path);
    log_path_ = config.log_path;
    log_ = std::fopen((log_path_ + ".partial").c_str(), "w");
    if (log_ == nullptr) ThrowBadInput("cannot write the log " + config.log_path);
  }
}

ViewerApp::~ViewerApp() {
  if (log_ != nullptr) {
    std::fclose(log_);
    std::remove((log_path_ + ".partial").c_str());
  }
}

void ViewerApp::FinishLog() {
  if (log_ == nullptr) return;
  const bool ok = std::fflush(log_) == 0 && std::ferror(log_) == 0;
  std::fclose(log_);
  log_ = nullptr;
  const std::string partial = log_path_ + ".partial";
  if (!ok || std::rename(partial.c_str(), log_path_.c_str()) != 0) {
    std::remove(partial.c_str());
    ThrowRuntime("cannot write the log " + log_path_);
  }
}

PersistedSettings ViewerApp::settings() const {
  PersistedSettings s = persisted_;
  s.overlays = overlays_.ToString();
  s.camera = renderer_->config().camera;
  s.policy = session_.policy_name();
  s.eps_m = session_.loop().eps_m;
  s.solver = SolverName(session_.loop().solver);
  s.at_end = AtEpisodeEndName(session_.at_end());
  s.window_w = width_;
  s.window_h = height_;
  s.left_column = panels_.dock.left_shown;
  s.right_column = panels_.dock.right_shown;
  s.left_width_px = panels_.dock.left_w_px;
  s.right_width_px = panels_.dock.right_w_px;
  s.bottom_height_px = panels_.dock.bottom_h_px;
  return s;
}

void ViewerApp::LayOut() {
  layout_ = ComputeDockLayout(width_, height_, panels_.dock);
  const GlPixelRect v = ToGlPixels(layout_.view, height_);
  renderer_->SetView({v.left, v.bottom, v.width, v.height});
  // The right column says the rest.
  renderer_->SetHudLines(layout_.right_shown ? HudLines::kShort : HudLines::kAll);
}

// ---- input ----

bool ViewerApp::FloorPoint(double x, double y, Vec2* world) {
  // Only the view shows the floor; before the first frame the scene has no camera yet
  // (mjv_select would stop MuJoCo on a zero frustum).
  const PixelRect& v = layout_.view;
  if (!v.Contains(x, y) || v.w < 1 || v.h < 1) return false;
  if (!(renderer_->scene().camera[0].frustum_near > 0)) return false;
  mjtNum sel[3];
  int geom = -1, skin = -1;
  const Env& env = session_.env();
  // mjv_select takes the point relative to the view, y from its bottom.
  const int body =
      mjv_select(env.model(), env.data(), &renderer_->options(), v.w / v.h, (x - v.x) / v.w,
                 1.0 - (y - v.y) / v.h, &renderer_->scene(), sel, &geom, &skin);
  if (body < 0 || geom < 0 || env.is_robot_geom(geom) || sel[2] > 0.05) return false;
  *world = Vec2(sel[0], sel[1]);
  return true;
}

void ViewerApp::MouseButton(bool left, bool down, double x, double y, bool shift) {
  last_x_ = x;
  last_y_ = y;
  const bool in_view = layout_.view.Contains(x, y);
  if (!left || shift) {
    // Camera moves start in the view only; a release anywhere ends them.
    const bool start = down && in_view;
    rotating_ = start && !left && !shift;
    panning_ = start && shift;
    return;
  }
  Vec2 w;
  if (down && FloorPoint(x, y, &w))
    session_.BeginDrag(w);
  else if (!down)
    session_.EndDrag();
}

void ViewerApp::MouseMove(double x, double y) {
  const double view_h = std::max(1.0f, layout_.view.h);
  const double dx = (x - last_x_) / view_h, dy = (y - last_y_) / view_h;
  last_x_ = x;
  last_y_ = y;
  const Env& env = session_.env();
  if (session_.drag().active) {
    Vec2 w;
    if (FloorPoint(x, y, &w)) session_.DragTo(w);
  } else if (rotating_) {
    mjv_moveCamera(env.model(), mjMOUSE_ROTATE_V, dx, dy, &renderer_->scene(),
                   &renderer_->camera());
  } else if (panning_) {
    mjv_moveCamera(env.model(), mjMOUSE_MOVE_V, dx, dy, &renderer_->scene(), &renderer_->camera());
  }
}

void ViewerApp::Scroll(double dy) {
  if (!layout_.view.Contains(last_x_, last_y_)) return;
  mjv_moveCamera(session_.env().model(), mjMOUSE_ZOOM, 0, -0.05 * dy, &renderer_->scene(),
                 &renderer_->camera());
}

void ViewerApp::Key(ViewerKey key) {
  if (session_.Key(key)) return;
  switch (key) {
    case ViewerKey::kHelp:
      panels_.help = !panels_.help;
      break;
    case ViewerKey::kTopCamera:
      renderer_->SetCamera("top", session_.env().robot_body());
      break;
    case ViewerKey::kFollowCamera:
      renderer_->SetCamera("follow", session_.env().robot_body());
      break;
    case ViewerKey::kToggleLeft:
      panels_.dock.left_shown = !panels_.dock.left_shown;
      break;
    case ViewerKey::kToggleRight:
      panels_.dock.right_shown = !panels_.dock.right_shown;
      break;
    default:
      break;
  }
  LayOut();
}

void ViewerApp::Set(const std::string& name, const std::string& value) {
  if (name == "env")
    SwitchEnv(value);
  else
    session_.Set(name, value);
}

void ViewerApp::Resize(int w, int h) {
  width_ = std::max(w, 1);
  height_ = std::max(h, 1);
  renderer_->SetWindowSize(width_, height_);
  LayOut();
}

void ViewerApp::SwitchEnv(const std::string& name) {
  // Everything new is built before anything old is let go: a failure changes nothing.
  ViewerSession::PreparedEnv prepared = session_.PrepareEnv(name);
  const RenderConfig rc = renderer_->config();
  auto renderer = std::make_unique<SceneRenderer>(prepared.env->model(), rc);
  renderer->SetCamera(rc.camera, prepared.env->robot_body());
  session_.AdoptEnv(std::move(prepared));
  renderer_ = std::move(renderer);
  LayOut();
  std::snprintf(panels_.env_field.data(), panels_.env_field.size(), "%s",
                session_.env().name().c_str());
}

// ---- frame ----

void ViewerApp::Render() {
  LayOut();
  // A baseline has no plan: its robot, LiDAR, trail and heads-up text only.
  OverlayData d = OverlayDataFrom(session_.driver());
  if (const SemdpRunner* runner = session_.runner(); runner != nullptr && runner->has_plan()) {
    const PlanResult& plan = runner->plan();
    const int round = session_.selected_round(), iterate = session_.selected_iterate();
    if (round >= 0 && round < static_cast<int>(plan.trace.rounds.size())) {
      const PlanRound& r = plan.trace.rounds[round];
      if (iterate >= 0 && iterate < static_cast<int>(r.iterates.size()))
        d.selected_iterate_world = EgoPathToWorld(runner->problem(), r.iterates[iterate].waypoints);
      else
        d.selected_iterate_world = EgoPathToWorld(runner->problem(), r.waypoints);
    }
    if (hover_waypoint_ >= 0 && hover_waypoint_ < static_cast<int>(plan.waypoints_world.size()) &&
        hover_obstacle_ >= 0 && hover_obstacle_ < static_cast<int>(d.obstacles.size())) {
      d.has_pair = true;
      d.pair_waypoint = plan.waypoints_world[hover_waypoint_];
      d.pair_obstacle = d.obstacles[hover_obstacle_].world;
    }
  }
  const SolverComparison& cmp = session_.comparison();
  if (cmp.valid)
    for (const PlanResult* r : {&cmp.lm, &cmp.ipopt}) {
      GhostPlan g;
      g.waypoints_world = r->waypoints_world;
      d.comparison.push_back(g);
    }
  d.planning = session_.plan_pending();
  d.planning_ms = session_.planning_ms();
  renderer_->Render(session_.env().data(), d, overlays_);
  frame_data_ = std::move(d);  // the panels of this frame show the same record
}

void ViewerApp::BuildGui() {
  PanelData d = PanelDataFrom(session_.driver(), frame_data_);
  d.settings = session_.loop();
  d.interactive = true;
  d.paused = session_.paused();
  d.previewing = session_.previewing();
  d.planning = session_.plan_pending();
  d.planning_ms = session_.planning_ms();
  d.frames_per_s = ImGui::GetIO().Framerate;
  d.speed = session_.speed();
  d.seed = session_.seed();
  d.at_end = session_.at_end();
  d.policy_choices = session_.policy_choices();
  d.policy_labels = session_.policy_labels();
  d.policy_name = session_.policy_name();
  d.error = session_.error();
  d.selected_round = session_.selected_round();
  d.selected_iterate = session_.selected_iterate();
  d.timeline_steps = session_.driver().recorded_steps();
  d.marks = &session_.driver().marks();
  const SolverComparison& cmp = session_.comparison();
  if (cmp.valid) {
    d.compare_lm = &cmp.lm;
    d.compare_ipopt = &cmp.ipopt;
  }
  d.comparing = cmp.waiting > 0;
  PanelRequests requests;
  DrawDockedPanels(d, layout_, &overlays_, &panels_, &requests);
  ApplyRequests(requests);
}

void ViewerApp::ApplyRequests(const PanelRequests& r) {
  hover_waypoint_ = r.hover_waypoint;  // re-detected every frame
  hover_obstacle_ = r.hover_obstacle;
  try {
    if (r.toggle_pause) session_.Key(ViewerKey::kPause);
    if (r.step_env) session_.Key(ViewerKey::kStepEnv);
    if (r.step_high) session_.Key(ViewerKey::kStepHigh);
    if (r.reset) session_.Key(ViewerKey::kReset);
    if (r.speed) session_.Set("speed", std::to_string(*r.speed));
    if (r.seed) session_.SetSeed(*r.seed);
    if (r.at_end) session_.set_at_end(*r.at_end);
    if (r.cancel_plan) session_.CancelPlan();
    if (r.compare) session_.CompareSolvers();
    if (r.clear_compare) session_.ClearComparison();
    if (r.select) session_.Select((*r.select)[0], (*r.select)[1]);
    if (r.scrub_to) session_.ScrubTo(*r.scrub_to);
    if (r.settings) session_.SetLoop(*r.settings);
    if (r.policy) session_.SwitchPolicy(*r.policy);
    if (r.env) SwitchEnv(*r.env);
    if (r.settings || r.policy || r.env) session_.clear_error();
  } catch (const Error& e) {
    session_.set_error(e.what());  // shown in the Environment section; nothing changed
  }
}

void ViewerApp::LogFrame(int frame) {
  if (log_ == nullptr) return;
  Json j = session_.FrameLog();
  const PixelRect& v = layout_.view;
  j.Set("frame", frame)
      .Set("frame_ms", frame_ms_)
      .Set("view", Json(std::vector<double>{v.x, v.y, v.w, v.h}))
      .Set("left_column", layout_.left_shown)
      .Set("right_column", layout_.right_shown);
  std::fprintf(log_, "%s\n", j.Dump().c_str());
  std::fflush(log_);
}

}  // namespace semdp::ui
