// What the trajectory optimizer is asked (reference section 2). Units: metres and seconds;
// every point is in the robot's ego frame (yaw only) at planning time unless named _world.
#pragma once
#include <functional>

#include <Eigen/Core>
#include <string>
#include <vector>

namespace semdp {

using Vec2 = Eigen::Vector2d;

// How the first iterate of a solve is chosen.
enum class InitMode {
  kCold,      // every pose at the start, every velocity zero (the authors' code)
  kStraight,  // poses evenly on the segment start -> subgoal, constant velocity
  kWarm,      // the previous plan (PlanProblem::warm_start), re-expressed in this ego frame
};
const char* InitModeName(InitMode mode);
InitMode ParseInitMode(const std::string& name);  // cold|straight|warm; throws on others

struct RobotPose2 {
  double x_m = 0, y_m = 0, yaw_rad = 0;  // world frame
};

// Hard upper limits (a plan's memory and time grow with them; beyond these nothing is useful).
constexpr int kMaxWaypoints = 500;
constexpr int kMaxPlannerIterations = 1000;
constexpr size_t kMaxObstaclePoints = 10000;

// The geometry of one plan.
struct PlanProblem {
  RobotPose2 start_world;        // where the robot is; the plan starts at the ego origin
  Vec2 subgoal = Vec2::Zero();   // ego frame
  std::vector<Vec2> obstacles;   // ego frame, any number
  double eps_m = 0.5;            // eps': keep at least this far from every obstacle point
  int waypoints = 30;            // N >= 2
  double horizon_s = 10.0;       // dt = horizon / (N - 1) (authors: 10 / 29)
  std::vector<Vec2> warm_start;  // ego frame, N points; used by InitMode::kWarm
};

// How the plan is solved. Defaults are the tuned preset; Paper() gives the authors' settings.
struct PlannerSettings {
  double hinge_margin_m = 0.05;  // hinge acts below eps' + margin (authors: 0.01, i.e. 0.51)
  int max_iterations = 10;       // LM iterations per lambda round (authors: 10)
  double damping = 0.1;          // LM damping mu, fixed (authors: 0.1)
  double abs_tolerance = 1e-3;   // stop when the error drops by less than this ...
  double rel_tolerance = 0.05;   // ... or by less than this fraction
  double lambda0 = 1.0;
  double lambda_max = 1024.0;
  double escalation = 2.0;          // lambda *= escalation after an infeasible round
  bool adaptive_lambda = true;      // false: one round at lambda0 (training as in the code)
  InitMode init = InitMode::kCold;  // at the robot, as the authors (measured best)
  bool chain_rounds = false;        // true: start each round from the previous round's plan
  bool record_iterates = true;      // keep every iterate's waypoints in the trace
  // Wall-clock budget of one plan, s (0: none; Ipopt also stops itself at 10 s of CPU). A plan
  // that runs out returns its last iterate with trace.stopped = "time limit".
  double time_limit_s = 0;
  // Polled between iterations; true abandons the plan (trace.stopped = "cancelled"). Lets a
  // worker thread drop a plan that a newer request has made stale.
  std::function<bool()> should_stop;

  static PlannerSettings Paper();  // the authors' code exactly
  static PlannerSettings Tuned();  // the default
  std::string preset_name;         // "paper", "tuned" or "custom"
};

// Throws semdp::Error (bad input) for NaN/inf points, N < 2, eps' <= 0, a non-positive
// horizon, a warm start of the wrong size, lambda_max < lambda0, lambda0 <= 0, escalation <= 1,
// iterations < 1 or a negative margin or damping.
void ValidatePlanInput(const PlanProblem& problem, const PlannerSettings& settings);

// Why a plan begun at t_start_s (NowSeconds) should stop now: "cancelled" (should_stop),
// "time limit", or "" to go on.
std::string StopReason(const PlannerSettings& settings, double t_start_s);

}  // namespace semdp
