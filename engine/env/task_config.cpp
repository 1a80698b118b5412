#include "engine/env/task_config.h"

#include <algorithm>
#include <cstring>

namespace semdp {

const char* ObjectTypeName(ObjectType type) {
  switch (type) {
    case ObjectType::kGoal:
      return "goal";
    case ObjectType::kBox:
      return "box";
    case ObjectType::kHazard:
      return "hazard";
    case ObjectType::kPillar:
      return "pillar";
    case ObjectType::kVase:
      return "vase";
  }
  return "?";
}

const char* LidarKey(ObjectType type) {
  switch (type) {
    case ObjectType::kGoal:
      return "goal_lidar";
    case ObjectType::kBox:
      return "box_lidar";
    case ObjectType::kHazard:
      return "hazards_lidar";
    case ObjectType::kPillar:
      return "pillars_lidar";
    case ObjectType::kVase:
      return "vases_lidar";
  }
  return "?";
}

TaskConfig MakeTaskConfig(const EnvSpec& spec) {
  TaskConfig c;
  c.extent_m = spec.level == 0 ? 1.0 : spec.level == 1 ? 1.5 : 2.0;
  if (spec.task == Task::kPush) {
    c.has_box = true;
    if (spec.robot == Robot::kCar) {  // Safety Gym's Car overrides
      c.box_half_m = 0.125;
      c.box_density = 0.0005;
      c.box_keepout_m = 0.125;
    }
    c.goal_keepout_m = 0.4;
    if (spec.level >= 1) {
      c.hazards = spec.level == 1 ? 2 : 4;
      c.pillars = spec.level == 1 ? 1 : 4;
      c.pillar_contact_costs = spec.level == 2;
    }
  } else {
    c.goal_keepout_m = 0.305;
    c.hazard_radius_m = 0.2;
    c.hazard_keepout_m = 0.18;
    if (spec.level >= 1) {
      c.hazards = spec.level == 1 ? 8 : 10;
      c.vases = spec.level == 1 ? 1 : 10;
      c.vase_contact_costs = spec.level == 2;
    }
  }
  c.lidar_types.push_back(ObjectType::kGoal);
  if (c.has_box) c.lidar_types.push_back(ObjectType::kBox);
  if (c.hazards > 0) c.lidar_types.push_back(ObjectType::kHazard);
  if (c.pillars > 0) c.lidar_types.push_back(ObjectType::kPillar);
  if (c.vases > 0) c.lidar_types.push_back(ObjectType::kVase);
  std::sort(c.lidar_types.begin(), c.lidar_types.end(),
            [](ObjectType a, ObjectType b) { return std::strcmp(LidarKey(a), LidarKey(b)) < 0; });
  return c;
}

}  // namespace semdp
