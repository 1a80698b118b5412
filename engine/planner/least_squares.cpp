#include "engine/planner/least_squares.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

namespace semdp {
namespace {

constexpr double kPriorScale = 5.0;    // Qinv = Qc (x) (5 lambda I2)
constexpr double kStartScale = 100.0;  // start residual weight 100 lambda

// Unit vector from o to p, with a fixed direction when they coincide.
Vec2 Direction(const Vec2& p, const Vec2& o, double* distance) {
  const Vec2 d = p - o;
  *distance = d.norm();
  if (*distance < 1e-12) return Vec2(0.0, 1.0);
  return d / *distance;
}

}  // namespace

LeastSquaresModel::LeastSquaresModel(const PlanProblem& problem, double lambda,
                                     double hinge_radius_m)
    : problem_(problem),
      knots_(problem.waypoints),
      dt_(problem.horizon_s / (problem.waypoints - 1)),
      lambda_(lambda),
      hinge_radius_(hinge_radius_m),
      start_weight_(kStartScale * lambda) {
  // Qc = [[12/dt^3, -6/dt^2], [-6/dt^2, 4/dt]] = L L^T with L = [[a, 0], [b, c]].
  const double a = std::sqrt(12.0 / (dt_ * dt_ * dt_));
  const double b = (-6.0 / (dt_ * dt_)) / a;
  const double c = std::sqrt(4.0 / dt_ - b * b);
  const double s = std::sqrt(kPriorScale * lambda_);
  // r = s [a ep + b ev; c ev], ep = p_i - p_{i-1} - dt v_{i-1}, ev = v_i - v_{i-1}.
  prior_cur_ << a, 0, b, 0,  //
      0, a, 0, b,            //
      0, 0, c, 0,            //
      0, 0, 0, c;
  prior_prev_ << -a, 0, -a * dt_ - b, 0,  //
      0, -a, 0, -a * dt_ - b,             //
      0, 0, -c, 0,                        //
      0, 0, 0, -c;
  prior_cur_ *= s;
  prior_prev_ *= s;
}

int LeastSquaresModel::residual_count() const {
  return 6 + 4 * (knots_ - 1) + knots_ * static_cast<int>(problem_.obstacles.size());
}

Eigen::VectorXd LeastSquaresModel::Residuals(const Eigen::VectorXd& z) const {
  Eigen::VectorXd r(residual_count());
  const int n = knots_;
  r.segment<2>(0) = start_weight_ * z.segment<2>(0);
  r.segment<2>(2) = start_weight_ * z.segment<2>(2);
  r.segment<2>(4) = z.segment<2>(4 * (n - 1)) - problem_.subgoal;
  int row = 6;
  for (int i = 1; i < n; ++i, row += 4)
    r.segment<4>(row) = prior_prev_ * z.segment<4>(4 * (i - 1)) + prior_cur_ * z.segment<4>(4 * i);
  for (int j = 0; j < n; ++j) {
    const Vec2 p = z.segment<2>(4 * j);
    for (const Vec2& o : problem_.obstacles) {
      const double d = (p - o).norm();
      r(row++) = lambda_ * std::max(0.0, hinge_radius_ - d);
    }
  }
  return r;
}

CostTerms LeastSquaresModel::Cost(const Eigen::VectorXd& z) const {
  CostTerms c;
  const int n = knots_;
  c.start = start_weight_ * start_weight_ * z.segment<4>(0).squaredNorm();
  c.end = (z.segment<2>(4 * (n - 1)) - problem_.subgoal).squaredNorm();
  for (int i = 1; i < n; ++i)
    c.prior +=
        (prior_prev_ * z.segment<4>(4 * (i - 1)) + prior_cur_ * z.segment<4>(4 * i)).squaredNorm();
  for (int j = 0; j < n; ++j) {
    const Vec2 p = z.segment<2>(4 * j);
    for (const Vec2& o : problem_.obstacles) {
      const double h = hinge_radius_ - (p - o).norm();
      if (h > 0) c.hinge += lambda_ * lambda_ * h * h;
    }
  }
  return c;
}

Eigen::MatrixXd LeastSquaresModel::DenseJacobian(const Eigen::VectorXd& z) const {
  const int n = knots_;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(residual_count(), 4 * n);
  J.block<4, 4>(0, 0) = start_weight_ * Mat4::Identity();
  J.block<2, 2>(4, 4 * (n - 1)) = Eigen::Matrix2d::Identity();
  int row = 6;
  for (int i = 1; i < n; ++i, row += 4) {
    J.block<4, 4>(row, 4 * (i - 1)) = prior_prev_;
    J.block<4, 4>(row, 4 * i) = prior_cur_;
  }
  for (int j = 0; j < n; ++j) {
    const Vec2 p = z.segment<2>(4 * j);
    for (const Vec2& o : problem_.obstacles) {
      double d;
      const Vec2 u = Direction(p, o, &d);
      if (d < hinge_radius_) J.block<1, 2>(row, 4 * j) = -lambda_ * u.transpose();
      row++;
    }
  }
  return J;
}

void LeastSquaresModel::Normal(const Eigen::VectorXd& z, BandedSystem* sys) const {
  const int n = knots_;
  sys->diag.assign(n, Mat4::Zero());
  sys->upper.assign(n, Mat4::Zero());
  sys->rhs.assign(n, Vec4::Zero());
  const double w2 = start_weight_ * start_weight_;
  sys->diag[0] += w2 * Mat4::Identity();
  sys->rhs[0] += w2 * z.segment<4>(0);
  sys->diag[n - 1].block<2, 2>(0, 0) += Eigen::Matrix2d::Identity();
  sys->rhs[n - 1].head<2>() += z.segment<2>(4 * (n - 1)) - problem_.subgoal;
  const Mat4 pp = prior_prev_.transpose() * prior_prev_;
  const Mat4 cc = prior_cur_.transpose() * prior_cur_;
  const Mat4 pc = prior_prev_.transpose() * prior_cur_;
  for (int i = 1; i < n; ++i) {
    const Vec4 r = prior_prev_ * z.segment<4>(4 * (i - 1)) + prior_cur_ * z.segment<4>(4 * i);
    sys->diag[i - 1] += pp;
    sys->diag[i] += cc;
    sys->upper[i] += pc;
    sys->rhs[i - 1] += prior_prev_.transpose() * r;
    sys->rhs[i] += prior_cur_.transpose() * r;
  }
  const double l2 = lambda_ * lambda_;
  for (int j = 0; j < n; ++j) {
    const Vec2 p = z.segment<2>(4 * j);
    for (const Vec2& o : problem_.obstacles) {
      double d;
      const Vec2 u = Direction(p, o, &d);
      if (d >= hinge_radius_) continue;
      sys->diag[j].block<2, 2>(0, 0) += l2 * u * u.transpose();
      sys->rhs[j].head<2>() += -l2 * (hinge_radius_ - d) * u;
    }
  }
}

bool SolveBanded(const BandedSystem& sys, double damping, const std::vector<Vec4>& b,
                 Eigen::VectorXd* x) {
  const int n = static_cast<int>(sys.diag.size());
  // Block forward elimination: S_i = D_i - U_i^T S_{i-1}^{-1} U_i, y_i = b_i - U_i^T S_{i-1}^{-1}
  // y_{i-1}.
  std::vector<Eigen::LLT<Mat4>> factor(n);
  std::vector<Vec4> y(n);
  for (int i = 0; i < n; ++i) {
    Mat4 s = sys.diag[i] + damping * Mat4::Identity();
    y[i] = b[i];
    if (i > 0) {
      const Mat4 t = factor[i - 1].solve(sys.upper[i]);  // S_{i-1}^{-1} U_i
      s.noalias() -= sys.upper[i].transpose() * t;
      y[i] -= t.transpose() * y[i - 1];
    }
    factor[i].compute(s);
    if (factor[i].info() != Eigen::Success) return false;
  }
  x->resize(4 * n);
  Vec4 next = factor[n - 1].solve(y[n - 1]);
  x->segment<4>(4 * (n - 1)) = next;
  for (int i = n - 2; i >= 0; --i) {
    next = factor[i].solve(y[i] - sys.upper[i + 1] * next);
    x->segment<4>(4 * i) = next;
  }
  return true;
}

std::vector<Vec2> KnotPositions(const Eigen::VectorXd& z) {
  std::vector<Vec2> p(z.size() / 4);
  for (size_t i = 0; i < p.size(); ++i) p[i] = z.segment<2>(4 * i);
  return p;
}

Eigen::VectorXd StateFromPositions(const std::vector<Vec2>& positions, double dt_s) {
  const int n = static_cast<int>(positions.size());
  Eigen::VectorXd z(4 * n);
  for (int i = 0; i < n; ++i) {
    z.segment<2>(4 * i) = positions[i];
    const int a = std::min(i, n - 2);
    z.segment<2>(4 * i + 2) = (positions[a + 1] - positions[a]) / dt_s;
  }
  return z;
}

Clearance ComputeClearance(const std::vector<Vec2>& waypoints, const std::vector<Vec2>& obstacles) {
  Clearance c;
  c.min_m = std::numeric_limits<double>::infinity();
  for (size_t j = 0; j < waypoints.size(); ++j)
    for (size_t o = 0; o < obstacles.size(); ++o) {
      const double d = (waypoints[j] - obstacles[o]).norm();
      if (d < c.min_m) {
        c.min_m = d;
        c.waypoint = static_cast<int>(j);
        c.obstacle = static_cast<int>(o);
      }
    }
  return c;
}

}  // namespace semdp
