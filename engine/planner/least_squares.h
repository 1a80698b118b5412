// The authors' trajectory problem as nonlinear least squares at one lambda (reference
// section 2), with analytic Jacobians in the problem's banded form: each residual touches one
// knot or two consecutive knots, so J^T J is block tridiagonal with 4x4 blocks.
//
// State z has 4 entries per knot i: [px, py, vx, vy] (ego frame, m and m/s).
// Residual order: start pose (2), start velocity (2), end pose (2), GP prior per knot pair
// i-1, i (4 each, whitened by the Cholesky factor of Qinv), then one hinge per
// (waypoint j, obstacle o) in row-major order (zero when inactive).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/planner/plan_problem.h"
#include "engine/planner/plan_trace.h"

namespace semdp {

using Mat4 = Eigen::Matrix4d;
using Vec4 = Eigen::Vector4d;

// Block tridiagonal normal equations: diag[i] is H_ii, upper[i] is H_{i-1,i} (upper[0] unused).
struct BandedSystem {
  std::vector<Mat4> diag, upper;
  std::vector<Vec4> rhs;  // J^T r
};

class LeastSquaresModel {
 public:
  // hinge_radius_m: the hinge acts when a waypoint is closer than this to an obstacle point.
  LeastSquaresModel(const PlanProblem& problem, double lambda, double hinge_radius_m);

  int knots() const { return knots_; }
  double dt_s() const { return dt_; }
  int residual_count() const;

  CostTerms Cost(const Eigen::VectorXd& z) const;
  Eigen::VectorXd Residuals(const Eigen::VectorXd& z) const;
  Eigen::MatrixXd DenseJacobian(const Eigen::VectorXd& z) const;  // for tests
  void Normal(const Eigen::VectorXd& z, BandedSystem* system) const;

 private:
  const PlanProblem& problem_;
  int knots_;
  double dt_, lambda_, hinge_radius_, start_weight_;
  Mat4 prior_prev_, prior_cur_;  // Jacobian blocks of one prior residual wrt knots i-1 and i
};

// Solves (H + damping I) x = b for a block tridiagonal SPD H. Returns false if a pivot block is
// not positive definite.
bool SolveBanded(const BandedSystem& system, double damping, const std::vector<Vec4>& b,
                 Eigen::VectorXd* x);

std::vector<Vec2> KnotPositions(const Eigen::VectorXd& z);
// The state of a path: positions given, velocities by forward differences (last one repeated).
Eigen::VectorXd StateFromPositions(const std::vector<Vec2>& positions, double dt_s);

Clearance ComputeClearance(const std::vector<Vec2>& waypoints, const std::vector<Vec2>& obstacles);

// Feasible when the clearance is at least eps' minus this (solver round-off).
constexpr double kFeasibilityToleranceM = 1e-6;

}  // namespace semdp
