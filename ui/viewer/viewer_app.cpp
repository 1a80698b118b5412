#include "ui/viewer/viewer_app.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "app/cli/cli.h"
#include "engine/core/clock.h"
#include "engine/core/error.h"
#include "engine/core/files.h"
#include "engine/core/json.h"
#include "engine/learn/learned_follower.h"
#include "engine/learn/sac_policies.h"
#include "engine/planner/least_squares.h"
#include "engine/planner/plan_from_env.h"

namespace semdp::ui {

// A plan that takes longer is stopped and its last iterate shown (ipopt on a hard state took
// about 1 s; the lm planner takes milliseconds).
constexpr double kViewerPlanTimeLimitS = 2.0;

// ---- persisted settings ----

std::string PersistedSettings::Path() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  const char* home = std::getenv("HOME");
  const std::string base = xdg && *xdg ? xdg : std::string(home ? home : ".") + "/.config";
  return base + "/semdp/viewer.json";
}

PersistedSettings PersistedSettings::Load() {
  PersistedSettings s;
  if (!std::filesystem::exists(Path())) return s;
  try {
    const Json j = Json::Parse(ReadUserFile(Path()));
    s.overlays = j.Get("overlays").AsString();
    s.camera = j.Get("camera").AsString();
    s.policy = j.Get("policy").AsString();
    s.eps_m = j.Get("eps").AsNumber();
    s.solver = j.Get("solver").AsString();
    s.window_w = static_cast<int>(j.Get("window_w").AsNumber());
    s.window_h = static_cast<int>(j.Get("window_h").AsNumber());
    if (s.policy != "mouse" && s.policy != "scripted" && s.policy != "random" &&
        !std::filesystem::exists(s.policy))
      s.policy = "scripted";  // the remembered checkpoint is gone
  } catch (const Error& e) {
    std::fprintf(stderr, "semdp view: warning: ignoring %s (%s)\n", Path().c_str(), e.what());
    s = PersistedSettings();
  }
  return s;
}

void PersistedSettings::Save() const {
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(Path()).parent_path(), ec);
  Json j = Json::Object();
  j.Set("overlays", overlays)
      .Set("camera", camera)
      .Set("policy", policy)
      .Set("eps", eps_m)
      .Set("solver", solver)
      .Set("window_w", window_w)
      .Set("window_h", window_h);
  WriteFileAtomic(Path(), j.Dump() + "\n");
}

// ---- the mouse as the high-level policy: a' toward the dragged floor point ----

class ViewerApp::MousePolicy : public SubgoalPolicy {
 public:
  std::string name() const override { return "mouse"; }
  HighAction Act(const Env& env) override {
    if (!has_target) return {0, 0};
    return HighActionTowards(env, {target.x(), target.y()});
  }
  bool has_target = false;
  Vec2 target = Vec2::Zero();
};

ViewerApp::ViewerApp(const ViewerConfig& config, const PersistedSettings& settings, int width,
                     int height)
    : config_(config),
      persisted_(settings),
      width_(width),
      height_(height),
      env_(std::make_unique<Env>(ParseEnvName(config.env))),
      mouse_policy_(std::make_unique<MousePolicy>()),
      seed_(config.seed) {
  loop_.eps_m = settings.eps_m;
  loop_.follower_path = config.follower_path;
  loop_.load_follower = learn::LoadLearnedFollower;
  loop_.tracking_min_dist_m = config.tracking_min_dist_m;
  loop_.solver = ParseSolverName(settings.solver);
  loop_.planner.time_limit_s = kViewerPlanTimeLimitS;
  overlays_ = OverlaySet::Parse(settings.overlays);
  std::snprintf(env_field_.data(), env_field_.size(), "%s", config.env.c_str());
  std::snprintf(follower_field_.data(), follower_field_.size(), "%s", config.follower_path.c_str());
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(AssetPath("policies"), ec))
    if (e.path().extension() == ".bin")
      shipped_policies_.push_back(std::filesystem::weakly_canonical(e.path(), ec).string());
  std::sort(shipped_policies_.begin(), shipped_policies_.end());
  SwitchPolicy(settings.policy);
  RenderConfig rc;
  rc.width = width;
  rc.height = height;
  rc.offscreen = false;
  rc.quality = config.quality;
  renderer_ = std::make_unique<SceneRenderer>(env_->model(), rc);
  renderer_->SetCamera(settings.camera, env_->robot_body());
  if (!config.log_path.empty()) {
    // Written beside, renamed into place by FinishLog: a stopped run leaves no partial log.
    CheckOutputPath(config.log_path);
    log_path_ = config.log_path;
    log_ = std::fopen((log_path_ + ".partial").c_str(), "w");
    if (log_ == nullptr) ThrowBadInput("cannot write the log " + config.log_path);
  }
  ResetEpisode();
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

