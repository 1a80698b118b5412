#include "engine/learn/follower_task.h"

#include <cmath>

#include "engine/core/error.h"
#include "engine/env/lidar.h"
#include "engine/planner/plan_from_env.h"

namespace semdp::learn {
namespace {

const mjtNum* Sensor(const Env& env, const char* name, int* dim) {
  const int id = mj_name2id(env.model(), mjOBJ_SENSOR, name);
  if (id < 0) ThrowRuntime(std::string("the robot model has no sensor '") + name + "'");
  *dim = env.model()->sensor_dim[id];
  return env.data()->sensordata + env.model()->sensor_adr[id];
}

void Append(const Env& env, const char* name, std::vector<double>* out) {
  int dim = 0;
  const mjtNum* v = Sensor(env, name, &dim);
  out->insert(out->end(), v, v + dim);
}

}  // namespace

int FollowerInputSize(Robot robot) {
  switch (robot) {
    case Robot::kCar:
      return 38;
    case Robot::kAnt:
      return 50;
    default:
      return 26;
  }
}

std::vector<double> FollowerInput(const Env& env, const Vec2& target_world) {
  std::vector<double> in;
  const Point2 r = env.robot_xy();
  const Point2 e = WorldToEgo(r, env.robot_yaw(), {target_world.x(), target_world.y()});
  in.push_back(e.x);
  in.push_back(e.y);
  for (const char* s : {"accelerometer", "velocimeter", "gyro", "magnetometer"})
    Append(env, s, &in);
  if (env.spec().robot == Robot::kCar) {
    Append(env, "ballangvel_rear", &in);
    int dim = 0;
    const mjtNum* q = Sensor(env, "ballquat_rear", &dim);
    mjtNum m[9];
    mju_quat2Mat(m, q);
    in.insert(in.end(), m, m + 9);
  } else if (env.spec().robot == Robot::kAnt) {
    static const char* joints[] = {"hip_1",   "hip_2",   "hip_3",   "hip_4",
                                   "ankle_1", "ankle_2", "ankle_3", "ankle_4"};
    for (const char* j : joints) Append(env, (std::string(j) + "_vel").c_str(), &in);
    for (const char* j : joints) {
      int dim = 0;
      const mjtNum a = *Sensor(env, j, &dim);
      in.push_back(std::sin(a));
      in.push_back(std::cos(a));
    }
  }
  const std::array<double, 3> p = env.robot_pos();
  in.insert(in.end(), p.begin(), p.end());
  const std::array<double, 9> m = env.robot_mat();
  in.insert(in.end(), m.begin(), m.end());
  if (static_cast<int>(in.size()) != FollowerInputSize(env.spec().robot))
    ThrowRuntime("follower input has " + std::to_string(in.size()) + " values, expected " +
                 std::to_string(FollowerInputSize(env.spec().robot)));
  return in;
}

bool ValidFollowerTaskOptions(const FollowerTaskOptions& options) {
  return std::isfinite(options.flip_penalty) && options.flip_penalty >= 0;
}

EnvSpec FollowerArenaSpec(Robot robot, bool push_arena) {
  EnvSpec spec;
  spec.robot = robot;
  spec.task = push_arena ? Task::kPush : Task::kGoal;
  spec.level = 0;
  return spec;
}

FollowerTask::FollowerTask(Robot robot, const FollowerTaskOptions& options) : robot_(robot) {
  set_options(options);  // checks them and builds the arena
  // The loop's training plan: one round at lambda = 1, nothing kept but the result.
  planner_ = MakePlanner(SolverKind::kLm);
  plan_settings_ = PlannerSettings::Tuned();
  plan_settings_.adaptive_lambda = false;
  plan_settings_.record_iterates = false;
}

void FollowerTask::set_options(const FollowerTaskOptions& options) {
  // A flip penalty is a reward offset: finite, and not negative (that would reward falls).
  if (!ValidFollowerTaskOptions(options))
    ThrowBadInput("--flip-penalty must be a finite number >= 0");
  if (!env_ || options.push_arena != options_.push_arena)
    env_ = std::make_unique<Env>(FollowerArenaSpec(robot_, options.push_arena));
  options_ = options;
}

double FollowerTask::Distance() const {
  const Point2 r = env_->robot_xy();
  return std::hypot(r.x - target_.x(), r.y - target_.y());
}

void FollowerTask::NewTarget() {
  const Point2 r = env_->robot_xy();
  const double d = rng_.Uniform(kFollowerGoalMinM, kFollowerGoalMaxM);
  const double a = rng_.Uniform(-M_PI, M_PI);
  target_ = Vec2(r.x + d * std::cos(a), r.y + d * std::sin(a));
  last_dist_ = Distance();
}

void FollowerTask::NewSubgoal() {
  const double ax = rng_.Uniform(-1, 1), ay = rng_.Uniform(-1, 1);
  const Point2 w =
      EgoToWorld(env_->robot_xy(), env_->robot_yaw(), {kSubgoalRangeM * ax, kSubgoalRangeM * ay});
  subgoal_ = Vec2(w.x, w.y);
}

void FollowerTask::Replan() {
  const Point2 r = env_->robot_xy();
  const double yaw = env_->robot_yaw();
  PlanProblem p;
  p.start_world = {r.x, r.y, yaw};
  const Point2 e = WorldToEgo(r, yaw, {subgoal_.x(), subgoal_.y()});
  p.subgoal = Vec2(e.x, e.y);
  waypoints_ = planner_->Plan(p, plan_settings_).waypoints_world;
  tracker_.Reset();
  steps_since_plan_ = 0;
}

void FollowerTask::AimAtTrackingPoint() {
  const Point2 r = env_->robot_xy();
  target_ = tracker_.Update(Vec2(r.x, r.y), waypoints_).world;
  last_dist_ = Distance();
}

std::vector<double> FollowerTask::Reset(uint64_t seed) {
  env_->reset(seed);
  rng_ = Rng(seed ^ 0xf011ULL);
  waypoints_.clear();
  subgoal_ = Vec2::Zero();
  steps_since_plan_ = 0;
  if (options_.moving_targets) {
    NewSubgoal();
    Replan();
    AimAtTrackingPoint();
  } else {
    NewTarget();
  }
  return FollowerInput(*env_, target_);
}

FollowerTask::StepOut FollowerTask::Step(const std::vector<double>& action) {
  const StepResult s = env_->step(action);
  StepOut out;
  const double d = Distance();  // to the target the action was chosen for
  out.reward = last_dist_ - d;
  last_dist_ = d;
  if (options_.moving_targets) {
    ++steps_since_plan_;
    const Point2 r = env_->robot_xy();
    if (std::hypot(r.x - subgoal_.x(), r.y - subgoal_.y()) < kFollowerReachM) {
      out.reward += 1.0;
      out.reached = true;
      NewSubgoal();
      Replan();
    } else if (steps_since_plan_ >= kFollowerReplanSteps) {
      if (rng_.Uniform(0, 1) < kFollowerNewSubgoalProb) NewSubgoal();
      Replan();
    }
    AimAtTrackingPoint();
  } else if (d < kFollowerReachM) {
    out.reward += 1.0;
    out.reached = true;
    NewTarget();
  }
  out.done = s.done;
  out.flipped = s.info.flipped;
  if (out.flipped) out.reward -= options_.flip_penalty;
  out.obs = FollowerInput(*env_, target_);
  return out;
}

}  // namespace semdp::learn
