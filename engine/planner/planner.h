// A trajectory planner behind a small interface: given a problem and settings, return the plan
// and its trace. Backends: "lm" (the authors' Levenberg-Marquardt with lambda escalation) and
// "ipopt" (the constrained form solved exactly). Planners hold only caches, never UI state.
#pragma once

#include <memory>
#include <string>

#include "engine/planner/plan_problem.h"
#include "engine/planner/plan_trace.h"

namespace semdp {

enum class SolverKind { kLm, kIpopt };
const char* SolverName(SolverKind kind);
SolverKind ParseSolverName(const std::string& name);  // lm|ipopt; throws on others

class Planner {
 public:
  virtual ~Planner() = default;
  virtual SolverKind kind() const = 0;
  // Preconditions are checked (ValidatePlanInput); a subgoal inside a margin or an infeasible
  // problem gives the best plan found, marked infeasible, never an exception.
  virtual PlanResult Plan(const PlanProblem& problem, const PlannerSettings& settings) = 0;
};

std::unique_ptr<Planner> MakePlanner(SolverKind kind);

// Shared by the backends: fill the world-frame fields of a result from its ego waypoints.
void FillWorldFrame(const PlanProblem& problem, PlanResult* result);
// The first iterate for a problem (cold, straight or warm), as a knot state.
std::vector<Vec2> InitialWaypoints(const PlanProblem& problem, InitMode mode);

}  // namespace semdp