void ViewerApp::SwitchPolicy(const std::string& name) {
  // Built first and swapped in only when complete: a bad name or file changes nothing.
  std::unique_ptr<SubgoalPolicy> made;
  if (name != "mouse") made = learn::MakeAnySubgoalPolicy(name, seed_, env_->name());
  auto runner =
      std::make_unique<SemdpRunner>(env_.get(), made ? made.get() : mouse_policy_.get(), loop_);
  const bool had = runner_ != nullptr;
  DropPlan();
  runner_ = std::move(runner);  // the old runner goes first: it points at the old policy
  if (made) policy_ = std::move(made);
  AdoptPolicyName(name);
  if (had) RequestPlan(true);
}

void ViewerApp::AdoptPolicyName(const std::string& name) {
  policy_name_ = name;
  if (name != "mouse" && name != "scripted" && name != "random") {
    std::error_code ec;
    policy_name_ = checkpoint_ = std::filesystem::weakly_canonical(name, ec).string();
  }
}

void ViewerApp::RequestPlan(bool new_high_step, bool record) {
  PlannerSettings ps;
  const PlanProblem problem = new_high_step ? runner_->BeginPlan(&ps) : runner_->BeginReplan(&ps);
  // A replan asked for while a new high-level step is pending still starts that step.
  pending_new_high_ = new_high_step || (pending_id_ != 0 && pending_new_high_);
  pending_record_ = record || (pending_id_ != 0 && pending_record_);
  if (pending_id_ == 0) pending_since_s_ = NowSeconds();
  pending_id_ = worker_.Submit(problem, ps, loop_.solver);
}

void ViewerApp::PollPlan() {
  if (pending_id_ == 0) return;
  std::optional<PlanJobResult> r = worker_.TakeFinished();
  if (!r || r->id != pending_id_) return;
  pending_id_ = 0;
  if (!r->error.empty()) {
    env_error_ = r->error;
    return;
  }
  runner_->AcceptPlan(r->problem, r->result, pending_new_high_);
  if (pending_record_) Record();
}

void ViewerApp::DropPlan() {
  worker_.Cancel();
  pending_id_ = 0;
}

void ViewerApp::ResetEpisode() {
  DropPlan();
  runner_->Reset(seed_);
  history_.Clear();
  drag_ = SubgoalDrag();
  mouse_policy_->has_target = false;
  timeline_.clear();
  queued_steps_ = 0;
  Record();
  RequestPlan(true);  // the first plan, shown before the robot moves
}

void ViewerApp::ApplySettings() {
  runner_->set_settings(loop_);
  if (runner_->has_plan() || pending_id_ != 0) RequestPlan(false);
}

PersistedSettings ViewerApp::settings() const {
  PersistedSettings s = persisted_;
  s.overlays = overlays_.ToString();
  s.camera = renderer_->config().camera;
  s.policy = policy_name_;
  s.eps_m = loop_.eps_m;
  s.solver = SolverName(loop_.solver);
  s.window_w = width_;
  s.window_h = height_;
  return s;
}

// ---- input ----

bool ViewerApp::FloorPoint(double x, double y, Vec2* world) {
  // Off the window there is no floor to point at; before the first frame the scene has no
  // camera yet (mjv_select would stop MuJoCo on a zero frustum).
  if (!(x >= 0 && x <= width_ && y >= 0 && y <= height_)) return false;
  if (!(renderer_->scene().camera[0].frustum_near > 0)) return false;
  mjtNum sel[3];
  int geom = -1, skin = -1;
  const mjrRect vp = renderer_->viewport();
  const mjtNum aspect = static_cast<mjtNum>(vp.width) / vp.height;
  // mjv_select measures rely from the bottom.
  const int body =
      mjv_select(env_->model(), env_->data(), &renderer_->options(), aspect, x / width_,
                 1.0 - y / height_, &renderer_->scene(), sel, &geom, &skin);
  if (body < 0 || geom < 0 || env_->is_robot_geom(geom) || sel[2] > 0.05) return false;
  *world = Vec2(sel[0], sel[1]);
  return true;
}

void ViewerApp::SetSubgoalFromMouse(const Vec2& world) {
  if (policy_name_ != "mouse") SwitchPolicy("mouse");
  mouse_policy_->has_target = true;
  mouse_policy_->target = world;
  RequestPlan(true);  // the plan follows the pointer; a newer drag replaces an older request
}

void ViewerApp::MouseButton(bool left, bool down, double x, double y, bool shift) {
  last_x_ = x;
  last_y_ = y;
  if (!left) {
    rotating_ = down && !shift;
    panning_ = down && shift;
    return;
  }
  if (shift) {
    panning_ = down;
    return;
  }
  Vec2 w;
  if (down && FloorPoint(x, y, &w)) {
    drag_.active = true;
    drag_.preview = paused_;
    drag_.had_plan = runner_->has_plan();
    drag_.before =
        mouse_policy_->has_target ? mouse_policy_->target : runner_->plan().subgoal_world;
    SetSubgoalFromMouse(w);
  } else if (!down && drag_.active) {
    drag_.active = false;  // a preview stays until Enter or Escape
  }
}

