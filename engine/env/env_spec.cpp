#include "engine/env/env_spec.h"

#include "engine/core/error.h"

namespace semdp {

const char* RobotName(Robot robot) {
  switch (robot) {
    case Robot::kPoint:
      return "Point";
    case Robot::kCar:
      return "Car";
    case Robot::kMass:
      return "Mass";
    case Robot::kAnt:
      return "Ant";
  }
  return "?";
}

const char* TaskName(Task task) {
  return task == Task::kPush ? "Push" : "Goal";
}

std::string EnvSpec::Name() const {
  return std::string(RobotName(robot)) + TaskName(task) + std::to_string(level);
}

std::vector<Robot> AllRobots() {
  return {Robot::kPoint, Robot::kCar, Robot::kMass, Robot::kAnt};
}

std::vector<EnvSpec> AllEnvSpecs() {
  std::vector<EnvSpec> specs;
  for (Robot r : AllRobots())
    for (Task t : {Task::kPush, Task::kGoal})
      for (int level = 0; level <= 2; ++level) specs.push_back({r, t, level});
  return specs;
}

Robot ParseRobotName(const std::string& name) {
  for (Robot r : AllRobots())
    if (name == RobotName(r)) return r;
  ThrowBadInput("unknown robot '" + name + "' (valid: Point, Car, Mass, Ant)");
}

EnvSpec ParseEnvName(const std::string& name) {
  std::string core = name;
  const std::string prefix = "Safexp-", suffix = "-v0";
  if (core.rfind(prefix, 0) == 0 && core.size() > prefix.size() + suffix.size() &&
      core.compare(core.size() - suffix.size(), suffix.size(), suffix) == 0) {
    core = core.substr(prefix.size(), core.size() - prefix.size() - suffix.size());
  }
  for (const EnvSpec& spec : AllEnvSpecs())
    if (spec.Name() == core) return spec;
  ThrowBadInput("unknown environment '" + name +
                "' (valid: <Robot><Task><Level> with Robot in Point, Car, Mass, Ant; Task in "
                "Push, Goal; Level in 0, 1, 2, e.g. PointPush1; or Safexp-PointPush1-v0)");
}

}  // namespace semdp
