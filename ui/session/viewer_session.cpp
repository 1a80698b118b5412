#include "ui/session/viewer_session.h"

#include <algorithm>
#include <filesystem>
#include <optional>

#include "app/cli/cli.h"
#include "app/cli/plan_options.h"
#include "engine/core/clock.h"
#include "engine/core/error.h"
#include "engine/core/files.h"
#include "engine/env/env_spec.h"
#include "engine/learn/checkpoint.h"
#include "engine/learn/learned_follower.h"
#include "engine/learn/make_episode_driver.h"
#include "engine/loop/loop_controls.h"
#include "engine/loop/loop_driver.h"

namespace semdp::ui {

// ---- the mouse as the high-level policy: a' toward the dragged floor point ----

class ViewerSession::MousePolicy : public SubgoalPolicy {
 public:
  std::string name() const override { return "mouse"; }
  HighAction Act(const Env& env) override {
    if (!has_target) return {0, 0};
    return HighActionTowards(env, {target.x(), target.y()});
  }
  bool has_target = false;
  Vec2 target = Vec2::Zero();
};

namespace {

bool IsBuiltinPolicy(const std::string& name) {
  return name == "mouse" || name == "scripted" || name == "random";
}

// The follower to run the SE-MDP checkpoint `policy` with: its recorded one (read from its
// `header`; throws when it is not here), else `current` (a checkpoint from before followers
// were recorded keeps the follower in use).
std::string FollowerForPolicy(const std::string& policy, const Json& header,
                              const std::string& current) {
  const std::optional<learn::RecordedFollower> recorded = app::CheckpointFollowerOf(header);
  if (!recorded) return current;
  return learn::RecordedFollowerPath(*recorded, policy, "a follower in the Follower panel");
}

}  // namespace

ViewerSession::ViewerSession(const SessionConfig& config)
    : env_(std::make_unique<Env>(ParseEnvName(config.env))),
      mouse_policy_(std::make_unique<MousePolicy>()),
      loop_(config.loop),
      follower_pinned_(config.follower_pinned),
      at_end_(config.at_end),
      seed_(config.seed) {
  loop_.load_follower = learn::LoadLearnedFollower;
  // The Ant has no analytic follower: refuse it at once when none is shipped either.
  learn::ResolveFollowerPath(env_->spec().robot, loop_.follower_path, AssetPath("policies"));
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(AssetPath("policies"), ec))
    if (e.path().extension() == ".bin")
      shipped_policies_.push_back(std::filesystem::weakly_canonical(e.path(), ec).string());
  std::sort(shipped_policies_.begin(), shipped_policies_.end());
  SwitchPolicy(config.policy);
  ResetEpisode();
}

ViewerSession::~ViewerSession() = default;

// ---- plans on the worker ----

void ViewerSession::RequestPlan(bool new_high_step, bool record) {
  SemdpRunner& loop = *driver_->loop();  // only the loop plans
  PlannerSettings ps;
  const PlanProblem problem = new_high_step ? loop.BeginPlan(&ps) : loop.BeginReplan(&ps);
  // A replan asked for while a new high-level step is pending still starts that step.
  pending_new_high_ = new_high_step || (pending_id_ != 0 && pending_new_high_);
  pending_record_ = record || (pending_id_ != 0 && pending_record_);
  if (pending_id_ == 0) pending_since_s_ = NowSeconds();
  pending_id_ = worker_.Submit(problem, ps, loop_.solver);
}

void ViewerSession::PollPlan() {
  if (pending_id_ == 0) return;
  std::optional<PlanJobResult> r = worker_.TakeFinished();
  if (!r || r->id != pending_id_) return;
  pending_id_ = 0;
  if (!r->error.empty()) {
    error_ = r->error;
    return;
  }
  driver_->loop()->AcceptPlan(r->problem, r->result, pending_new_high_);
  // Interactive plans go on the timeline at their step; the loop's own plans are recorded
  // with the step after them, as the loop does it.
  if (pending_record_) driver_->Record();
}

void ViewerSession::DropPlan() {
  worker_.Cancel();
  pending_id_ = 0;
}

double ViewerSession::planning_ms() const {
  return pending_id_ != 0 ? 1e3 * (NowSeconds() - pending_since_s_) : 0;
}

