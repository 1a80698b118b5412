// Backend "lm": the authors' least-squares form solved by Levenberg-Marquardt with fixed
// damping, every step accepted, the lowest-error iterate kept, inside the lambda schedule
// (lambda_max when the robot already is within eps', else lambda0, then escalate until every
// waypoint keeps eps' or lambda would pass lambda_max).
#pragma once

#include "engine/planner/least_squares.h"
#include "engine/planner/planner.h"

namespace semdp {

struct LmRoundResult {
  Eigen::VectorXd z;  // best iterate
  CostTerms cost;
  int iterations = 0;
  std::vector<PlanIterate> iterates;  // when recorded; [0] is the initial guess
  int best_iterate = 0;
};

// One LM solve at a fixed lambda from z0. The error is half the sum of squared residuals; it
// stops after max_iterations or when the error drops by less than abs_tolerance or
// rel_tolerance (relative).
LmRoundResult SolveLmRound(const LeastSquaresModel& model, const Eigen::VectorXd& z0,
                           const PlannerSettings& settings);

class LmPlanner : public Planner {
 public:
  SolverKind kind() const override { return SolverKind::kLm; }
  PlanResult Plan(const PlanProblem& problem, const PlannerSettings& settings) override;
};

}  // namespace semdp
