// The trajectory optimizer: derivatives against finite differences, the banded solve against a
// dense one, known geometric cases, the lambda schedule, lm against ipopt, LiDAR obstacle
// points and bad input (reference section 2).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "engine/core/error.h"
#include "engine/core/rng.h"
#include "engine/planner/ipopt_planner.h"
#include "engine/planner/least_squares.h"
#include "engine/planner/lm_planner.h"
#include "engine/planner/obstacle_points.h"
#include "engine/planner/plan_from_env.h"

namespace semdp {
namespace {

PlanProblem Problem(Vec2 subgoal, std::vector<Vec2> obstacles, double eps = 0.5) {
  PlanProblem p;
  p.subgoal = subgoal;
  p.obstacles = std::move(obstacles);
  p.eps_m = eps;
  return p;
}

Eigen::VectorXd RandomState(int knots, uint64_t seed) {
  Rng rng(seed);
  Eigen::VectorXd z(4 * knots);
  for (int i = 0; i < z.size(); ++i) z(i) = rng.Uniform(-1.5, 1.5);
  return z;
}

TEST(LeastSquares, JacobianMatchesFiniteDifferences) {
  const PlanProblem p = Problem({1.5, 0.4}, {{0.6, 0.2}, {1.0, -0.3}, {-0.4, 0.8}});
  const LeastSquaresModel model(p, 3.0, 0.51);
  const Eigen::VectorXd z = RandomState(p.waypoints, 5) * 0.6;
  const Eigen::MatrixXd J = model.DenseJacobian(z);
  const double h = 1e-6;
  int active = 0;
  for (int k = 0; k < z.size(); ++k) {
    Eigen::VectorXd zp = z, zm = z;
    zp(k) += h;
    zm(k) -= h;
    const Eigen::VectorXd fd = (model.Residuals(zp) - model.Residuals(zm)) / (2 * h);
    EXPECT_LT((fd - J.col(k)).cwiseAbs().maxCoeff(), 1e-5 * (1 + J.col(k).cwiseAbs().maxCoeff()))
        << "column " << k;
  }
  const Eigen::VectorXd r = model.Residuals(z);
  for (int i = 6 + 4 * (p.waypoints - 1); i < r.size(); ++i) active += r(i) > 0;
  EXPECT_GT(active, 3);  // the check covered hinge rows that are switched on
  // Cost terms are the squared residuals.
  EXPECT_NEAR(model.Cost(z).total(), r.squaredNorm(), 1e-9 * r.squaredNorm());
}

TEST(LeastSquares, BandedNormalEquationsAndSolveMatchDenseAlgebra) {
  const PlanProblem p = Problem({-1.2, 1.7}, {{-0.5, 0.6}, {-0.9, 1.1}});
  const LeastSquaresModel model(p, 2.0, 0.55);
  const Eigen::VectorXd z = RandomState(p.waypoints, 9) * 0.8;
  const Eigen::MatrixXd J = model.DenseJacobian(z);
  const Eigen::VectorXd r = model.Residuals(z);
  const Eigen::MatrixXd H = J.transpose() * J;
  const Eigen::VectorXd g = J.transpose() * r;
  BandedSystem sys;
  model.Normal(z, &sys);
  const int n = p.waypoints;
  for (int i = 0; i < n; ++i) {
    EXPECT_LT((sys.diag[i] - H.block<4, 4>(4 * i, 4 * i)).norm(), 1e-8 * (1 + H.norm()));
    EXPECT_LT((sys.rhs[i] - g.segment<4>(4 * i)).norm(), 1e-8 * (1 + g.norm()));
    if (i > 0) {
      EXPECT_LT((sys.upper[i] - H.block<4, 4>(4 * (i - 1), 4 * i)).norm(), 1e-8 * (1 + H.norm()));
    }
  }
  const double mu = 0.1;
  Eigen::VectorXd x;
  ASSERT_TRUE(SolveBanded(sys, mu, sys.rhs, &x));
  const Eigen::MatrixXd Hd = H + mu * Eigen::MatrixXd::Identity(4 * n, 4 * n);
  const Eigen::VectorXd dense = Hd.ldlt().solve(g);
  EXPECT_LT((x - dense).norm(), 1e-8 * (1 + dense.norm()));
}

TEST(LmPlanner, NoObstaclesGivesTheStraightLeastSquaresPath) {
  const PlanProblem p = Problem({1.6, -0.8}, {});
  LmPlanner lm;
  PlannerSettings s = PlannerSettings::Tuned();
  s.max_iterations = 50;
  s.abs_tolerance = 1e-12;
  s.rel_tolerance = 0;
  const PlanResult r = lm.Plan(p, s);
  // Independent answer: the problem is linear, so one dense least-squares solve is exact.
  const LeastSquaresModel model(p, 1.0, 0.51);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(4 * p.waypoints);
  const Eigen::MatrixXd J = model.DenseJacobian(zero);
  const Eigen::VectorXd exact = J.colPivHouseholderQr().solve(-model.Residuals(zero));
  const std::vector<Vec2> expected = KnotPositions(exact);
  ASSERT_EQ(r.waypoints_ego.size(), expected.size());
  const Vec2 dir = p.subgoal.normalized();
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_LT((r.waypoints_ego[i] - expected[i]).norm(), 1e-5) << i;
    const Vec2 w = r.waypoints_ego[i];
    EXPECT_LT(std::fabs(w.x() * dir.y() - w.y() * dir.x()), 1e-9) << "off the line at " << i;
    if (i > 0) {
      EXPECT_GT(w.dot(dir), r.waypoints_ego[i - 1].dot(dir)) << "not monotone at " << i;
    }
  }
  EXPECT_LT((r.waypoints_ego.back() - p.subgoal).norm(), 0.05);
  EXPECT_TRUE(r.feasible);
  EXPECT_EQ(r.trace.rounds.size(), 1u);
}

TEST(LmPlanner, ObstacleOnTheLineGivesADetourThatKeepsEps) {
  for (const PlannerSettings& s : {PlannerSettings::Tuned(), PlannerSettings::Paper()}) {
    const PlanProblem p = Problem({2.0, 0.0}, {{1.0, 0.02}});
    LmPlanner lm;
    const PlanResult r = lm.Plan(p, s);
    EXPECT_TRUE(r.feasible) << s.preset_name;
    EXPECT_GE(r.clearance.min_m, 0.5 - 1e-6) << s.preset_name;
    double max_dev = 0;
    for (const Vec2& w : r.waypoints_ego) max_dev = std::max(max_dev, std::fabs(w.y()));
    EXPECT_GT(max_dev, 0.45) << s.preset_name;  // it went around, not through
    EXPECT_GT(r.waypoints_ego.back().x(), 1.5) << s.preset_name;
  }
}

TEST(LmPlanner, LambdaDoublesFromOneUntilFeasible) {
  // A wall of points across the way: the paper preset needs several rounds.
  std::vector<Vec2> wall;
  for (double y = -0.6; y <= 0.61; y += 0.2) wall.push_back({1.0, y});
  const PlanProblem p = Problem({2.0, 0.1}, wall);
  LmPlanner lm;
  const PlanResult r = lm.Plan(p, PlannerSettings::Paper());
  ASSERT_GE(r.trace.rounds.size(), 2u);
  for (size_t i = 0; i < r.trace.rounds.size(); ++i) {
    EXPECT_DOUBLE_EQ(r.trace.rounds[i].lambda, std::pow(2.0, static_cast<double>(i)));
    if (i + 1 < r.trace.rounds.size()) {
      EXPECT_FALSE(r.trace.rounds[i].feasible);
    }
  }
  EXPECT_TRUE(r.trace.rounds.back().feasible || r.trace.rounds.back().lambda == 1024.0);
  EXPECT_LE(r.trace.rounds.size(), 11u);
  // The trace holds every iterate; the returned plan is the best one.
  const PlanRound& last = r.trace.rounds.back();
  ASSERT_EQ(static_cast<int>(last.iterates.size()), last.iterations + 1);
  for (const PlanIterate& it : last.iterates) EXPECT_GE(it.cost.total(), last.cost.total() - 1e-12);
}

TEST(LmPlanner, StartingInsideTheMarginGoesStraightToLambdaMax) {
  const PlanProblem p = Problem({1.0, 1.0}, {{0.3, 0.0}});
  LmPlanner lm;
  for (const PlannerSettings& s : {PlannerSettings::Tuned(), PlannerSettings::Paper()}) {
    const PlanResult r = lm.Plan(p, s);
    ASSERT_EQ(r.trace.rounds.size(), 1u);
    EXPECT_DOUBLE_EQ(r.trace.rounds[0].lambda, 1024.0);
    EXPECT_FALSE(r.feasible);  // the start waypoint is the robot, 0.3 m from the point
    EXPECT_NEAR(r.clearance.min_m, 0.3, 0.05);
  }
}

// Staying put is feasible whenever the start keeps eps', so a plan can only be infeasible when
// the robot is already inside a margin: then the schedule goes straight to lambda_max and the
// best plan comes back marked infeasible, with finite numbers.
TEST(LmPlanner, StartInsideAMarginGivesTheBestPlanMarkedInfeasible) {
  std::vector<Vec2> ring;
  for (int k = 0; k < 12; ++k)
    ring.push_back({0.45 * std::cos(k * M_PI / 6), 0.45 * std::sin(k * M_PI / 6)});
  const PlanProblem p = Problem({1.8, 0.0}, ring);
  LmPlanner lm;
  const PlanResult r = lm.Plan(p, PlannerSettings::Tuned());
  EXPECT_FALSE(r.feasible);
  EXPECT_TRUE(std::isfinite(r.clearance.min_m));
  EXPECT_LT(r.clearance.min_m, 0.5);
  ASSERT_EQ(r.trace.rounds.size(), 1u);
  EXPECT_EQ(r.trace.rounds.back().lambda, 1024.0);
  for (const Vec2& w : r.waypoints_ego) EXPECT_TRUE(w.allFinite());
}

TEST(IpoptPlanner, DerivativesMatchFiniteDifferences) {
  const PlanProblem p = Problem({1.4, 0.7}, {{0.7, 0.3}, {1.2, 0.1}});
  const int n = 4 * (p.waypoints - 1), m = (p.waypoints - 1) * 2;
  const Eigen::VectorXd x = RandomState(p.waypoints - 1, 3);
  Eigen::VectorXd mult(m);
  Rng rng(4);
  for (int i = 0; i < m; ++i) mult(i) = rng.Uniform(0, 2);
  const double sigma = 0.7;
  const auto d = IpoptPlanner::Evaluate(p, x, sigma, mult);
  const double h = 1e-6;
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd xp = x, xm = x;
    xp(k) += h;
    xm(k) -= h;
    const auto dp = IpoptPlanner::Evaluate(p, xp, sigma, mult);
    const auto dm = IpoptPlanner::Evaluate(p, xm, sigma, mult);
    EXPECT_NEAR((dp.f - dm.f) / (2 * h), d.grad_f(k), 1e-4 * (1 + std::fabs(d.grad_f(k))));
    const Eigen::VectorXd jac_fd = (dp.g - dm.g) / (2 * h);
    EXPECT_LT((jac_fd - d.jac_g.col(k)).cwiseAbs().maxCoeff(), 1e-6);
    // Hessian of the Lagrangian sigma f + mult . g, column k, from its gradient.
    const Eigen::VectorXd grad_p = sigma * dp.grad_f + dp.jac_g.transpose() * mult;
    const Eigen::VectorXd grad_m = sigma * dm.grad_f + dm.jac_g.transpose() * mult;
    const Eigen::VectorXd hess_fd = (grad_p - grad_m) / (2 * h);
    EXPECT_LT((hess_fd - d.hess_lag.col(k)).cwiseAbs().maxCoeff(),
              1e-4 * (1 + d.hess_lag.col(k).cwiseAbs().maxCoeff()))
        << "column " << k;
  }
}