void ViewerSession::CancelPlan() {
  if (pending_id_ != 0) paused_ = true;  // else the loop would ask for the plan again
  DropPlan();
}

void ViewerSession::CompareSolvers() {
  const SemdpRunner* loop = driver_->loop();
  if (loop == nullptr || !loop->has_plan()) return;
  // The frozen current state, both backends, the same problem, both from a cold start.
  PlannerSettings ps = loop_.planner;
  ps.init = InitMode::kCold;
  compare_ = {};
  compare_lm_.Submit(loop->problem(), ps, SolverKind::kLm);
  compare_ipopt_.Submit(loop->problem(), ps, SolverKind::kIpopt);
  compare_.waiting = 2;
}

void ViewerSession::PollComparison() {
  if (compare_.waiting == 0) return;
  for (auto [worker, out] :
       {std::pair{&compare_lm_, &compare_.lm}, {&compare_ipopt_, &compare_.ipopt}})
    if (std::optional<PlanJobResult> r = worker->TakeFinished()) {
      if (!r->error.empty()) error_ = r->error;
      *out = std::move(r->result);
      --compare_.waiting;
    }
  if (compare_.waiting == 0) compare_.valid = true;
}

// ---- episode, policy, environment ----

void ViewerSession::ResetEpisode() {
  DropPlan();
  drag_ = SubgoalDrag();
  mouse_policy_->has_target = false;
  queued_steps_ = 0;
  paused_at_end_ = false;
  driver_->Reset(seed_);
  driver_->Record();
  if (driver_->loop() != nullptr) RequestPlan(true);  // the first plan, shown before it moves
}

void ViewerSession::SetSeed(uint64_t seed) {
  seed_ = seed;
  ResetEpisode();
}

std::unique_ptr<EpisodeDriver> ViewerSession::MakeMouseDriver(Env* env,
                                                              const LoopSettings& loop) const {
  return std::make_unique<LoopDriver>(env, mouse_policy_.get(), loop);
}

void ViewerSession::SwitchPolicy(const std::string& name) {
  // Built first and swapped in only when complete: a bad name or file changes nothing.
  LoopSettings loop = loop_;
  std::optional<Json> header;  // a checkpoint's, read once
  if (!IsBuiltinPolicy(name) && std::filesystem::is_regular_file(name)) {
    header = learn::ReadCheckpointHeader(name);
    // A trained policy acts as it was trained: with its recorded follower (a baseline records
    // none), unless the user chose one.
    if (!follower_pinned_)
      loop.follower_path = FollowerForPolicy(name, *header, loop_.follower_path);
  }
  std::unique_ptr<EpisodeDriver> made =
      name == "mouse"
          ? MakeMouseDriver(env_.get(), loop)
          : learn::MakeEpisodeDriver(env_.get(), name, header ? &*header : nullptr, seed_, loop);
  DropPlan();
  const bool first = driver_ == nullptr;
  const bool goes_on = !first && made->GoOnFrom(driver_.get());
  driver_ = std::move(made);  // the old driver goes first: it may point at the old policy
  loop_ = std::move(loop);
  AdoptPolicyName(name);
  if (first) return;  // the constructor starts the episode
  if (!goes_on)
    ResetEpisode();
  else if (driver_->loop() != nullptr)
    RequestPlan(true);  // this policy's subgoal from the current state
}

void ViewerSession::AdoptPolicyName(const std::string& name) {
  policy_name_ = name;
  if (!IsBuiltinPolicy(name)) {
    std::error_code ec;
    policy_name_ = checkpoint_ = std::filesystem::weakly_canonical(name, ec).string();
  }
  // The choices change with the environment (AdoptEnv comes here) and the checkpoint only.
  policy_choices_ = {"mouse", "scripted", "random"};
  for (const std::string& p : shipped_policies_)
    if (std::filesystem::path(p).filename().string().rfind(env_->name() + "-", 0) == 0)
      policy_choices_.push_back(p);
  if (!checkpoint_.empty() && std::find(policy_choices_.begin(), policy_choices_.end(),
                                        checkpoint_) == policy_choices_.end())
    policy_choices_.push_back(checkpoint_);
  policy_labels_.clear();
  for (const std::string& p : policy_choices_)
    policy_labels_.push_back(std::filesystem::path(p).filename().string());
}

