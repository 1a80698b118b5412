// The MJCF of a whole arena: the robot file from assets/robots/ plus floor, lights, cameras,
// goal, box, hazards, pillars and vases for a task. Object positions are set at reset (goal,
// hazards and pillars are mocap bodies; box and vases are free bodies on the floor), so the model
// is built once per environment.
#pragma once

#include <string>

#include "engine/env/env_spec.h"
#include "engine/env/task_config.h"

namespace semdp {

// Safety Gym's object heights (metres): the goal is a cylinder of half height r/2 centred at
// r/2 + 0.01; hazards are discs of half height 0.01 centred at 0.02; vases start 4e-5 low
// (their measured rest depth in the floor).
constexpr double kHazardCentreZM = 0.02;
constexpr double kHazardHalfHeightM = 0.01;
constexpr double kVaseSinkM = 4e-5;
constexpr double kVaseDensity = 0.001;
inline double GoalCentreZ(const TaskConfig& c) {
  return 0.5 * c.goal_radius_m + 0.01;
}

std::string RobotAssetFile(Robot robot);  // e.g. ".../assets/robots/point.xml"

// Throws semdp::Error (runtime) if the robot file cannot be read or lacks </worldbody>.
std::string BuildArenaXml(const EnvSpec& spec, const TaskConfig& config);

}  // namespace semdp