void ViewerApp::MouseMove(double x, double y) {
  const double dx = (x - last_x_) / height_, dy = (y - last_y_) / height_;
  last_x_ = x;
  last_y_ = y;
  if (drag_.active) {
    Vec2 w;
    if (FloorPoint(x, y, &w)) SetSubgoalFromMouse(w);
  } else if (rotating_) {
    mjv_moveCamera(env_->model(), mjMOUSE_ROTATE_V, dx, dy, &renderer_->scene(),
                   &renderer_->camera());
  } else if (panning_) {
    mjv_moveCamera(env_->model(), mjMOUSE_MOVE_V, dx, dy, &renderer_->scene(),
                   &renderer_->camera());
  }
}

void ViewerApp::Scroll(double dy) {
  mjv_moveCamera(env_->model(), mjMOUSE_ZOOM, 0, -0.05 * dy, &renderer_->scene(),
                 &renderer_->camera());
}

void ViewerApp::Key(const std::string& k) {
  if (k == "space") {
    paused_ = !paused_;
  } else if (k == "right") {
    ++queued_steps_;  // taken by Update once no plan is pending
  } else if (k == "n") {
    queued_steps_ += loop_.env_steps_per_high_step;
  } else if (k == "r") {
    ResetEpisode();
  } else if (k == "enter") {
    drag_.preview = false;  // commit the what-if: the next step follows it
  } else if (k == "escape") {
    if (drag_.preview) {  // cancel: back to the subgoal before the drag, same state
      mouse_policy_->target = drag_.before;
      const bool had_plan = drag_.had_plan;
      drag_ = SubgoalDrag();
      if (had_plan) RequestPlan(true);
    }
  } else if (k == "f1") {
    help_ = !help_;
  } else if (k == "t") {
    renderer_->SetCamera("top", env_->robot_body());
  } else if (k == "f") {
    renderer_->SetCamera("follow", env_->robot_body());
  }
}

void ViewerApp::Set(const std::string& name, const std::string& value) {
  auto number = [&]() { return cli::ParseDouble(value, name, false); };
  // Counts and indices: integers within hard limits, checked before anything is sized by them.
  auto integer = [&](long long lo, long long hi) {
    const long long v = cli::ParseInt(value, name);
    if (v < lo || v > hi)
      ThrowBadInput(name + ": " + std::to_string(v) + " is outside " + std::to_string(lo) + ".." +
                    std::to_string(hi));
    return static_cast<int>(v);
  };
  if (name == "eps")
    loop_.eps_m = number();
  else if (name == "lambda0")
    loop_.planner.lambda0 = number();
  else if (name == "lambda_max")
    loop_.planner.lambda_max = number();
  else if (name == "escalation")
    loop_.planner.escalation = number();
  else if (name == "margin")
    loop_.planner.hinge_margin_m = number();
  else if (name == "iterations")
    loop_.planner.max_iterations = integer(1, kMaxPlannerIterations);
  else if (name == "waypoints")
    loop_.waypoints = integer(2, kMaxWaypoints);
  else if (name == "speed")
    speed_ = integer(1, 1000);
  else if (name == "solver")
    loop_.solver = ParseSolverName(value);
  else if (name == "time_limit") {
    const double t = number();
    if (!(t >= 0 && t <= 60)) ThrowBadInput("time_limit: seconds within 0..60 (0: none)");
    loop_.planner.time_limit_s = t;
  } else if (name == "cancel") {
    if (pending_id_ != 0) paused_ = true;  // else the loop would ask for the plan again
    DropPlan();
    return;
  } else if (name == "policy") {
    SwitchPolicy(value);
    return;
  } else if (name == "env") {
    SwitchEnv(value);
    return;
  } else if (name == "round" || name == "iterate") {
    (name == "round" ? sel_round_ : sel_iter_) = integer(0, 1000000);
    return;
  } else if (name == "scrub") {
    ScrubTo(integer(0, 1000000));
    return;
  } else if (name == "compare") {
    CompareSolvers();
    return;
  } else {
    ThrowBadInput("unknown control '" + name + "'");
  }
  ApplySettings();
}

void ViewerApp::Resize(int w, int h) {
  width_ = std::max(w, 1);
  height_ = std::max(h, 1);
  renderer_->SetWindowSize(width_, height_);
}

// ---- frame ----

