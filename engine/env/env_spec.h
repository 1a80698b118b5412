// Environment names: <Robot><Task><Level> (PointPush1, MassGoal2, ...), also accepted in the
// Safety Gym spelling Safexp-PointPush1-v0.
#pragma once

#include <string>
#include <vector>

namespace semdp {

enum class Robot { kPoint, kCar, kMass, kAnt };
enum class Task { kPush, kGoal };

struct EnvSpec {
  Robot robot = Robot::kPoint;
  Task task = Task::kPush;
  int level = 1;  // 0, 1 or 2

  std::string Name() const;  // canonical name, e.g. "PointPush1"
  bool operator==(const EnvSpec&) const = default;
};

const char* RobotName(Robot robot);  // "Point", ...
const char* TaskName(Task task);     // "Push", ...

// Throws semdp::Error (bad input) listing the valid names when `name` is not one.
EnvSpec ParseEnvName(const std::string& name);
Robot ParseRobotName(const std::string& name);

std::vector<EnvSpec> AllEnvSpecs();
std::vector<Robot> AllRobots();

}  // namespace semdp
