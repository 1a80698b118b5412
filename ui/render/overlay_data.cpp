#include "ui/render/overlay_data.h"

#include "engine/planner/least_squares.h"
#include "engine/planner/plan_from_env.h"

namespace semdp::ui {
namespace {

Vec2 ToWorld(const PlanProblem& p, const Vec2& ego) {
  const Point2 w =
      EgoToWorld({p.start_world.x_m, p.start_world.y_m}, p.start_world.yaw_rad, {ego.x(), ego.y()});
  return {w.x, w.y};
}

}  // namespace

std::vector<Vec2> EgoPathToWorld(const PlanProblem& problem, const std::vector<Vec2>& ego) {
  std::vector<Vec2> out;
  for (const Vec2& e : ego) out.push_back(ToWorld(problem, e));
  return out;
}

OverlayData OverlayDataFromEnv(const Env& env, const std::string& policy_name) {
  OverlayData d;
  const Point2 r = env.robot_xy();
  d.robot_world = {r.x, r.y};
  d.robot_yaw_rad = env.robot_yaw();
  for (ObjectType t : env.config().lidar_types) d.lidar.push_back({t, env.lidar(t)});
  d.env_name = env.name();
  d.policy_name = policy_name;
  d.has_loop = false;
  d.solver_name = "none";
  d.follower_name = "none";
  d.step = env.step_count();
  return d;
}

OverlayData OverlayDataFrom(const EpisodeDriver& driver) {
  if (const SemdpRunner* loop = driver.loop()) return OverlayDataFrom(*loop, driver.label());
  OverlayData d = OverlayDataFromEnv(driver.env(), driver.label());
  d.solver_name = "raw actions, no safety layer";
  d.episode_reward = driver.episode_reward();
  d.episode_cost = driver.episode_cost();
  d.path_world.assign(driver.path().begin(), driver.path().end());
  d.episode_end = EpisodeEndOf(driver.last_result());
  return d;
}

OverlayData OverlayDataFrom(const SemdpRunner& runner, const std::string& policy_name) {
  const Env& env = runner.env();
  OverlayData d = OverlayDataFromEnv(env, policy_name);
  d.has_loop = true;
  d.eps_m = runner.settings().eps_m;
  d.solver_name = SolverName(runner.settings().solver);
  d.follower_name = runner.follower_name();
  d.episode_reward = runner.episode_reward();
  d.episode_cost = runner.episode_cost();
  d.path_world.assign(runner.path().begin(), runner.path().end());
  d.episode_end = EpisodeEndOf(runner.last_step().env);
  if (!runner.has_plan()) return d;

  const PlanProblem& problem = runner.problem();
  const PlanResult& plan = runner.plan();
  d.has_plan = true;
  for (const ObstaclePoint& o : runner.obstacle_points())
    d.obstacles.push_back({ToWorld(problem, o.ego), o.alias});
  d.eps_m = problem.eps_m;
  d.subgoal_world = plan.subgoal_world;
  d.waypoints_world = plan.waypoints_world;
  for (const Vec2& w : plan.waypoints_ego) {
    bool bad = false;
    for (const Vec2& o : problem.obstacles)
      bad = bad || (w - o).norm() < problem.eps_m - kFeasibilityToleranceM;
    d.waypoint_violates.push_back(bad);
  }
  for (const PlanRound& round : plan.trace.rounds) {
    GhostPlan g;
    g.lambda = round.lambda;
    g.feasible = round.feasible;
    for (const Vec2& w : round.waypoints) g.waypoints_world.push_back(ToWorld(problem, w));
    d.rounds.push_back(std::move(g));
  }
  const LoopStep& last = runner.last_step();
  d.has_target = !last.action.empty();
  d.target_world = last.target.world;
  d.plan_lambda = plan.lambda;
  d.plan_rounds = static_cast<int>(plan.trace.rounds.size());
  d.plan_ms = plan.trace.ms_total;
  d.min_clearance_m = plan.clearance.min_m;
  d.plan_feasible = plan.feasible;
  return d;
}

}  // namespace semdp::ui
