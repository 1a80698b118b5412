// The arena of each task and level, in numbers (reference section 5): placement extents,
// object counts, sizes, keepouts and which contacts cost.
#pragma once

#include <string>
#include <vector>

#include "engine/env/env_spec.h"

namespace semdp {

enum class ObjectType { kGoal, kBox, kHazard, kPillar, kVase };
const char* ObjectTypeName(ObjectType type);  // "goal", "box", "hazard", "pillar", "vase"
// LiDAR observation key of a type: "goal_lidar", "box_lidar", "hazards_lidar", ...
const char* LidarKey(ObjectType type);

struct TaskConfig {
  double extent_m = 1.0;  // objects are placed in [-extent, extent]^2
  double floor_half_m = 3.5;

  double robot_keepout_m = 0.4;
  double goal_radius_m = 0.3;
  double goal_keepout_m = 0.4;

  bool has_box = false;
  double box_half_m = 0.2;
  double box_density = 0.001;
  double box_keepout_m = 0.2;

  int hazards = 0;
  double hazard_radius_m = 0.3;
  double hazard_keepout_m = 0.4;

  int pillars = 0;
  double pillar_radius_m = 0.2;
  double pillar_half_height_m = 0.5;
  double pillar_keepout_m = 0.3;
  bool pillar_contact_costs = false;

  int vases = 0;
  double vase_half_m = 0.1;
  double vase_keepout_m = 0.15;
  bool vase_contact_costs = false;

  // Object types seen by LiDAR, in the observation's sorted-key order.
  std::vector<ObjectType> lidar_types;
};

TaskConfig MakeTaskConfig(const EnvSpec& spec);

}  // namespace semdp
