#include "engine/loop/follower.h"

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"

namespace semdp {
namespace {

double Clip(double v) {
  return std::clamp(v, -1.0, 1.0);
}

class MassFollower : public Follower {
 public:
  explicit MassFollower(const FollowerGains& g) : g_(g) {}
  std::string name() const override { return "mass-proportional"; }
  std::vector<double> Act(const Env& env, const TrackingTarget& t) override {
    const Vec2 e = TargetEgo(env, t.world) * (t.last ? g_.mass_last : g_.mass_far);
    return {Clip(e.x()), Clip(e.y())};
  }

 private:
  FollowerGains g_;
};

// Speed falls off with the heading error so the robot turns on the spot before driving.
void HeadingAndSpeed(const Env& env, const TrackingTarget& t, const FollowerGains& g,
                     double* forward, double* turn) {
  const Vec2 e = TargetEgo(env, t.world);
  const double heading_err = std::atan2(e.y(), e.x());
  *forward = Clip(g.speed * e.norm() * std::max(0.0, std::cos(heading_err)));
  *turn = Clip(g.turn * heading_err);
}

class PointFollower : public Follower {  // actuators: forward force, yaw-rate servo
 public:
  explicit PointFollower(const FollowerGains& g) : g_(g) {}
  std::string name() const override { return "point-analytic"; }
  std::vector<double> Act(const Env& env, const TrackingTarget& t) override {
    double f, w;
    HeadingAndSpeed(env, t, g_, &f, &w);
    return {f, w};
  }

 private:
  FollowerGains g_;
};

class CarFollower : public Follower {  // actuators: left and right wheel torque
 public:
  explicit CarFollower(const FollowerGains& g) : g_(g) {}
  std::string name() const override { return "car-analytic"; }
  std::vector<double> Act(const Env& env, const TrackingTarget& t) override {
    double f, w;
    HeadingAndSpeed(env, t, g_, &f, &w);
    // Differential drive: turning left (w > 0) spins the right wheel faster.
    const double scale = std::max(1.0, std::fabs(f) + std::fabs(w));
    return {(f - w) / scale, (f + w) / scale};
  }

 private:
  FollowerGains g_;
};

}  // namespace

Vec2 TargetEgo(const Env& env, const Vec2& target_world) {
  const Point2 r = env.robot_xy();
  const Point2 e = WorldToEgo(r, env.robot_yaw(), {target_world.x(), target_world.y()});
  return {e.x, e.y};
}

std::unique_ptr<Follower> MakeAnalyticFollower(Robot robot, const FollowerGains& gains) {
  switch (robot) {
    case Robot::kMass:
      return std::make_unique<MassFollower>(gains);
    case Robot::kPoint:
      return std::make_unique<PointFollower>(gains);
    case Robot::kCar:
      return std::make_unique<CarFollower>(gains);
    default:
      ThrowBadInput("the Ant has no analytic follower: it needs a learned one (not shipped yet)");
  }
}

}  // namespace semdp
