#include "engine/planner/planner.h"

#include <cmath>

#include "engine/core/error.h"
#include "engine/planner/ipopt_planner.h"
#include "engine/planner/lm_planner.h"

namespace semdp {

const char* SolverName(SolverKind kind) {
  return kind == SolverKind::kLm ? "lm" : "ipopt";
}

SolverKind ParseSolverName(const std::string& name) {
  if (name == "lm") return SolverKind::kLm;
  if (name == "ipopt") return SolverKind::kIpopt;
  ThrowBadInput("unknown solver '" + name + "' (valid: lm, ipopt)");
}

std::unique_ptr<Planner> MakePlanner(SolverKind kind) {
  if (kind == SolverKind::kLm) return std::make_unique<LmPlanner>();
  return std::make_unique<IpoptPlanner>();
}

void FillWorldFrame(const PlanProblem& p, PlanResult* r) {
  const double c = std::cos(p.start_world.yaw_rad), s = std::sin(p.start_world.yaw_rad);
  const Vec2 origin(p.start_world.x_m, p.start_world.y_m);
  auto to_world = [&](const Vec2& e) {
    return Vec2(origin.x() + c * e.x() - s * e.y(), origin.y() + s * e.x() + c * e.y());
  };
  r->waypoints_world.clear();
  for (const Vec2& w : r->waypoints_ego) r->waypoints_world.push_back(to_world(w));
  r->subgoal_world = to_world(p.subgoal);
  r->obstacles_world.clear();
  for (const Vec2& o : p.obstacles) r->obstacles_world.push_back(to_world(o));
}

std::vector<Vec2> InitialWaypoints(const PlanProblem& p, InitMode mode) {
  const int n = p.waypoints;
  std::vector<Vec2> w(n, Vec2::Zero());
  if (mode == InitMode::kStraight) {
    for (int i = 0; i < n; ++i) w[i] = p.subgoal * (static_cast<double>(i) / (n - 1));
  } else if (mode == InitMode::kWarm) {
    w = p.warm_start;
    w[0] = Vec2::Zero();  // the plan always starts at the robot
  }
  return w;
}

}  // namespace semdp