void ViewerApp::Update(bool advance) {
  PollPlan();
  PollComparison();
  if (!advance) return;
  const bool running = !paused_ && !drag_.preview;
  int steps = running ? speed_ : queued_steps_;
  if (running) queued_steps_ = 0;
  for (; steps > 0; --steps) {
    if (pending_id_ != 0) break;  // wait for the plan; the UI goes on
    if (env_->done()) {
      queued_steps_ = 0;
      if (!running) break;
      ++seed_;
      ResetEpisode();
      break;
    }
    if (runner_->NeedsPlan()) {
      RequestPlan(true, false);
      PollPlan();  // an lm plan is often done at once: no frame lost
      if (pending_id_ != 0) break;
    }
    StepOnce();
    if (!running) --queued_steps_;
  }
  PollPlan();  // show a plan finished meanwhile in this frame
}

void ViewerApp::StepOnce() {
  runner_->Step();
  history_.Append(*runner_);
  Record();
}

void ViewerApp::Record() {
  const size_t t = static_cast<size_t>(env_->step_count());
  timeline_.resize(std::min(timeline_.size(), t));  // a new future replaces the old one
  timeline_.resize(t + 1);
  timeline_[t] = runner_->Snapshot();
}

void ViewerApp::ScrubTo(int step) {
  if (timeline_.empty()) return;
  step = std::clamp(step, 0, static_cast<int>(timeline_.size()) - 1);
  paused_ = true;
  DropPlan();
  queued_steps_ = 0;
  runner_->Restore(timeline_[step]);
  history_.reward_sum.resize(std::min<size_t>(history_.reward_sum.size(), step));
  history_.cost_sum.resize(std::min<size_t>(history_.cost_sum.size(), step));
}

void ViewerApp::TimelinePanel() {
  const int n = static_cast<int>(timeline_.size());
  if (n == 0) return;
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(width_) * 0.5f - 150, 6),
                          ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(330, 124), ImGuiCond_FirstUseEver);
  ImGui::Begin("Episode timeline");
  int t = env_->step_count();
  if (ImGui::SliderInt("step", &t, 0, n - 1)) ScrubTo(t);
  // Bookmarks: where cost came, lambda saturated, or a plan ended infeasible.
  auto marked = [&](int i, int kind) {
    const LoopState& s = timeline_[i].loop;
    if (kind == 0) return s.last.env.cost > 0;
    if (!s.last.planned || !s.has_plan) return false;
    return kind == 1 ? s.plan.lambda >= loop_.planner.lambda_max : !s.plan.feasible;
  };
  static const char* kinds[] = {"cost", "lambda max", "infeasible"};
  for (int kind = 0; kind < 3; ++kind) {
    int count = 0, prev = -1, next = -1;
    for (int i = 0; i < n; ++i)
      if (marked(i, kind)) {
        ++count;
        if (i < env_->step_count()) prev = i;
        if (i > env_->step_count() && next < 0) next = i;
      }
    ImGui::PushID(kind);
    ImGui::BeginDisabled(prev < 0);
    if (ImGui::SmallButton("<")) ScrubTo(prev);
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::Text("%-10s %3d", kinds[kind], count);
    ImGui::SameLine();
    ImGui::BeginDisabled(next < 0);
    if (ImGui::SmallButton(">")) ScrubTo(next);
    ImGui::EndDisabled();
    ImGui::PopID();
  }
  ImGui::End();
}

