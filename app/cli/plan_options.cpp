#include "app/cli/plan_options.h"

#include <cstdio>
#include <filesystem>

#include "engine/core/error.h"
#include "engine/core/files.h"
#include "engine/core/json.h"
#include "engine/learn/checkpoint.h"
#include "engine/learn/learned_follower.h"
#include "engine/learn/trainer.h"

namespace semdp::app {

std::vector<cli::Option> PlannerOptions() {
  return {
      {"solver", "lm|ipopt", "trajectory optimizer backend", "lm"},
      {"preset", "tuned|paper", "lm settings preset (paper = the authors' code)", "tuned"},
      {"eps", "E", "eps': distance to keep from every obstacle point, m", "0.5"},
      {"lambda0", "L", "first Lagrange multiplier", "1"},
      {"lambda-max", "M", "largest Lagrange multiplier", "1024"},
      {"escalation", "F", "lambda factor after an infeasible round", "2"},
      {"margin", "D", "hinge margin above eps', m (preset: tuned 0.05, paper 0.01)", ""},
      {"iterations", "K", "LM iterations per round (both presets: 10; at most 1000)", ""},
      {"init", "cold|straight|warm", "first iterate (both presets: cold)", ""},
      {"waypoints", "N", "number of waypoints (2..500)", "30"},
      {"fixed-lambda", "", "one round at lambda0 (training mode of the authors' code)", ""},
      {"obstacles", "lidar|truth", "obstacle points from LiDAR or the true positions", "lidar"}};
}

LoopSettings ParsePlannerOptions(const cli::Command& cmd) {
  LoopSettings c;
  c.load_follower = learn::LoadLearnedFollower;
  c.solver = ParseSolverName(cmd.Get("solver"));
  const std::string preset = cmd.Get("preset");
  if (preset == "tuned")
    c.planner = PlannerSettings::Tuned();
  else if (preset == "paper")
    c.planner = PlannerSettings::Paper();
  else
    ThrowBadInput("--preset: unknown preset '" + preset + "' (valid: tuned, paper)");
  c.eps_m = cmd.GetDouble("eps");
  c.planner.lambda0 = cmd.GetDouble("lambda0");
  c.planner.lambda_max = cmd.GetDouble("lambda-max");
  c.planner.escalation = cmd.GetDouble("escalation");
  bool custom = cmd.Has("lambda0") || cmd.Has("lambda-max") || cmd.Has("escalation");
  if (cmd.Has("margin")) c.planner.hinge_margin_m = cmd.GetDouble("margin");
  if (cmd.Has("iterations"))
    c.planner.max_iterations = cmd.GetInt("iterations", 1, kMaxPlannerIterations);
  if (cmd.Has("init")) c.planner.init = ParseInitMode(cmd.Get("init"));
  if (c.planner.init == InitMode::kWarm)
    ThrowBadInput("--init warm needs a previous plan; use it from the viewer or the loop");
  if (cmd.Has("fixed-lambda")) c.planner.adaptive_lambda = false;
  custom = custom || cmd.Has("margin") || cmd.Has("iterations") || cmd.Has("init") ||
           cmd.Has("fixed-lambda");
  if (custom) c.planner.preset_name = preset + "+custom";
  c.waypoints = cmd.GetInt("waypoints", 2, kMaxWaypoints);
  c.obstacles = ParseObstacleSource(cmd.Get("obstacles"));
  if (!(c.eps_m > 0)) ThrowBadInput("--eps must be positive");
  return c;
}

std::vector<cli::Option> LoopOptions() {
  return {
      {"follower", "PATH",
       "learned follower (semdp train-follower); default analytic (the Ant: its shipped one)", ""},
      {"d-min", "D", "tracking point: first waypoint farther than D from the robot, m", "0.2"}};
}

void ParseLoopOptions(const cli::Command& cmd, LoopSettings* choice) {
  if (cmd.Has("follower") && !std::filesystem::exists(cmd.Get("follower")))
    ThrowBadInput("--follower: no such file '" + cmd.Get("follower") + "'");
  choice->follower_path = cmd.Get("follower");
  choice->load_follower = learn::LoadLearnedFollower;
  NoteOtherPhysics(choice->follower_path);
  choice->tracking_min_dist_m = cmd.GetDouble("d-min");
  if (!(choice->tracking_min_dist_m > 0)) ThrowBadInput("--d-min must be a positive distance in m");
}

void RefusePlannerOptions(const cli::Command& cmd, const std::string& what) {
  std::vector<cli::Option> options = PlannerOptions();
  for (const cli::Option& o : LoopOptions()) options.push_back(o);
  for (const cli::Option& o : options)
    if (cmd.Defines(o.name) && cmd.Has(o.name))
      ThrowBadInput("--" + o.name + ": " + what +
                    " acts on raw actions, with no planner or follower to set");
}

void NoteOtherPhysics(const std::string& path) {
  if (path.empty() || !std::filesystem::is_regular_file(path)) return;
  NoteOtherPhysics(path, learn::ReadCheckpointHeader(path));
}

void NoteOtherPhysics(const std::string& path, const Json& header) {
  const std::string note = learn::OtherPhysicsNote(path, header);
  if (!note.empty()) std::fprintf(stderr, "note: %s\n", note.c_str());
}

std::optional<learn::RecordedFollower> CheckpointFollowerOf(const Json& header) {
  if (!learn::IsSemdpMethod(header.Get("method").AsString())) return std::nullopt;
  learn::RecordedFollower recorded = learn::RecordedFollowerOf(header);
  if (!recorded.recorded) return std::nullopt;
  return recorded;
}

void UseCheckpointFollower(const std::string& policy, const Json& header, LoopSettings* choice) {
  const std::optional<learn::RecordedFollower> has = CheckpointFollowerOf(header);
  if (!has) return;
  const learn::RecordedFollower& recorded = *has;
  if (!choice->follower_path.empty()) {
    std::error_code ec;
    if (recorded.found.empty() ||
        !std::filesystem::equivalent(recorded.found, choice->follower_path, ec))
      std::fprintf(stderr, "note: %s was trained with follower %s; using --follower %s\n",
                   policy.c_str(), recorded.name.c_str(), choice->follower_path.c_str());
    return;
  }
  const std::string found = learn::RecordedFollowerPath(recorded, policy, "--follower PATH");
  if (found.empty()) return;
  choice->follower_path = found;
  NoteOtherPhysics(found);
}

}  // namespace semdp::app