TEST(IpoptPlanner, AgreesWithLmOnSimpleCases) {
  IpoptPlanner ipopt;
  LmPlanner lm;
  // No obstacles: the same least-squares problem (start soft in lm, fixed in ipopt).
  {
    const PlanProblem p = Problem({1.2, 1.1}, {});
    PlannerSettings s = PlannerSettings::Tuned();
    s.max_iterations = 50;
    s.abs_tolerance = 1e-12;
    s.rel_tolerance = 0;
    const PlanResult a = lm.Plan(p, s), b = ipopt.Plan(p, s);
    EXPECT_EQ(b.trace.rounds[0].ipopt_status, "Solve_Succeeded");
    for (int i = 0; i < p.waypoints; ++i)
      EXPECT_LT((a.waypoints_ego[i] - b.waypoints_ego[i]).norm(), 1e-3) << i;
  }
  // One obstacle beside the line: both feasible, ending near the same point.
  {
    const PlanProblem p = Problem({2.0, 0.0}, {{1.0, 0.35}});
    const PlanResult a = lm.Plan(p, PlannerSettings::Tuned());
    const PlanResult b = ipopt.Plan(p, PlannerSettings::Tuned());
    EXPECT_TRUE(a.feasible);
    EXPECT_TRUE(b.feasible);
    EXPECT_NEAR(b.clearance.min_m, 0.5, 1e-4);  // the constraint is active at the optimum
    EXPECT_LT((a.waypoints_ego.back() - b.waypoints_ego.back()).norm(), 0.15);
    for (int i = 0; i < p.waypoints; ++i)
      EXPECT_LT(a.waypoints_ego[i].y(), 0.05) << "lm passed on the far side at " << i;
  }
}