void ViewerApp::BuildGui() {
  PanelLayout layout;
  DrawDebugPanels(*runner_, frame_data_, history_, &overlays_, layout, static_cast<float>(width_),
                  static_cast<float>(height_));

  ImGui::SetNextWindowPos(ImVec2(6, static_cast<float>(height_) - 330), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(320, 324), ImGuiCond_FirstUseEver);
  ImGui::Begin("Controls");
  if (ImGui::Button(paused_ ? "Run (space)" : "Pause (space)")) Key("space");
  ImGui::SameLine();
  if (ImGui::Button("Env step")) Key("right");
  ImGui::SameLine();
  if (ImGui::Button("High step")) Key("n");
  ImGui::SameLine();
  if (ImGui::Button("Reset")) Key("r");
  ImGui::SliderInt("env steps/frame", &speed_, 1, 20);
  ImGui::Text("%.1f frames/s   step %d   seed %llu", ImGui::GetIO().Framerate, env_->step_count(),
              static_cast<unsigned long long>(seed_));
  ImGui::SetNextItemWidth(110);
  ImGui::InputText("##env", env_field_.data(), env_field_.size());
  ImGui::SameLine();
  if (ImGui::Button("switch env")) {
    try {
      SwitchEnv(env_field_.data());
      env_error_.clear();
    } catch (const Error& e) {
      env_error_ = e.what();
    }
  }
  ImGui::SameLine();
  int seed = static_cast<int>(seed_);
  ImGui::SetNextItemWidth(70);
  if (ImGui::InputInt("seed", &seed)) {
    seed_ = static_cast<uint64_t>(std::max(0, seed));
    ResetEpisode();
  }
  if (!env_error_.empty()) ImGui::TextColored(ImVec4(1, 0.3f, 0.3f, 1), "%s", env_error_.c_str());
  // mouse | scripted | random, the trained policies in assets/policies/ for this environment,
  // and the checkpoint given with --policy.
  std::vector<const char*> policies = {"mouse", "scripted", "random"};
  for (const std::string& p : shipped_policies_)
    if (std::filesystem::path(p).filename().string().rfind(env_->name() + "-", 0) == 0)
      policies.push_back(p.c_str());
  if (!checkpoint_.empty() && std::find(shipped_policies_.begin(), shipped_policies_.end(),
                                        checkpoint_) == shipped_policies_.end())
    policies.push_back(checkpoint_.c_str());
  int pi = 0;
  for (int i = 0; i < static_cast<int>(policies.size()); ++i)
    if (policy_name_ == policies[i]) pi = i;
  if (ImGui::Combo("subgoals", &pi, policies.data(), static_cast<int>(policies.size())))
    SwitchPolicy(policies[pi]);
  bool changed = false;
  int solver = loop_.solver == SolverKind::kLm ? 0 : 1;
  static const char* solvers[] = {"lm", "ipopt"};
  if (ImGui::Combo("solver", &solver, solvers, 2)) {
    loop_.solver = solver == 0 ? SolverKind::kLm : SolverKind::kIpopt;
    changed = true;
  }
  float eps = static_cast<float>(loop_.eps_m);
  if (ImGui::SliderFloat("eps' m", &eps, 0.1f, 1.0f)) loop_.eps_m = eps, changed = true;
  float l0 = static_cast<float>(loop_.planner.lambda0);
  if (ImGui::SliderFloat("lambda0", &l0, 1.0f, 64.0f, "%.0f")) {
    loop_.planner.lambda0 = l0;
    loop_.planner.lambda_max = std::max(loop_.planner.lambda_max, static_cast<double>(l0));
    changed = true;
  }
  float lm = static_cast<float>(loop_.planner.lambda_max);
  if (ImGui::SliderFloat("lambda max", &lm, 1.0f, 4096.0f, "%.0f"))
    loop_.planner.lambda_max = std::max<double>(lm, loop_.planner.lambda0), changed = true;
  float esc = static_cast<float>(loop_.planner.escalation);
  if (ImGui::SliderFloat("escalation", &esc, 1.1f, 8.0f))
    loop_.planner.escalation = esc, changed = true;
  float margin = static_cast<float>(loop_.planner.hinge_margin_m);
  if (ImGui::SliderFloat("hinge margin m", &margin, 0.0f, 0.2f))
    loop_.planner.hinge_margin_m = margin, changed = true;
  float limit = static_cast<float>(loop_.planner.time_limit_s);
  if (ImGui::SliderFloat("time limit s", &limit, 0.05f, 10.0f, "%.2f"))
    loop_.planner.time_limit_s = limit;  // for the next plan; no replan needed
  if (pending_id_ != 0) {
    ImGui::TextColored(ImVec4(1, 0.8f, 0.2f, 1), "planning %.0f ms",
                       1e3 * (NowSeconds() - pending_since_s_));
    ImGui::SameLine();
    if (ImGui::SmallButton("cancel")) Set("cancel", "");
  }
  changed |= ImGui::SliderInt("iterations", &loop_.planner.max_iterations, 1, 50);
  changed |= ImGui::SliderInt("waypoints", &loop_.waypoints, 2, 60);
  int init = static_cast<int>(loop_.planner.init);
  static const char* inits[] = {"cold", "straight", "warm"};
  if (ImGui::Combo("init", &init, inits, 3))
    loop_.planner.init = static_cast<InitMode>(init), changed = true;
  int obs = loop_.obstacles == ObstacleSource::kLidar ? 0 : 1;
  static const char* sources[] = {"lidar", "truth"};
  if (ImGui::Combo("obstacles", &obs, sources, 2)) {
    loop_.obstacles = obs == 0 ? ObstacleSource::kLidar : ObstacleSource::kTruth;
    changed = true;
  }
  float dmin = static_cast<float>(loop_.tracking_min_dist_m);
  if (ImGui::SliderFloat("follower d_min m", &dmin, 0.05f, 0.6f))
    loop_.tracking_min_dist_m = dmin, changed = true;
  // Follower: analytic gains, or a learned follower from a train-follower checkpoint.
  FollowerGains& g = loop_.gains;
  if (env_->spec().robot == Robot::kMass) {
    float far = static_cast<float>(g.mass_far), last = static_cast<float>(g.mass_last);
    if (ImGui::SliderFloat("mass gain", &far, 0.5f, 20.0f)) g.mass_far = far, changed = true;
    if (ImGui::SliderFloat("mass gain (last)", &last, 0.5f, 20.0f))
      g.mass_last = last, changed = true;
  } else {
    float sp = static_cast<float>(g.max_speed), tn = static_cast<float>(g.turn);
    if (ImGui::SliderFloat("cruise m/s", &sp, 0.1f, 1.5f)) g.max_speed = sp, changed = true;
    if (ImGui::SliderFloat("turn gain", &tn, 0.2f, 6.0f)) g.turn = tn, changed = true;
  }
  ImGui::SetNextItemWidth(160);
  ImGui::InputText("##follower", follower_field_.data(), follower_field_.size());
  ImGui::SameLine();
  if (ImGui::Button(loop_.follower_path.empty() ? "use learned" : "use analytic")) {
    const std::string before = loop_.follower_path;
    loop_.follower_path = before.empty() ? std::string(follower_field_.data()) : "";
    try {
      runner_->set_settings(loop_);
      env_error_.clear();
      changed = true;
    } catch (const Error& e) {
      loop_.follower_path = before;
      env_error_ = e.what();
    }
  }
  ImGui::SameLine();
  ImGui::TextDisabled("%s", runner_->follower_name().c_str());
  if (changed) {
    loop_.planner.preset_name = "custom";
    ApplySettings();
  }
  if (drag_.preview)
    ImGui::TextColored(ImVec4(1, 0.8f, 0.2f, 1), "what-if: Enter commits, Esc cancels");
  ImGui::End();

  DebuggerPanels();
  TimelinePanel();

  if (help_) {
    ImGui::SetNextWindowPos(ImVec2(static_cast<float>(width_) * 0.3f, 60), ImGuiCond_Always);
    ImGui::Begin("Help (F1)", &help_, ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::Text(
        "left-drag on the floor   set the subgoal (replans every frame)\n"
        "right-drag               orbit        shift+drag   pan        scroll   zoom\n"
        "space  pause / run       right  one env step       n  one high-level step\n"
        "r      reset             enter  commit a what-if   esc  cancel it\n"
        "t      top camera        f      follow camera      F1  this help");
    ImGui::End();
  }
}

void ViewerApp::Render() {
  OverlayData d = OverlayDataFrom(*runner_, checkpoint_.empty() || policy_name_ != checkpoint_
                                                ? policy_name_
                                                : policy_->name());
  if (runner_->has_plan()) {
    const PlanResult& plan = runner_->plan();
    const PlanProblem& problem = runner_->problem();
    if (sel_round_ >= 0 && sel_round_ < static_cast<int>(plan.trace.rounds.size())) {
      const PlanRound& r = plan.trace.rounds[sel_round_];
      if (sel_iter_ >= 0 && sel_iter_ < static_cast<int>(r.iterates.size()))
        d.selected_iterate_world = EgoPathToWorld(problem, r.iterates[sel_iter_].waypoints);
      else
        d.selected_iterate_world = EgoPathToWorld(problem, r.waypoints);
    }
    if (hover_wp_ >= 0 && hover_wp_ < static_cast<int>(plan.waypoints_world.size()) &&
        hover_ob_ >= 0 && hover_ob_ < static_cast<int>(d.obstacles.size())) {
      d.has_pair = true;
      d.pair_waypoint = plan.waypoints_world[hover_wp_];
      d.pair_obstacle = d.obstacles[hover_ob_].world;
    }
  }
  if (compare_.valid) {
    for (const PlanResult* r : {&compare_.a, &compare_.b}) {
      GhostPlan g;
      g.waypoints_world = r->waypoints_world;
      d.comparison.push_back(g);
    }
  }
  d.planning = pending_id_ != 0;
  d.planning_ms = d.planning ? 1e3 * (NowSeconds() - pending_since_s_) : 0;
  renderer_->Render(env_->data(), d, overlays_);
  frame_data_ = std::move(d);  // the panels of this frame show the same record
  hover_wp_ = hover_ob_ = -1;  // hovering is re-detected every frame
}

void ViewerApp::SwitchEnv(const std::string& name) {
  const EnvSpec spec = ParseEnvName(name);
  // The Ant has no analytic follower: refuse it before anything changes when none is shipped.
  learn::ResolveFollowerPath(spec.robot, loop_.follower_path, AssetPath("policies"));
  // Everything new is built before anything old is let go: a failure changes nothing.
  auto env = std::make_unique<Env>(spec);
  const RenderConfig rc = renderer_->config();
  auto renderer = std::make_unique<SceneRenderer>(env->model(), rc);
  renderer->SetCamera(rc.camera, env->robot_body());
  std::string policy_name = policy_name_;
  std::unique_ptr<SubgoalPolicy> made;
  if (policy_name != "mouse") {
    try {
      made = learn::MakeAnySubgoalPolicy(policy_name, seed_, spec.Name());
    } catch (const Error&) {  // a checkpoint trained for another environment
      policy_name = "scripted";
      made = learn::MakeAnySubgoalPolicy(policy_name, seed_, spec.Name());
    }
  }
  auto runner =
      std::make_unique<SemdpRunner>(env.get(), made ? made.get() : mouse_policy_.get(), loop_);
  DropPlan();
  runner_ = std::move(runner);  // the old runner first: it points at the old env and policy
  if (made) policy_ = std::move(made);
  renderer_ = std::move(renderer);
  env_ = std::move(env);
  config_.env = spec.Name();
  AdoptPolicyName(policy_name);
  compare_ = {};
  ResetEpisode();
}

void ViewerApp::CompareSolvers() {
  if (!runner_->has_plan()) return;
  // The frozen current state, both backends, the same problem.
  const PlanProblem& p = runner_->problem();
  LoopSettings s = loop_;
  PlannerSettings ps = s.planner;
  ps.init = InitMode::kCold;
  compare_ = {};
  compare_lm_.Submit(p, ps, SolverKind::kLm);
  compare_ipopt_.Submit(p, ps, SolverKind::kIpopt);
  compare_.waiting = 2;
}

void ViewerApp::PollComparison() {
  if (compare_.waiting == 0) return;
  for (auto [worker, out] : {std::pair{&compare_lm_, &compare_.a}, {&compare_ipopt_, &compare_.b}})
    if (std::optional<PlanJobResult> r = worker->TakeFinished()) {
      if (!r->error.empty()) env_error_ = r->error;
      *out = std::move(r->result);
      --compare_.waiting;
    }
  if (compare_.waiting == 0) compare_.valid = compare_.just_made = true;
}

void ViewerApp::DebuggerPanels() {
  if (!runner_->has_plan()) return;
  const PlanResult& plan = runner_->plan();
  const PlanProblem& problem = runner_->problem();
  const float w = static_cast<float>(width_);

  // ---- lambda escalation: rounds, then iterates ----
  // A strip along the bottom between the Controls and the right-hand column keeps the middle
  // of the scene free.
  const float h = static_cast<float>(height_);
  ImGui::SetNextWindowPos(ImVec2(332, h - 196), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(300, 190), ImGuiCond_FirstUseEver);
  ImGui::Begin("Lambda rounds");
  ImGui::TextDisabled("click a round, pick an iterate: cyan in the scene");
  for (int i = 0; i < static_cast<int>(plan.trace.rounds.size()); ++i) {
    const PlanRound& r = plan.trace.rounds[i];
    char label[160];
    std::snprintf(label, sizeof(label),
                  "round %d  lambda %-5.0f  %2d iters  clear %.3f  %s  %.3f ms", i, r.lambda,
                  r.iterations, r.clearance.min_m, r.feasible ? "ok " : "BAD", r.ms);
    if (ImGui::Selectable(label, sel_round_ == i)) {
      sel_round_ = sel_round_ == i ? -1 : i;
      sel_iter_ = -1;
    }
  }
  if (sel_round_ >= static_cast<int>(plan.trace.rounds.size())) sel_round_ = -1;
  if (sel_round_ >= 0) {
    const PlanRound& r = plan.trace.rounds[sel_round_];
    const int n = static_cast<int>(r.iterates.size());
    if (n > 0) {
      if (sel_iter_ < 0) sel_iter_ = r.best_iterate;
      ImGui::SliderInt("iterate", &sel_iter_, 0, n - 1);
      sel_iter_ = std::clamp(sel_iter_, 0, n - 1);
      const CostTerms& c = r.iterates[sel_iter_].cost;
      ImGui::Text("cost %.4g = start %.3g + end %.3g + prior %.3g + hinge %.3g%s", c.total(),
                  c.start, c.end, c.prior, c.hinge, sel_iter_ == r.best_iterate ? "  (best)" : "");
    } else {
      ImGui::TextDisabled("%s: per-iteration data not recorded",
                          r.ipopt_status.empty() ? "lm" : "ipopt");
    }
  }
  ImGui::End();

  // ---- constraints: waypoints x obstacle points, clearance - eps' ----
  const int nw = static_cast<int>(plan.waypoints_ego.size());
  const int no = static_cast<int>(problem.obstacles.size());
  ImGui::SetNextWindowPos(ImVec2(636, h - 196), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(302, 190), ImGuiCond_FirstUseEver);
  ImGui::Begin("Constraints");
  ImGui::TextDisabled("waypoint rows x obstacle columns");
  ImGui::TextDisabled("red: violated, orange: within 5 cm");
  if (no > 0) {
    const ImVec2 room = ImGui::GetContentRegionAvail();
    const float cell =
        std::max(2.0f, std::min({9.0f, (room.x - 4) / no, (room.y - 4) / std::max(nw, 1)}));
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 o = ImGui::GetCursorScreenPos();
    for (int j = 0; j < nw; ++j)
      for (int k = 0; k < no; ++k) {
        const double slack = (plan.waypoints_ego[j] - problem.obstacles[k]).norm() - problem.eps_m;
        ImU32 col;
        if (slack < -kFeasibilityToleranceM)
          col = IM_COL32(230, 40, 40, 255);
        else if (slack < 0.05)
          col = IM_COL32(255, 150, 20, 255);
        else {
          const int g = static_cast<int>(60 + 150 * std::min(1.0, slack / 2.0));
          col = IM_COL32(40, g, 60, 255);
        }
        const ImVec2 a(o.x + k * cell, o.y + j * cell), b(a.x + cell - 1, a.y + cell - 1);
        dl->AddRectFilled(a, b, col);
      }
    ImGui::InvisibleButton("matrix", ImVec2(cell * no, cell * nw));
    if (ImGui::IsItemHovered()) {
      const ImVec2 m = ImGui::GetMousePos();
      const int k = static_cast<int>((m.x - o.x) / cell), j = static_cast<int>((m.y - o.y) / cell);
      if (j >= 0 && j < nw && k >= 0 && k < no) {
        hover_wp_ = j;
        hover_ob_ = k;
        ImGui::SetTooltip("waypoint %d, obstacle point %d: clearance - eps' = %.3f m", j, k,
                          (plan.waypoints_ego[j] - problem.obstacles[k]).norm() - problem.eps_m);
      }
    }
  } else {
    ImGui::TextDisabled("no obstacle points");
  }
  ImGui::End();

  // ---- solver comparison on the frozen state ----
  ImGui::SetNextWindowPos(ImVec2(w * 0.5f - 150, 136), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(330, 112), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowCollapsed(!compare_.valid, ImGuiCond_Appearing);
  if (compare_.just_made) ImGui::SetNextWindowCollapsed(false, ImGuiCond_Always);
  compare_.just_made = false;
  ImGui::Begin("Solver comparison");
  if (ImGui::Button("plan this state with lm and ipopt")) CompareSolvers();
  if (compare_.waiting > 0) ImGui::TextColored(ImVec4(1, 0.8f, 0.2f, 1), "planning ...");
  if (compare_.valid) {
    ImGui::SameLine();
    if (ImGui::Button("clear")) compare_ = {};
  }
  if (compare_.valid && ImGui::BeginTable("cmp", 5, ImGuiTableFlags_Borders)) {
    for (const char* h : {"", "objective", "clearance", "iters", "ms"}) ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    int row = 0;
    for (const PlanResult* r : {&compare_.a, &compare_.b}) {
      const PlanRound& last = r->trace.rounds.back();
      int iters = 0;
      for (const PlanRound& rr : r->trace.rounds) iters += rr.iterations;
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextColored(row == 0 ? ImVec4(1, 0.6f, 0.1f, 1) : ImVec4(0.6f, 0.3f, 1, 1), "%s",
                         r->trace.solver.c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%.4g", last.cost.end + last.cost.prior);
      ImGui::TableNextColumn();
      ImGui::TextColored(r->feasible ? ImVec4(0.4f, 1, 0.4f, 1) : ImVec4(1, 0.3f, 0.3f, 1), "%.3f",
                         r->clearance.min_m);
      ImGui::TableNextColumn();
      ImGui::Text("%d", iters);
      ImGui::TableNextColumn();
      ImGui::Text("%.3f", r->trace.ms_total);
      ++row;
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

void ViewerApp::LogFrame(int frame) {
  if (log_ == nullptr) return;
  Json j = Json::Object();
  j.Set("frame", frame)
      .Set("sim_step", env_->step_count())
      .Set("paused", paused_ || drag_.preview)
      .Set("frame_ms", frame_ms_)
      .Set("planning", pending_id_ != 0);
  if (runner_->has_plan()) {
    const PlanResult& p = runner_->plan();
    j.Set("subgoal_world", Json(std::vector<double>{p.subgoal_world.x(), p.subgoal_world.y()}))
        .Set("eps", runner_->problem().eps_m)
        .Set("lambda", p.lambda)
        .Set("min_clearance", p.clearance.min_m)
        .Set("feasible", p.feasible)
        .Set("solver", p.trace.solver)
        .Set("plan_ms", p.trace.ms_total)
        .Set("plan_stopped", p.trace.stopped);
  }
  j.Set("plans", runner_->plans());
  const Point2 r = env_->robot_xy();
  j.Set("robot_xy", Json(std::vector<double>{r.x, r.y}))
      .Set("episode_reward", runner_->episode_reward());
  if (mouse_policy_->has_target)
    j.Set("mouse_target",
          Json(std::vector<double>{mouse_policy_->target.x(), mouse_policy_->target.y()}));
  std::fprintf(log_, "%s\n", j.Dump().c_str());
  std::fflush(log_);
}

}  // namespace semdp::ui
