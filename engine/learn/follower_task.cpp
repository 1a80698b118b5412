#include "engine/learn/follower_task.h"

#include <cmath>

#include "engine/core/error.h"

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

FollowerTask::FollowerTask(Robot robot, double flip_penalty)
    : robot_(robot), flip_penalty_(flip_penalty) {
  EnvSpec spec;
  spec.robot = robot;
  spec.task = Task::kGoal;
  spec.level = 0;
  env_ = std::make_unique<Env>(spec);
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

std::vector<double> FollowerTask::Reset(uint64_t seed) {
  env_->reset(seed);
  rng_ = Rng(seed ^ 0xf011ULL);
  NewTarget();
  return FollowerInput(*env_, target_);
}

FollowerTask::StepOut FollowerTask::Step(const std::vector<double>& action) {
  const StepResult s = env_->step(action);
  StepOut out;
  const double d = Distance();
  out.reward = last_dist_ - d;
  last_dist_ = d;
  if (d < kFollowerReachM) {
    out.reward += 1.0;
    out.reached = true;
    NewTarget();
  }
  out.done = s.done;
  out.flipped = s.info.flipped;
  if (out.flipped) out.reward -= flip_penalty_;
  out.obs = FollowerInput(*env_, target_);
  return out;
}

}  // namespace semdp::learn
