#include "engine/planner/lm_planner.h"

#include <limits>

#include "engine/core/clock.h"

namespace semdp {

LmRoundResult SolveLmRound(const LeastSquaresModel& model, const Eigen::VectorXd& z0,
                           const PlannerSettings& s) {
  LmRoundResult out;
  Eigen::VectorXd z = z0, step;
  CostTerms cost = model.Cost(z);
  double error = 0.5 * cost.total();
  out.z = z;
  out.cost = cost;
  double best_error = error;
  if (s.record_iterates) out.iterates.push_back({KnotPositions(z), cost});
  BandedSystem sys;
  std::vector<Vec4> b;
  for (int it = 1; it <= s.max_iterations; ++it) {
    model.Normal(z, &sys);
    b.resize(sys.rhs.size());
    for (size_t i = 0; i < b.size(); ++i) b[i] = -sys.rhs[i];
    if (!SolveBanded(sys, s.damping, b, &step)) break;  // cannot happen with damping > 0
    z += step;
    cost = model.Cost(z);
    const double new_error = 0.5 * cost.total();
    out.iterations = it;
    if (s.record_iterates) out.iterates.push_back({KnotPositions(z), cost});
    if (new_error < best_error) {
      best_error = new_error;
      out.z = z;
      out.cost = cost;
      out.best_iterate = it;
    }
    const double drop = std::abs(error - new_error);
    const bool converged = drop < s.abs_tolerance || drop < s.rel_tolerance * std::abs(error);
    error = new_error;
    if (converged) break;
  }
  return out;
}

PlanResult LmPlanner::Plan(const PlanProblem& p, const PlannerSettings& s) {
  ValidatePlanInput(p, s);
  const double t_start = NowSeconds();
  PlanResult result;
  result.trace.solver = "lm";
  result.trace.preset = s.preset_name.empty() ? "custom" : s.preset_name;
  const double dt = p.horizon_s / (p.waypoints - 1);

  // lambda_max at once when the robot already is inside some margin.
  double start_clearance = std::numeric_limits<double>::infinity();
  for (const Vec2& o : p.obstacles) start_clearance = std::min(start_clearance, o.norm());
  double lambda = s.adaptive_lambda && start_clearance < p.eps_m ? s.lambda_max : s.lambda0;

  Eigen::VectorXd z_init = StateFromPositions(InitialWaypoints(p, s.init), dt);
  while (true) {
    const double t0 = NowSeconds();
    const LeastSquaresModel model(p, lambda, p.eps_m + s.hinge_margin_m);
    LmRoundResult solved = SolveLmRound(model, z_init, s);
    PlanRound round;
    round.lambda = lambda;
    round.waypoints = KnotPositions(solved.z);
    round.cost = solved.cost;
    round.iterations = solved.iterations;
    round.iterates = std::move(solved.iterates);
    round.best_iterate = solved.best_iterate;
    round.clearance = ComputeClearance(round.waypoints, p.obstacles);
    round.feasible = round.clearance.min_m >= p.eps_m - kFeasibilityToleranceM;
    round.ms = 1e3 * (NowSeconds() - t0);
    result.trace.rounds.push_back(std::move(round));
    const PlanRound& last = result.trace.rounds.back();
    if (!s.adaptive_lambda || last.feasible || lambda * s.escalation > s.lambda_max * (1 + 1e-12))
      break;
    // Rounds take microseconds to milliseconds: a stop is honoured between them.
    result.trace.stopped = StopReason(s, t_start);
    if (!result.trace.stopped.empty()) break;
    lambda *= s.escalation;
    if (s.chain_rounds) z_init = solved.z;
  }
  const PlanRound& final_round = result.trace.rounds.back();
  result.waypoints_ego = final_round.waypoints;
  result.clearance = final_round.clearance;
  result.feasible = final_round.feasible;
  result.lambda = final_round.lambda;
  FillWorldFrame(p, &result);
  result.trace.ms_total = 1e3 * (NowSeconds() - t_start);
  return result;
}

}  // namespace semdp
