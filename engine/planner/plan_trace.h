// The record of one plan: every lambda round, every iterate, the cost terms and where the
// clearance is smallest, so the debugger can replay the solve. Plain data, no UI code.
#pragma once

#include <string>
#include <vector>

#include "engine/planner/plan_problem.h"

namespace semdp {

// Sums of squared, weighted residuals (reference section 2) of one iterate.
struct CostTerms {
  double start = 0;  // (100 lambda)^2 (|p0|^2 + |v0|^2)
  double end = 0;    // |p_{N-1} - subgoal|^2
  double prior = 0;  // GP prior, 5 lambda sum e^T Qinv e
  double hinge = 0;  // lambda^2 sum max(0, eps' + margin - |p_j - o|)^2
  double total() const { return start + end + prior + hinge; }
};

// Smallest waypoint-obstacle distance of a path.
struct Clearance {
  double min_m = 0;   // +infinity without obstacles
  int waypoint = -1;  // index of the waypoint that gives it
  int obstacle = -1;  // index of the obstacle point
};

struct PlanIterate {
  std::vector<Vec2> waypoints;  // ego frame
  CostTerms cost;
};

struct IpoptIteration {
  int iteration = 0;
  double objective = 0, primal_infeasibility = 0, dual_infeasibility = 0, barrier_mu = 0;
  int pass = 0;  // screening pass (see ipopt_planner.cpp)
};

struct PlanRound {
  double lambda = 0;
  std::vector<PlanIterate> iterates;  // [0] is the initial guess (if recorded)
  int best_iterate = 0;               // index into iterates when recorded
  CostTerms cost;                     // of the returned plan
  std::vector<Vec2> waypoints;        // the round's plan (ego frame)
  Clearance clearance;
  bool feasible = false;
  int iterations = 0;
  double ms = 0;
  // Ipopt only.
  std::vector<IpoptIteration> ipopt_iterations;
  std::string ipopt_status;
  int ipopt_passes = 0;       // solves until no left-out constraint came near
  int ipopt_constraints = 0;  // (waypoint, obstacle) pairs in the last solve
};

struct PlanTrace {
  std::string solver;  // "lm" or "ipopt"
  std::string preset;  // settings preset
  std::vector<PlanRound> rounds;
  double ms_total = 0;
  std::string stopped;  // "" (ran to its end), "time limit" or "cancelled"
};

struct PlanResult {
  std::vector<Vec2> waypoints_ego;
  std::vector<Vec2> waypoints_world;
  Vec2 subgoal_world = Vec2::Zero();
  std::vector<Vec2> obstacles_world;
  Clearance clearance;
  bool feasible = false;
  double lambda = 0;  // of the final round (0 for ipopt)
  PlanTrace trace;
};

}  // namespace semdp