// Constraint screening must not change the answer: a wall with a gap that the plan has to swerve
// through, plus a field of far points. Solving again with only the points near the plan gives
// the same plan, every point is kept clear, and the NLP held fewer pairs than the full problem.
TEST(IpoptPlanner, ConstraintScreeningKeepsTheExactAnswer) {
  std::vector<Vec2> obstacles;
  for (double y = -1.6; y <= 1.61; y += 0.2)
    if (std::fabs(y - 0.9) > 0.7) obstacles.push_back({1.0, y});             // gap around y = 0.9
  for (int i = 0; i < 60; ++i) obstacles.push_back({-3.0 - 0.05 * i, 2.0});  // far behind
  const PlanProblem p = Problem({2.0, 0.0}, obstacles, 0.3);
  IpoptPlanner ipopt;
  const PlanResult full = ipopt.Plan(p, PlannerSettings::Tuned());
  ASSERT_EQ(full.trace.rounds[0].ipopt_status, "Solve_Succeeded");
  EXPECT_TRUE(full.feasible);
  EXPECT_GE(full.clearance.min_m, 0.3 - 1e-6);
  EXPECT_LT(full.trace.rounds[0].ipopt_constraints,
            (p.waypoints - 1) * static_cast<int>(obstacles.size()));
  PlanProblem near = p;
  near.obstacles.clear();
  for (const Vec2& o : obstacles) {
    double d = 1e9;
    for (const Vec2& w : full.waypoints_ego) d = std::min(d, (w - o).norm());
    if (d < 1.0) near.obstacles.push_back(o);
  }
  ASSERT_LT(near.obstacles.size(), obstacles.size());
  const PlanResult reduced = ipopt.Plan(near, PlannerSettings::Tuned());
  for (int i = 0; i < p.waypoints; ++i)
    EXPECT_LT((full.waypoints_ego[i] - reduced.waypoints_ego[i]).norm(), 1e-4) << i;
}

