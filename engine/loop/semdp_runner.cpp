#include "engine/loop/semdp_runner.h"

#include "engine/core/error.h"
#include "engine/core/files.h"
#include "engine/planner/plan_from_env.h"

namespace semdp {

const std::shared_ptr<const InstalledPlan>& NoInstalledPlan() {
  static const std::shared_ptr<const InstalledPlan> none = std::make_shared<const InstalledPlan>();
  return none;
}

SemdpRunner::SemdpRunner(Env* env, SubgoalPolicy* policy, const LoopSettings& settings)
    : env_(env), policy_(policy), tracking_(settings.tracking_min_dist_m) {
  set_settings(settings);
}

void SemdpRunner::set_settings(const LoopSettings& s) {
  if (s.env_steps_per_high_step < 1)
    ThrowBadInput("k (env steps per high-level step) must be >= 1");
  if (!planner_ || planner_->kind() != s.solver) planner_ = MakePlanner(s.solver);
  const Robot robot = env_->spec().robot;
  // The Ant has no analytic follower: its shipped one, if any (else Step() says what to do).
  const std::string path = s.follower_path.empty() && robot == Robot::kAnt
                               ? ShippedFollowerPath(robot, AssetPath("policies"))
                               : s.follower_path;
  if (path.empty()) {
    follower_ = robot == Robot::kAnt ? nullptr : MakeAnalyticFollower(robot, s.gains);
  } else if (!follower_ || path != follower_file_) {
    // Loaded only when the file changes: a checkpoint is megabytes, and the viewer calls this
    // on every slider move. A bad file throws before the current follower is replaced.
    if (!s.load_follower)
      ThrowRuntime("this loop was configured without a follower loader; cannot load " + path);
    follower_ = s.load_follower(path, robot);
  }
  follower_file_ = path;
  tracking_.set_min_dist_m(s.tracking_min_dist_m);
  settings_ = s;
}

void SemdpRunner::Reset(uint64_t seed) {
  env_->reset(seed);
  policy_->Reset(seed);
  tracking_.Reset();
  s_.has_plan = false;
  s_.path.Clear();
  s_.episode_reward = s_.episode_cost = 0;
  s_.plans = s_.steps_in_high = 0;
  s_.fresh_plan = false;
  s_.last = LoopStep{};
}

PlanProblem SemdpRunner::ProblemFromHere(PlannerSettings* settings,
                                         std::vector<ObstaclePoint>* points) const {
  PlanProblem problem = MakePlanProblem(*env_, s_.subgoal_ego, settings_.obstacles, settings_.eps_m,
                                        settings_.waypoints, points);
  *settings = settings_.planner;
  if (settings->init == InitMode::kWarm) {
    // Warm start from the previous plan, moved into the new ego frame; cold on the first plan.
    if (s_.has_plan) {
      const Point2 r = env_->robot_xy();
      for (const Vec2& w : plan().waypoints_world) {
        const Point2 e = WorldToEgo(r, env_->robot_yaw(), {w.x(), w.y()});
        problem.warm_start.emplace_back(e.x, e.y);
      }
      problem.warm_start.resize(problem.waypoints, problem.warm_start.back());
      problem.warm_start[0] = Vec2::Zero();
    } else {
      settings->init = InitMode::kCold;
    }
  }
  return problem;
}

void SemdpRunner::InstallPlan(const PlanProblem& problem, const PlanResult& plan,
                              std::vector<ObstaclePoint> points) {
  s_.installed =
      std::make_shared<const InstalledPlan>(InstalledPlan{problem, plan, std::move(points)});
  s_.has_plan = true;
  tracking_.Reset();
}

void SemdpRunner::PlanFromHere() {
  PlannerSettings ps;
  std::vector<ObstaclePoint> points;
  PlanProblem problem = ProblemFromHere(&ps, &points);
  const PlanResult plan = planner_->Plan(problem, ps);
  InstallPlan(problem, plan, std::move(points));
}

void SemdpRunner::Replan() {
  if (!s_.has_plan) return;
  PlanFromHere();
}

HighAction SemdpRunner::AskPolicy() {
  const HighAction a = policy_->Act(*env_);
  for (double v : a)
    if (!std::isfinite(v) || v < -1 || v > 1)
      ThrowBadInput("the high-level policy gave a' outside [-1, 1]");
  s_.subgoal_ego = Vec2(kSubgoalRangeM * a[0], kSubgoalRangeM * a[1]);
  return a;
}

void SemdpRunner::PlanNow() {
  // The two halves a worker-thread caller uses, with the plan made in between here.
  PlannerSettings ps;
  const PlanProblem problem = BeginPlan(&ps);
  AcceptPlan(problem, planner_->Plan(problem, ps), true);
}

PlanProblem SemdpRunner::BeginPlan(PlannerSettings* settings) {
  AskPolicy();
  return ProblemFromHere(settings, &pending_points_);
}

PlanProblem SemdpRunner::BeginReplan(PlannerSettings* settings) {
  return ProblemFromHere(settings, &pending_points_);
}

void SemdpRunner::AcceptPlan(const PlanProblem& problem, const PlanResult& plan,
                             bool new_high_step) {
  InstallPlan(problem, plan, pending_points_);
  if (!new_high_step) return;
  ++s_.plans;
  s_.steps_in_high = 0;
  s_.fresh_plan = true;
}

const LoopStep& SemdpRunner::Step() {
  if (env_->done()) ThrowBadInput("the episode has ended: reset first");
  if (!follower_)
    ThrowBadInput(env_->spec().Name() +
                  ": the Ant has no analytic follower and none is shipped in assets/policies: "
                  "pass a learned one (--follower PATH, made by semdp train-follower Ant)");
  LoopStep step;
  if (s_.fresh_plan) {
    step.planned = true;  // planned by PlanNow() for this step
    s_.fresh_plan = false;
  } else if (!s_.has_plan || s_.steps_in_high == 0) {
    PlanNow();
    s_.fresh_plan = false;
    step.planned = true;
  }
  const Point2 r = env_->robot_xy();
  step.target = tracking_.Update({r.x, r.y}, plan().waypoints_world);
  step.action = follower_->Act(*env_, step.target);
  step.env = env_->step(step.action);
  s_.episode_reward += step.env.reward;
  s_.episode_cost += step.env.cost;
  const Point2 after = env_->robot_xy();
  s_.path.Push(Vec2(after.x, after.y));
  s_.steps_in_high = (s_.steps_in_high + 1) % settings_.env_steps_per_high_step;
  s_.last = std::move(step);
  return s_.last;
}

RunnerSnapshot SemdpRunner::Snapshot() const {
  RunnerSnapshot snap{env_->save_state(), s_, policy_->SaveState()};
  snap.loop.tracking_index = tracking_.index();
  return snap;
}

void SemdpRunner::Restore(const RunnerSnapshot& snap) {
  env_->restore_state(snap.env);
  s_ = snap.loop;
  tracking_.set_index(snap.loop.tracking_index);
  policy_->RestoreState(snap.policy);
}

}  // namespace semdp