ViewerSession::PreparedEnv ViewerSession::PrepareEnv(const std::string& name) const {
  const EnvSpec spec = ParseEnvName(name);
  learn::ResolveFollowerPath(spec.robot, loop_.follower_path, AssetPath("policies"));
  PreparedEnv p;
  p.env = std::make_unique<Env>(spec);
  p.policy_name = policy_name_;
  if (p.policy_name == "mouse") {
    p.driver = MakeMouseDriver(p.env.get(), loop_);
    return p;
  }
  try {  // the same policy (a baseline's too), if it is this environment's
    p.driver = learn::MakeEpisodeDriver(p.env.get(), p.policy_name, nullptr, seed_, loop_);
  } catch (const Error&) {  // a checkpoint trained for another environment
    p.policy_name = "scripted";
    // A bad follower fails here again, and is the error the caller gets.
    p.driver = learn::MakeEpisodeDriver(p.env.get(), p.policy_name, nullptr, seed_, loop_);
  }
  return p;
}

void ViewerSession::AdoptEnv(PreparedEnv p) {
  DropPlan();
  driver_ = std::move(p.driver);  // the old driver first: it points at the old env
  env_ = std::move(p.env);
  AdoptPolicyName(p.policy_name);
  compare_ = {};
  sel_round_ = sel_iter_ = -1;
  ResetEpisode();
}

// ---- input ----

void ViewerSession::SetSubgoal(const Vec2& world) {
  if (policy_name_ != "mouse") SwitchPolicy("mouse");
  mouse_policy_->has_target = true;
  mouse_policy_->target = world;
  RequestPlan(true);  // the plan follows the pointer; a newer drag replaces an older request
}

void ViewerSession::BeginDrag(const Vec2& world) {
  const SemdpRunner* loop = driver_->loop();
  if (loop == nullptr) {
    error_ =
        "a " + driver_->method() + " policy picks raw actions, not subgoals: pick another to drag";
    return;
  }
  drag_.active = true;
  drag_.preview = paused_;
  drag_.had_plan = loop->has_plan();
  drag_.before = mouse_policy_->has_target ? mouse_policy_->target : loop->plan().subgoal_world;
  SetSubgoal(world);
}

void ViewerSession::DragTo(const Vec2& world) {
  if (drag_.active) SetSubgoal(world);
}

void ViewerSession::EndDrag() {
  drag_.active = false;  // a preview stays until Enter or Escape
}

std::optional<Vec2> ViewerSession::mouse_target() const {
  if (!mouse_policy_->has_target) return std::nullopt;
  return mouse_policy_->target;
}

bool ViewerSession::Key(ViewerKey key) {
  switch (key) {
    case ViewerKey::kPause:
      paused_ = !paused_;
      return true;
    case ViewerKey::kStepEnv:
      ++queued_steps_;  // taken by Update once no plan is pending
      return true;
    case ViewerKey::kStepHigh:
      queued_steps_ += loop_.env_steps_per_high_step;
      return true;
    case ViewerKey::kReset:
      ResetEpisode();
      return true;
    case ViewerKey::kCommit:
      drag_.preview = false;  // the next step follows the what-if
      return true;
    case ViewerKey::kCancel:
      if (drag_.preview) {  // back to the subgoal before the drag, same state
        mouse_policy_->target = drag_.before;
        const bool had_plan = drag_.had_plan;
        drag_ = SubgoalDrag();
        if (had_plan) RequestPlan(true);
      }
      return true;
    default:
      return false;
  }
}

void ViewerSession::SetLoop(const LoopSettings& loop) {
  LoopSettings next = loop;
  next.load_follower = learn::LoadLearnedFollower;
  // Throws for a bad follower: nothing changed. A baseline keeps them for the next SE-MDP
  // policy, whose loop checks them when it is built.
  SemdpRunner* runner = driver_->loop();
  if (runner != nullptr) runner->set_settings(next);
  if (next.follower_path != loop_.follower_path) follower_pinned_ = true;
  loop_ = std::move(next);
  if (runner != nullptr && (runner->has_plan() || pending_id_ != 0)) RequestPlan(false);
}

