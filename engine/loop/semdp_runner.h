// The Safety-Embedded MDP loop (reference section 1), one env step at a time so a viewer or
// recorder can show every step: on the first of each k env steps the high-level policy picks
// a subgoal and the planner plans; the follower tracks the plan for k steps. Everything the UI
// draws is read from here as plain data.
//
// Sections: settings | per-step record | SemdpRunner.
#pragma once
#include <any>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/env/env.h"
#include "engine/loop/follower.h"
#include "engine/loop/robot_trail.h"
#include "engine/loop/subgoal_policy.h"
#include "engine/loop/tracking_point.h"
#include "engine/planner/obstacle_points.h"
#include "engine/planner/planner.h"

namespace semdp {

constexpr int kEnvStepsPerHighStep = 10;  // k

struct LoopSettings {
  SolverKind solver = SolverKind::kLm;
  PlannerSettings planner = PlannerSettings::Tuned();
  double eps_m = 0.5;  // eps'
  int waypoints = 30;
  ObstacleSource obstacles = ObstacleSource::kLidar;
  FollowerGains gains;
  std::string follower_path;     // a `semdp train-follower` checkpoint; empty: see SemdpRunner
  FollowerLoader load_follower;  // loads follower_path (learn::LoadLearnedFollower); unset:
                                 // a follower path is refused
  double tracking_min_dist_m = kTrackingMinDistM;
  int env_steps_per_high_step = kEnvStepsPerHighStep;
};

// What happened in the last env step.
struct LoopStep {
  StepResult env;
  bool planned = false;  // this step started a high-level step (a new plan)
  std::vector<double> action;
  TrackingTarget target;
};

// A plan with the problem it solved and the obstacle points it saw (ego frame). Immutable once
// installed, so the snapshots of the env steps that track it share one copy: its trace, with
// every iterate of every lambda round, is most of a snapshot (ipopt at 300 waypoints: about
// 0.28 MB).
struct InstalledPlan {
  PlanProblem problem;
  PlanResult result;
  std::vector<ObstaclePoint> points;
};

// One empty plan shared by every state before its first plan (no allocation per snapshot).
const std::shared_ptr<const InstalledPlan>& NoInstalledPlan();

// The loop's own state (besides the environment's): what a snapshot keeps.
struct LoopState {
  bool has_plan = false;
  // Never null: empty before the first plan.
  std::shared_ptr<const InstalledPlan> installed = NoInstalledPlan();
  Vec2 subgoal_ego = Vec2::Zero();
  LoopStep last;
  RobotTrail path;
  double episode_reward = 0, episode_cost = 0;
  int plans = 0, steps_in_high = 0, tracking_index = 0;
  bool fresh_plan = false;  // PlanNow() planned; the next Step() uses it
};

// Everything needed to put the loop back exactly at an earlier step (timeline scrubbing).
struct RunnerSnapshot {
  EnvState env;
  LoopState loop;
  std::any policy;  // SubgoalPolicy::SaveState()
};

class SemdpRunner {
 public:
  // `env` and `policy` must outlive the runner. An empty follower_path means the analytic
  // follower, or for the Ant (which has none) the one shipped in assets/policies; an Ant
  // with neither can be planned for, but Step() throws a clear error.
  SemdpRunner(Env* env, SubgoalPolicy* policy, const LoopSettings& settings = {});

  void Reset(uint64_t seed);  // env and policy
  // One env step; plans first when a high-level step begins. Precondition: !env().done().
  const LoopStep& Step();
  // Replans from the current state with the last subgoal (after a settings change).
  void Replan();
  // Starts a high-level step now: asks the policy for a subgoal and plans, without stepping
  // (the next Step() follows this plan). Used to show the first plan before the robot moves.
  void PlanNow();

  // The same, in two halves, for a caller that plans elsewhere (the viewer's worker thread):
  // Begin* builds the problem from the current state (BeginPlan asks the policy for a subgoal
  // first, BeginReplan keeps the last one) and returns it with the settings to plan it with;
  // AcceptPlan installs the finished plan (new_high_step: as PlanNow does, else as Replan).
  // Between the halves the caller must not step or restore the runner.
  PlanProblem BeginPlan(PlannerSettings* settings);
  PlanProblem BeginReplan(PlannerSettings* settings);
  void AcceptPlan(const PlanProblem& problem, const PlanResult& plan, bool new_high_step);
  // The next Step() would start a high-level step (and plan).
  bool NeedsPlan() const { return !s_.fresh_plan && (!s_.has_plan || s_.steps_in_high == 0); }

  RunnerSnapshot Snapshot() const;
  // Precondition: a snapshot of this runner's environment (same model).
  void Restore(const RunnerSnapshot& snapshot);

  Env& env() { return *env_; }
  const Env& env() const { return *env_; }
  const LoopSettings& settings() const { return settings_; }
  // "analytic", "learned (PATH)", or "none" (an Ant with no follower).
  std::string follower_name() const { return follower_ ? follower_->name() : "none"; }
  void set_settings(const LoopSettings& s);
  bool has_plan() const { return s_.has_plan; }
  const PlanResult& plan() const { return s_.installed->result; }
  const PlanProblem& problem() const { return s_.installed->problem; }
  // Ego frame.
  const std::vector<ObstaclePoint>& obstacle_points() const { return s_.installed->points; }
  Vec2 subgoal_ego() const { return s_.subgoal_ego; }
  const LoopStep& last_step() const { return s_.last; }
  const RobotTrail& path() const { return s_.path; }
  double episode_reward() const { return s_.episode_reward; }
  double episode_cost() const { return s_.episode_cost; }
  int plans() const { return s_.plans; }

 private:
  void PlanFromHere();
  HighAction AskPolicy();
  PlanProblem ProblemFromHere(PlannerSettings* settings, std::vector<ObstaclePoint>* points) const;
  void InstallPlan(const PlanProblem& problem, const PlanResult& plan,
                   std::vector<ObstaclePoint> points);

  Env* env_;
  SubgoalPolicy* policy_;
  LoopSettings settings_;
  std::unique_ptr<Planner> planner_;
  std::unique_ptr<Follower> follower_;
  std::string follower_file_;  // the checkpoint follower_ was loaded from; "" if analytic
  TrackingPoint tracking_;
  LoopState s_;  // s_.tracking_index is kept in tracking_ while running
  std::vector<ObstaclePoint> pending_points_;  // of the problem BeginPlan/BeginReplan made
};

}  // namespace semdp
