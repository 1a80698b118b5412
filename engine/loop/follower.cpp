#include "engine/loop/follower.h"

#include <algorithm>
#include <filesystem>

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

// The driving frame of a wheeled robot: x the way it drives forward, y to its left. The Point
// drives along its body's x axis; Safety Gym's Car along its body's -y axis (its wheels turn
// about the body's x axis), so its driving frame is the body frame turned by -90 degrees.
Vec2 BodyToDrive(Robot robot, const Vec2& body) {
  if (robot == Robot::kCar) return {-body.y(), body.x()};
  return body;
}

// The robot's velocity in its driving frame, m/s.
Vec2 DriveVelocity(const Env& env) {
  mjtNum vel[6];
  // XBODY: the body frame (mjOBJ_BODY would give the inertial frame, whose axes can turn).
  mj_objectVelocity(env.model(), env.data(), mjOBJ_XBODY, env.robot_body(), vel, 1);
  return BodyToDrive(env.spec().robot, {vel[3], vel[4]});
}

// A speed servo: cruise while the tracking point runs ahead along the plan; at the plan's last
// waypoint the desired speed shrinks with the distance so the robot brakes and stops. It falls
// off with the heading error so the robot turns before it drives.
void HeadingAndSpeed(const Env& env, const TrackingTarget& t, const FollowerGains& g,
                     double* forward, double* turn) {
  const Vec2 e = BodyToDrive(env.spec().robot, TargetEgo(env, t.world));
  const double heading_err = std::atan2(e.y(), e.x());
  const double cruise = t.last ? std::min(g.max_speed, g.speed_per_m * e.norm()) : g.max_speed;
  const double v_des = cruise * std::max(0.0, std::cos(heading_err));
  *forward = Clip(g.speed_gain * (v_des - DriveVelocity(env).x()));
  // Close to the target a small offset is a large heading error: turning hard there only
  // makes the robot circle, so the turn fades out over the last 0.15 m.
  *turn = Clip(g.turn * heading_err * std::min(1.0, e.norm() / 0.15));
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
    // Differential drive: (1, -1) turns Safety Gym's Car left (counter-clockwise), so turning
    // left (w > 0) drives actuator 0 ("left") harder.
    const double scale = std::max(1.0, std::fabs(f) + std::fabs(w));
    return {(f + w) / scale, (f - w) / scale};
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

std::string ShippedFollowerPath(Robot robot, const std::string& policies_dir) {
  const std::string prefix = std::string(RobotName(robot)) + "-follower-";
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(policies_dir, ec)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() == ".bin" && name.rfind(prefix, 0) == 0)
      found.push_back(e.path().string());
  }
  std::sort(found.begin(), found.end());
  return found.empty() ? "" : found.front();
}

}  // namespace semdp
