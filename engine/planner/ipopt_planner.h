// Backend "ipopt": the constrained form the paper states, solved by Ipopt (MUMPS) with exact
// derivatives. It is the reference that says whether a feasible plan exists.
//
//   minimise   |p_{N-1} - subgoal|^2 + GP prior (as the lm form at lambda = 1)
//   subject to |p_j - o|^2 >= eps'^2  for every waypoint j >= 1 and obstacle point o,
//              p_0 = 0, v_0 = 0 (fixed, not variables).
//
// Variables: [px, py, vx, vy] of knots 1..N-1. Warm start: InitMode::kWarm starts from the
// given waypoints with a small initial barrier parameter; the other modes start cold.
#pragma once

#include <memory>

#include "engine/planner/planner.h"

namespace semdp {

class IpoptPlanner : public Planner {
 public:
  IpoptPlanner();
  ~IpoptPlanner() override;
  SolverKind kind() const override { return SolverKind::kIpopt; }
  PlanResult Plan(const PlanProblem& problem, const PlannerSettings& settings) override;

  // Test hooks: the NLP's derivatives at x, to check against finite differences.
  struct Derivatives {
    Eigen::VectorXd x, grad_f, g;
    double f = 0;
    Eigen::MatrixXd jac_g;     // m x n, dense
    Eigen::MatrixXd hess_lag;  // n x n, dense symmetric, for the given multipliers
  };
  static Derivatives Evaluate(const PlanProblem& problem, const Eigen::VectorXd& x,
                              double obj_factor, const Eigen::VectorXd& multipliers);

 private:
  struct App;
  std::unique_ptr<App> app_;
};

}  // namespace semdp