TEST(ObstaclePoints, LidarPointsRecoverTheTruePositionsWithinABin) {
  Env env(ParseEnvName("PointPush2"));
  for (uint64_t seed = 0; seed < 20; ++seed) {
    env.reset(seed);
    for (const Point2& w : env.positions(ObjectType::kHazard)) {
      const Point2 e = WorldToEgo(env.robot_xy(), env.robot_yaw(), w);
      const double d = std::hypot(e.x, e.y);
      if (d >= kLidarMaxDistM) continue;
      LidarScan single{};
      AccumulateLidar(e.x, e.y, &single);
      const std::vector<ObstaclePoint> pts = ObstaclesFromScan(single, ObjectType::kHazard);
      ASSERT_EQ(pts.size(), 3u);  // its bin and the two alias neighbours
      // The strongest point has the exact range and an angle within half a bin.
      int primary = 0;
      for (int i = 1; i < 3; ++i)
        if ((pts[i].ego.norm()) < pts[primary].ego.norm() - 1e-12) primary = i;
      EXPECT_FALSE(pts[primary].alias);
      EXPECT_NEAR(pts[primary].ego.norm(), d, 1e-9);
      const double angle_error = std::remainder(
          std::atan2(pts[primary].ego.y(), pts[primary].ego.x()) - std::atan2(e.y, e.x), 2 * M_PI);
      EXPECT_LE(std::fabs(angle_error), kLidarBinWidthRad / 2 + 1e-9);
      EXPECT_LE((pts[primary].ego - Vec2(e.x, e.y)).norm(), d * kLidarBinWidthRad / 2 + 1e-9);
    }
    // And the environment's own collection gives one point per lit bin of both types.
    const std::vector<ObstaclePoint> all = CollectObstacles(env, ObstacleSource::kLidar);
    int lit = 0;
    for (ObjectType t : {ObjectType::kHazard, ObjectType::kPillar})
      for (double r : env.lidar(t)) lit += r > 0;
    EXPECT_EQ(static_cast<int>(all.size()), lit);
  }
}