void ViewerSession::Set(const std::string& name, const std::string& value) {
  // Counts and indices: integers within hard limits, checked before anything is sized by them.
  auto integer = [&](long long lo, long long hi) {
    const long long v = cli::ParseInt(value, name);
    if (v < lo || v > hi)
      ThrowBadInput(name + ": " + std::to_string(v) + " is outside " + std::to_string(lo) + ".." +
                    std::to_string(hi));
    return static_cast<int>(v);
  };
  if (const LoopControl* c = FindLoopControl(name)) {  // the loop's settings: one table
    LoopSettings next = loop_;
    SetLoopControl(*c,
                   c->integer ? static_cast<double>(cli::ParseInt(value, name))
                              : cli::ParseDouble(value, name, false),
                   &next);
    SetLoop(next);
  } else if (name == "solver") {
    LoopSettings next = loop_;
    next.solver = ParseSolverName(value);
    SetLoop(next);
  } else if (name == "speed") {
    speed_ = integer(1, 1000);
  } else if (name == "cancel") {
    CancelPlan();
  } else if (name == "policy") {
    SwitchPolicy(value);
  } else if (name == "round" || name == "iterate") {
    (name == "round" ? sel_round_ : sel_iter_) = integer(0, 1000000);
  } else if (name == "scrub") {
    ScrubTo(integer(0, 1000000));
  } else if (name == "compare") {
    CompareSolvers();
  } else if (name == "at_end") {
    at_end_ = ParseAtEpisodeEnd(value);
  } else {
    ThrowBadInput("unknown control '" + name + "'");
  }
}

// ---- frame ----

void ViewerSession::Update(bool advance) {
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
      if (!paused_at_end_ && PausesAt(at_end_, episode_end())) {
        paused_ = paused_at_end_ = true;  // on the last step; Space goes on to the next seed
        break;
      }
      ++seed_;
      ResetEpisode();
      break;
    }
    if (const SemdpRunner* loop = driver_->loop(); loop != nullptr && loop->NeedsPlan()) {
      RequestPlan(true, false);
      PollPlan();  // an lm plan is often done at once: no frame lost
      if (pending_id_ != 0) break;
    }
    StepOnce();
    if (!running) --queued_steps_;
  }
  PollPlan();  // show a plan finished meanwhile in this frame
}

void ViewerSession::StepOnce() {
  driver_->Step();
  driver_->Record();
}

void ViewerSession::ScrubTo(int step) {
  if (driver_->recorded_steps() == 0) return;
  step = std::clamp(step, 0, driver_->recorded_steps() - 1);
  paused_ = true;
  DropPlan();
  queued_steps_ = 0;
  driver_->RestoreRecorded(step);
  // At the last step going on starts the next seed; from before it, the end pauses again.
  paused_at_end_ = env_->done();
}

Json ViewerSession::FrameLog() const {
  Json j = Json::Object();
  j.Set("sim_step", env_->step_count())
      .Set("paused", paused_ || drag_.preview)
      .Set("planning", pending_id_ != 0);
  if (const EpisodeEnd end = episode_end(); end != EpisodeEnd::kNotEnded)
    j.Set("episode_end", EpisodeEndName(end));
  j.Set("method", driver_->method());  // what chose the actions, as in a sidecar
  const SemdpRunner* loop = driver_->loop();
  if (loop != nullptr && loop->has_plan()) {
    const PlanResult& p = loop->plan();
    j.Set("subgoal_world", Json(std::vector<double>{p.subgoal_world.x(), p.subgoal_world.y()}))
        .Set("eps", loop->problem().eps_m)
        .Set("lambda", p.lambda)
        .Set("min_clearance", p.clearance.min_m)
        .Set("feasible", p.feasible)
        .Set("solver", p.trace.solver)
        .Set("plan_ms", p.trace.ms_total)
        .Set("plan_stopped", p.trace.stopped);
  }
  j.Set("plans", loop != nullptr ? loop->plans() : 0);
  const Point2 r = env_->robot_xy();
  j.Set("robot_xy", Json(std::vector<double>{r.x, r.y}))
      .Set("episode_reward", driver_->episode_reward());
  if (mouse_policy_->has_target)
    j.Set("mouse_target",
          Json(std::vector<double>{mouse_policy_->target.x(), mouse_policy_->target.y()}));
  return j;
}

}  // namespace semdp::ui
