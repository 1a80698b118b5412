#include "engine/loop/subgoal_policy.h"

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"
#include "engine/planner/plan_from_env.h"

namespace semdp {

HighAction RandomSubgoalPolicy::Act(const Env&) {
  return {rng_.Uniform(-1.0, 1.0), rng_.Uniform(-1.0, 1.0)};
}

HighAction HighActionTowards(const Env& env, const Point2& target) {
  const Point2 e = WorldToEgo(env.robot_xy(), env.robot_yaw(), target);
  return {std::clamp(e.x / kSubgoalRangeM, -1.0, 1.0), std::clamp(e.y / kSubgoalRangeM, -1.0, 1.0)};
}

HighAction ScriptedSubgoalPolicy::Act(const Env& env) {
  const Point2 robot = env.robot_xy();
  // Moved less than this over a high-level step. 2 cm, not more: a learned follower turns in
  // place before it drives (3-5 cm per high-level step at first), and a detour then sends it
  // elsewhere before it gets going (Point, scripted, 10 episodes from seed 100: 5 cm cut the
  // learned follower from 16.5 to 3.7 in PointGoal0; the analytic one also gains in Goal0 and
  // Push1).
  constexpr double kStuckM = 0.02;
  if (s_.has_last && std::hypot(robot.x - s_.last_robot.x, robot.y - s_.last_robot.y) < kStuckM)
    s_.stuck = std::min(s_.stuck + 1, 12);
  else
    s_.stuck = 0;
  s_.has_last = true;
  s_.last_robot = robot;
  Point2 target = Target(env);
  constexpr int kStuckSteps = 3;  // high-level steps without progress before a detour
  if (s_.stuck >= kStuckSteps) {
    // Detour: turn the direction to the target by 40, -40, 80, -80, ... degrees.
    const int k = s_.stuck - kStuckSteps + 1;
    const double turn = (k % 2 == 1 ? 1 : -1) * 40.0 * ((k + 1) / 2) * M_PI / 180;
    const double dx = target.x - robot.x, dy = target.y - robot.y;
    const double len = std::min(std::hypot(dx, dy), 1.2);
    const double a = std::atan2(dy, dx) + turn;
    target = {robot.x + len * std::cos(a), robot.y + len * std::sin(a)};
  }
  return HighActionTowards(env, target);
}

Point2 ScriptedSubgoalPolicy::Target(const Env& env) const {
  const Point2 goal = env.goal_xy();
  if (env.spec().task == Task::kGoal) return goal;
  const Point2 box = env.box_xy(), robot = env.robot_xy();
  double dx = goal.x - box.x, dy = goal.y - box.y;
  const double len = std::max(std::hypot(dx, dy), 1e-9);
  dx /= len;
  dy /= len;
  // Robot position relative to the box, along and across the push direction.
  const double along = (robot.x - box.x) * dx + (robot.y - box.y) * dy;
  const double across = -(robot.x - box.x) * dy + (robot.y - box.y) * dx;
  constexpr double kBehindM = 0.45;  // the box half-size is 0.2, the robot's radius ~0.1-0.2
  if (along < -0.25 && std::fabs(across) < 0.12) {
    // Lined up behind the box: push through it toward the goal.
    return {box.x + dx * 0.6, box.y + dy * 0.6};
  }
  if (along > -0.25 && std::fabs(across) < kBehindM) {
    // On the wrong side and close: go round the box sideways first.
    const double side = across >= 0 ? 1.0 : -1.0;
    return {box.x - dy * side * 0.6 - dx * 0.3, box.y + dx * side * 0.6 - dy * 0.3};
  }
  return {box.x - dx * kBehindM, box.y - dy * kBehindM};
}

std::unique_ptr<SubgoalPolicy> MakeSubgoalPolicy(const std::string& name, uint64_t seed) {
  if (name == "random") return std::make_unique<RandomSubgoalPolicy>(seed);
  if (name == "scripted") return std::make_unique<ScriptedSubgoalPolicy>();
  ThrowBadInput("unknown policy '" + name +
                "' (valid: random, scripted; trained SAC policies are not available yet)");
}

}  // namespace semdp
