#include "engine/loop/semdp_runner.h"

#include "engine/core/error.h"
#include "engine/learn/learned_follower.h"
#include "engine/planner/plan_from_env.h"

namespace semdp {

SemdpRunner::SemdpRunner(Env* env, SubgoalPolicy* policy, const LoopSettings& settings)
    : env_(env), policy_(policy), tracking_(settings.tracking_min_dist_m) {
  set_settings(settings);
}

void SemdpRunner::set_settings(const LoopSettings& s) {
  if (s.env_steps_per_high_step < 1)
    ThrowBadInput("k (env steps per high-level step) must be >= 1");
  if (!planner_ || planner_->kind() != s.solver) planner_ = MakePlanner(s.solver);
  follower_.reset();
  if (!s.follower_path.empty())
    follower_ = std::make_unique<learn::LearnedFollower>(s.follower_path, env_->spec().robot);
  else if (env_->spec().robot != Robot::kAnt)
    follower_ = MakeAnalyticFollower(env_->spec().robot, s.gains);
  tracking_.set_min_dist_m(s.tracking_min_dist_m);
  settings_ = s;
}

void SemdpRunner::Reset(uint64_t seed) {
  env_->reset(seed);
  policy_->Reset(seed);
  tracking_.Reset();
  has_plan_ = false;
  path_.clear();
  episode_reward_ = episode_cost_ = 0;
  plans_ = steps_in_high_ = 0;
  fresh_plan_ = false;
  plan_ms_.clear();
  last_ = LoopStep{};
}

void SemdpRunner::PlanFromHere() {
  problem_ = MakePlanProblem(*env_, subgoal_ego_, settings_.obstacles, settings_.eps_m,
                             settings_.waypoints, &points_);
  PlannerSettings ps = settings_.planner;
  if (ps.init == InitMode::kWarm) {
    // Warm start from the previous plan, moved into the new ego frame; cold on the first plan.
    if (has_plan_) {
      const Point2 r = env_->robot_xy();
      for (const Vec2& w : plan_.waypoints_world) {
        const Point2 e = WorldToEgo(r, env_->robot_yaw(), {w.x(), w.y()});
        problem_.warm_start.emplace_back(e.x, e.y);
      }
      problem_.warm_start.resize(problem_.waypoints, problem_.warm_start.back());
      problem_.warm_start[0] = Vec2::Zero();
    } else {
      ps.init = InitMode::kCold;
    }
  }
  plan_ = planner_->Plan(problem_, ps);
  has_plan_ = true;
  tracking_.Reset();
}

void SemdpRunner::Replan() {
  if (!has_plan_) return;
  PlanFromHere();
}

void SemdpRunner::PlanNow() {
  const HighAction a = policy_->Act(*env_);
  for (double v : a)
    if (!std::isfinite(v) || v < -1 || v > 1)
      ThrowBadInput("the high-level policy gave a' outside [-1, 1]");
  subgoal_ego_ = Vec2(kSubgoalRangeM * a[0], kSubgoalRangeM * a[1]);
  PlanFromHere();
  ++plans_;
  plan_ms_.push_back(plan_.trace.ms_total);
  steps_in_high_ = 0;
  fresh_plan_ = true;
}

const LoopStep& SemdpRunner::Step() {
  if (env_->done()) ThrowBadInput("the episode has ended: reset first");
  if (!follower_)
    ThrowBadInput(env_->spec().Name() +
                  ": the Ant has no analytic follower: pass a learned one (--follower PATH, made "
                  "by semdp train-follower Ant)");
  LoopStep step;
  if (fresh_plan_) {
    step.planned = true;  // planned by PlanNow() for this step
    fresh_plan_ = false;
  } else if (!has_plan_ || steps_in_high_ == 0) {
    PlanNow();
    fresh_plan_ = false;
    step.planned = true;
  }
  const Point2 r = env_->robot_xy();
  step.target = tracking_.Update({r.x, r.y}, plan_.waypoints_world);
  step.action = follower_->Act(*env_, step.target);
  step.env = env_->step(step.action);
  episode_reward_ += step.env.reward;
  episode_cost_ += step.env.cost;
  const Point2 after = env_->robot_xy();
  path_.emplace_back(after.x, after.y);
  if (static_cast<int>(path_.size()) > kPathHistorySteps) path_.pop_front();
  steps_in_high_ = (steps_in_high_ + 1) % settings_.env_steps_per_high_step;
  last_ = std::move(step);
  return last_;
}

RunnerSnapshot SemdpRunner::Snapshot() const {
  RunnerSnapshot s;
  s.env = env_->save_state();
  s.has_plan = has_plan_;
  s.problem = problem_;
  s.plan = plan_;
  s.points = points_;
  s.subgoal_ego = subgoal_ego_;
  s.last = last_;
  s.path = path_;
  s.episode_reward = episode_reward_;
  s.episode_cost = episode_cost_;
  s.plans = plans_;
  s.steps_in_high = steps_in_high_;
  s.tracking_index = tracking_.index();
  s.fresh_plan = fresh_plan_;
  s.plan_ms = plan_ms_;
  return s;
}

void SemdpRunner::Restore(const RunnerSnapshot& s) {
  env_->restore_state(s.env);
  has_plan_ = s.has_plan;
  problem_ = s.problem;
  plan_ = s.plan;
  points_ = s.points;
  subgoal_ego_ = s.subgoal_ego;
  last_ = s.last;
  path_ = s.path;
  episode_reward_ = s.episode_reward;
  episode_cost_ = s.episode_cost;
  plans_ = s.plans;
  steps_in_high_ = s.steps_in_high;
  tracking_.set_index(s.tracking_index);
  fresh_plan_ = s.fresh_plan;
  plan_ms_ = s.plan_ms;
}

}  // namespace semdp
