// The planner options shared by `plan`, `bench plan` and the rendering commands.
#pragma once

#include <vector>

#include "app/cli.h"
#include "engine/planner/obstacle_points.h"
#include "engine/planner/planner.h"

namespace semdp::app {

struct PlannerChoice {
  SolverKind solver = SolverKind::kLm;
  PlannerSettings settings;
  ObstacleSource obstacles = ObstacleSource::kLidar;
  double eps_m = 0.5;
  int waypoints = 30;
};

std::vector<cli::Option> PlannerOptions();
PlannerChoice ParsePlannerOptions(const cli::Command& cmd);

}  // namespace semdp::app