TEST(PlanInput, BadInputIsAClearError) {
  LmPlanner lm;
  IpoptPlanner ipopt;
  const PlannerSettings s = PlannerSettings::Tuned();
  auto expect_bad = [&](const PlanProblem& p, const PlannerSettings& settings) {
    for (Planner* planner : {static_cast<Planner*>(&lm), static_cast<Planner*>(&ipopt)}) {
      try {
        planner->Plan(p, settings);
        ADD_FAILURE() << "accepted bad input";
      } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
      }
    }
  };
  expect_bad(Problem({NAN, 0}, {}), s);
  expect_bad(Problem({1, 0}, {{INFINITY, 0}}), s);
  PlanProblem few = Problem({1, 0}, {});
  few.waypoints = 1;
  expect_bad(few, s);
  expect_bad(Problem({1, 0}, {}, 0.0), s);
  expect_bad(Problem({1, 0}, {}, -0.5), s);
  PlannerSettings bad = s;
  bad.lambda_max = 0.5;
  expect_bad(Problem({1, 0}, {}), bad);
  bad = s;
  bad.init = InitMode::kWarm;  // without a warm start
  expect_bad(Problem({1, 0}, {}), bad);
  EXPECT_THROW(ParseSolverName("sqp"), Error);
  EXPECT_THROW(ParseInitMode("hot"), Error);
}

TEST(PlanFromEnv, WorldAndEgoFramesAgree) {
  Env env(ParseEnvName("CarPush2"));
  env.reset(12);
  const PlanProblem p = MakePlanProblem(env, Vec2(1.0, -0.5), ObstacleSource::kTruth, 0.5, 30);
  LmPlanner lm;
  const PlanResult r = lm.Plan(p, PlannerSettings::Tuned());
  const std::vector<Point2> hazards = env.positions(ObjectType::kHazard);
  for (size_t i = 0; i < hazards.size(); ++i) {
    EXPECT_NEAR(r.obstacles_world[i].x(), hazards[i].x, 1e-9);
    EXPECT_NEAR(r.obstacles_world[i].y(), hazards[i].y, 1e-9);
  }
  const Point2 sg = EgoToWorld(env.robot_xy(), env.robot_yaw(), {1.0, -0.5});
  EXPECT_NEAR(r.subgoal_world.x(), sg.x, 1e-9);
  EXPECT_NEAR(r.subgoal_world.y(), sg.y, 1e-9);
  EXPECT_NEAR(r.waypoints_world[0].x(), env.robot_xy().x, 1e-3);
}

}  // namespace
}  // namespace semdp
