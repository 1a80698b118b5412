// The MJCF of a whole arena: the robot file from assets/robots/ plus floor, lights, cameras,
// goal, box, hazards, pillars and vases for a task. Object positions are set at reset (goal,
// hazards and pillars are mocap bodies; box and vases are free bodies), so the model is built
// once per environment.
#pragma once

#include <string>

#include "engine/env/env_spec.h"
#include "engine/env/task_config.h"

namespace semdp {

// Heights of the fixed objects' centres (metres).
constexpr double kGoalHalfHeightM = 0.01;
constexpr double kHazardHalfHeightM = 0.005;

std::string RobotAssetFile(Robot robot);  // e.g. ".../assets/robots/point.xml"

// Throws semdp::Error (runtime) if the robot file cannot be read or lacks </worldbody>.
std::string BuildArenaXml(const EnvSpec& spec, const TaskConfig& config);

}  // namespace semdp
