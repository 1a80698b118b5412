// `semdp plan`: one plan from an environment state, with its lambda rounds.
#include <cmath>
#include <cstdio>

#include "app/cli/cli.h"
#include "app/cli/plan_options.h"
#include "app/commands.h"
#include "engine/core/error.h"
#include "engine/core/json.h"
#include "engine/env/env.h"
#include "engine/planner/plan_from_env.h"
#include "engine/planner/planner.h"

namespace semdp::app {
namespace {

Json Points(const std::vector<Vec2>& pts) {
  Json a = Json::Array();
  for (const Vec2& p : pts) a.Push(Json(std::vector<double>{p.x(), p.y()}));
  return a;
}

}  // namespace

int RunPlan(const Args& args) {
  std::vector<cli::Option> options = {
      {"seed", "S", "reset seed", "0"},
      {"steps", "N", "env steps (zero action) before planning (0..1000000)", "0"},
      {"subgoal", "X,Y", "subgoal in the robot's ego frame, each within [-2, 2] m", ""},
      {"json", "", "print one JSON object", ""}};
  const std::vector<cli::Option> planner_options = PlannerOptions();
  options.insert(options.end() - 1, planner_options.begin(), planner_options.end());
  cli::Command cmd("plan",
                   "Plan once from the state after reset (and N steps): waypoints that keep eps'\n"
                   "from every obstacle point, with every lambda round of the solve.",
                   {"ENV"}, options);
  if (!cmd.Parse(args)) return 0;
  const EnvSpec spec = ParseEnvName(cmd.Positional(0));
  if (!cmd.Has("subgoal")) ThrowBadInput("--subgoal X,Y is required");
  const std::vector<double> sg = cmd.GetDoubles("subgoal");
  if (sg.size() != 2) ThrowBadInput("--subgoal takes two numbers X,Y");
  for (double v : sg) {
    if (!std::isfinite(v)) ThrowBadInput("--subgoal: values must be finite");
    if (std::fabs(v) > kSubgoalRangeM)
      ThrowBadInput("--subgoal: " + FormatNumber(v) + " is outside the policy's range [-2, 2]");
  }
  const LoopSettings choice = ParsePlannerOptions(cmd);
  const int steps = cmd.GetInt("steps", 0, 1000000);

  Env env(spec);
  env.reset(static_cast<uint64_t>(cmd.GetInt64("seed", 0)));
  const std::vector<double> zero(env.action_dim(), 0.0);
  for (int i = 0; i < steps && !env.done(); ++i) env.step(zero);

  const PlanProblem problem =
      MakePlanProblem(env, Vec2(sg[0], sg[1]), choice.obstacles, choice.eps_m, choice.waypoints);
  std::unique_ptr<Planner> planner = MakePlanner(choice.solver);
  const PlanResult result = planner->Plan(problem, choice.planner);

  if (cmd.Has("json")) {
    Json rounds = Json::Array();
    for (const PlanRound& r : result.trace.rounds) {
      Json jr = Json::Object();
      jr.Set("lambda", r.lambda)
          .Set("iterations", r.iterations)
          .Set("min_clearance", r.clearance.min_m)
          .Set("feasible", r.feasible)
          .Set("ms", r.ms);
      if (choice.solver == SolverKind::kIpopt)
        jr.Set("status", r.ipopt_status)
            .Set("screening_passes", r.ipopt_passes)
            .Set("constraints", r.ipopt_constraints);
      rounds.Push(jr);
    }
    Json out = Json::Object();
    out.Set("env", spec.Name())
        .Set("solver", SolverName(choice.solver))
        .Set("preset", result.trace.preset)
        .Set("eps", problem.eps_m)
        .Set("obstacle_source", ObstacleSourceName(choice.obstacles))
        .Set("subgoal_ego", Json(std::vector<double>{sg[0], sg[1]}))
        .Set("subgoal_world",
             Json(std::vector<double>{result.subgoal_world.x(), result.subgoal_world.y()}))
        .Set("obstacles_world", Points(result.obstacles_world))
        .Set("waypoints_world", Points(result.waypoints_world))
        .Set("waypoints_ego", Points(result.waypoints_ego))
        .Set("min_clearance", result.clearance.min_m)
        .Set("closest_waypoint", result.clearance.waypoint)
        .Set("closest_obstacle", result.clearance.obstacle)
        .Set("feasible", result.feasible)
        .Set("rounds", rounds)
        .Set("ms_total", result.trace.ms_total);
    std::printf("%s\n", out.Dump().c_str());
    return 0;
  }
  std::printf("%s seed %s: %s plan (%s), eps' %.3f m, %zu obstacle points (%s)\n",
              spec.Name().c_str(), cmd.Get("seed").c_str(), SolverName(choice.solver),
              result.trace.preset.c_str(), problem.eps_m, problem.obstacles.size(),
              ObstacleSourceName(choice.obstacles));
  std::printf("subgoal ego (%.3f, %.3f) world (%.3f, %.3f)\n", sg[0], sg[1],
              result.subgoal_world.x(), result.subgoal_world.y());
  for (size_t i = 0; i < result.trace.rounds.size(); ++i) {
    const PlanRound& r = result.trace.rounds[i];
    std::printf("round %zu: lambda %-7g iterations %-3d min clearance %.4f m  %s  %.3f ms%s%s\n", i,
                r.lambda, r.iterations, r.clearance.min_m, r.feasible ? "feasible  " : "infeasible",
                r.ms, r.ipopt_status.empty() ? "" : "  ", r.ipopt_status.c_str());
  }
  const Vec2 end = result.waypoints_world.back();
  std::printf("%s: min clearance %.4f m (waypoint %d, obstacle %d), end (%.3f, %.3f), %.3f ms\n",
              result.feasible ? "feasible" : "INFEASIBLE", result.clearance.min_m,
              result.clearance.waypoint, result.clearance.obstacle, end.x(), end.y(),
              result.trace.ms_total);
  return 0;
}

}  // namespace semdp::app
