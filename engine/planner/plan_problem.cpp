#include "engine/planner/plan_problem.h"

#include "engine/core/clock.h"

#include <cmath>

#include "engine/core/error.h"

namespace semdp {
namespace {

bool Finite(const Vec2& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y());
}

}  // namespace

const char* InitModeName(InitMode mode) {
  switch (mode) {
    case InitMode::kCold:
      return "cold";
    case InitMode::kStraight:
      return "straight";
    case InitMode::kWarm:
      return "warm";
  }
  return "?";
}

InitMode ParseInitMode(const std::string& name) {
  if (name == "cold") return InitMode::kCold;
  if (name == "straight") return InitMode::kStraight;
  if (name == "warm") return InitMode::kWarm;
  ThrowBadInput("unknown init mode '" + name + "' (valid: cold, straight, warm)");
}

PlannerSettings PlannerSettings::Paper() {
  PlannerSettings s;
  s.hinge_margin_m = 0.01;
  s.max_iterations = 10;
  s.init = InitMode::kCold;
  s.chain_rounds = false;
  s.preset_name = "paper";
  return s;
}

PlannerSettings PlannerSettings::Tuned() {
  PlannerSettings s;
  s.preset_name = "tuned";
  return s;
}

void ValidatePlanInput(const PlanProblem& p, const PlannerSettings& s) {
  if (!Finite(p.subgoal)) ThrowBadInput("the subgoal is not finite");
  for (size_t i = 0; i < p.obstacles.size(); ++i)
    if (!Finite(p.obstacles[i]))
      ThrowBadInput("obstacle point " + std::to_string(i) + " is not finite");
  if (!std::isfinite(p.start_world.x_m) || !std::isfinite(p.start_world.y_m) ||
      !std::isfinite(p.start_world.yaw_rad))
    ThrowBadInput("the start pose is not finite");
  if (p.waypoints < 2)
    ThrowBadInput("the plan needs at least 2 waypoints, got " + std::to_string(p.waypoints));
  if (p.waypoints > kMaxWaypoints)
    ThrowBadInput("the plan takes at most " + std::to_string(kMaxWaypoints) + " waypoints, got " +
                  std::to_string(p.waypoints));
  if (p.obstacles.size() > kMaxObstaclePoints)
    ThrowBadInput("the plan takes at most " + std::to_string(kMaxObstaclePoints) +
                  " obstacle points, got " + std::to_string(p.obstacles.size()));
  if (!(p.eps_m > 0) || !std::isfinite(p.eps_m))
    ThrowBadInput("eps' must be a positive distance, got " + std::to_string(p.eps_m));
  if (!(p.horizon_s > 0) || !std::isfinite(p.horizon_s))
    ThrowBadInput("the horizon must be positive");
  if (s.init == InitMode::kWarm) {
    if (static_cast<int>(p.warm_start.size()) != p.waypoints)
      ThrowBadInput("warm start has " + std::to_string(p.warm_start.size()) +
                    " waypoints, the plan " + std::to_string(p.waypoints));
    for (const Vec2& w : p.warm_start)
      if (!Finite(w)) ThrowBadInput("the warm start is not finite");
  }
  if (!(s.time_limit_s >= 0) || !std::isfinite(s.time_limit_s))
    ThrowBadInput("the time limit must be a non-negative number of seconds");
  if (!(s.lambda0 > 0) || !std::isfinite(s.lambda0))
    ThrowBadInput("lambda0 must be positive, got " + std::to_string(s.lambda0));
  if (!(s.lambda_max >= s.lambda0) || !std::isfinite(s.lambda_max))
    ThrowBadInput("lambda_max (" + std::to_string(s.lambda_max) + ") must be at least lambda0 (" +
                  std::to_string(s.lambda0) + ")");
  if (!(s.escalation > 1) || !std::isfinite(s.escalation))
    ThrowBadInput("the escalation factor must be above 1, got " + std::to_string(s.escalation));
  if (s.max_iterations < 1) ThrowBadInput("the planner needs at least 1 iteration");
  if (s.max_iterations > kMaxPlannerIterations)
    ThrowBadInput("the planner takes at most " + std::to_string(kMaxPlannerIterations) +
                  " iterations per round, got " + std::to_string(s.max_iterations));
  if (!(s.hinge_margin_m >= 0) || !std::isfinite(s.hinge_margin_m))
    ThrowBadInput("the hinge margin must be >= 0");
  if (!(s.damping >= 0) || !std::isfinite(s.damping)) ThrowBadInput("the damping must be >= 0");
}

std::string StopReason(const PlannerSettings& s, double t_start_s) {
  if (s.should_stop && s.should_stop()) return "cancelled";
  if (s.time_limit_s > 0 && NowSeconds() - t_start_s > s.time_limit_s) return "time limit";
  return "";
}

}  // namespace semdp
