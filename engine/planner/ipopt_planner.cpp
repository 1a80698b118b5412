#include "engine/planner/ipopt_planner.h"

#include <functional>

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpTNLP.hpp>

#include "engine/core/clock.h"
#include "engine/core/error.h"
#include "engine/planner/least_squares.h"

namespace semdp {
namespace {

using Ipopt::Index;
using Ipopt::Number;

const char* StatusName(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    default:
      return "Internal_Error";
  }
}

// The NLP. The objective is |A x + c|^2 with A, c taken from the lm model's (affine) end and
// prior residuals at lambda = 1 with knot 0 held at zero.
class TrajectoryNlp : public Ipopt::TNLP {
 public:
  // pairs: the (knot 1..N-1, obstacle index) constraints this solve includes.
  // stop: polled at every Ipopt iteration; true ends the solve (User_Requested_Stop).
  TrajectoryNlp(const PlanProblem& p, const std::vector<Vec2>& init,
                std::vector<std::pair<int, int>> pairs, std::function<bool()> stop = {})
      : p_(p), init_(init), pairs_(std::move(pairs)), stop_(std::move(stop)) {
    PlanProblem free = p;
    free.obstacles.clear();
    const LeastSquaresModel model(free, 1.0, 0.0);
    const int n_all = 4 * p.waypoints;
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n_all);
    const Eigen::MatrixXd J = model.DenseJacobian(zero);
    const Eigen::VectorXd r0 = model.Residuals(zero);
    const int rows = static_cast<int>(J.rows()) - 4;  // drop the start residuals
    n_ = n_all - 4;
    A_ = J.block(4, 4, rows, n_);
    c_ = r0.tail(rows);
    hess_f_ = 2.0 * A_.transpose() * A_;
    m_ = static_cast<int>(pairs_.size());
  }

  int n() const { return n_; }
  int m() const { return m_; }
  const Eigen::VectorXd& solution() const { return x_final_; }
  const std::vector<IpoptIteration>& iterations() const { return iterations_; }

  // Position of knot k (1..N-1) inside x.
  static int PosIndex(int knot) { return 4 * (knot - 1); }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = n_;
    m = m_;
    nnz_jac = 2 * m_;
    const int knots = p_.waypoints - 1;
    nnz_h = 10 * knots + 16 * (knots - 1);
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = -2e19;
      x_u[i] = 2e19;
    }
    for (Index i = 0; i < m; ++i) {
      g_l[i] = p_.eps_m * p_.eps_m;
      g_u[i] = 2e19;
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    if (init_x) {
      const double dt = p_.horizon_s / (p_.waypoints - 1);
      const Eigen::VectorXd z = StateFromPositions(init_, dt);
      for (Index i = 0; i < n; ++i) x[i] = z(4 + i);
    }
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    f = (A_ * Eigen::Map<const Eigen::VectorXd>(x, n) + c_).squaredNorm();
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    Eigen::Map<Eigen::VectorXd>(grad, n) =
        2.0 * A_.transpose() * (A_ * Eigen::Map<const Eigen::VectorXd>(x, n) + c_);
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    for (int row = 0; row < m_; ++row) {
      const auto [j, o] = pairs_[row];
      g[row] = (Vec2(x[PosIndex(j)], x[PosIndex(j) + 1]) - p_.obstacles[o]).squaredNorm();
    }
    return true;
  }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* rows, Index* cols,
                  Number* values) override {
    for (int row = 0; row < m_; ++row) {
      const auto [j, o] = pairs_[row];
      const int k = 2 * row;
      if (values == nullptr) {
        rows[k] = rows[k + 1] = row;
        cols[k] = PosIndex(j);
        cols[k + 1] = PosIndex(j) + 1;
      } else {
        values[k] = 2.0 * (x[PosIndex(j)] - p_.obstacles[o].x());
        values[k + 1] = 2.0 * (x[PosIndex(j) + 1] - p_.obstacles[o].y());
      }
    }
    return true;
  }

  bool eval_h(Index, const Number*, bool, Number obj_factor, Index, const Number* lambda, bool,
              Index, Index* rows, Index* cols, Number* values) override {
    const int knots = p_.waypoints - 1;
    // Constraint curvature: 2 * the sum of each knot's multipliers, on its px and py.
    std::vector<double> knot_mult(knots, 0.0);
    if (values != nullptr)
      for (int row = 0; row < m_; ++row) knot_mult[pairs_[row].first - 1] += lambda[row];
    int k = 0;
    for (int b = 0; b < knots; ++b) {
      const double mult = knot_mult[b];
      for (int r = 0; r < 4; ++r) {
        if (b > 0) {
          for (int c = 0; c < 4; ++c) {  // block (b, b-1)
            if (values == nullptr) {
              rows[k] = 4 * b + r;
              cols[k] = 4 * (b - 1) + c;
            } else {
              values[k] = obj_factor * hess_f_(4 * b + r, 4 * (b - 1) + c);
            }
            k++;
          }
        }
        for (int c = 0; c <= r; ++c) {  // lower triangle of block (b, b)
          if (values == nullptr) {
            rows[k] = 4 * b + r;
            cols[k] = 4 * b + c;
          } else {
            values[k] =
                obj_factor * hess_f_(4 * b + r, 4 * b + c) + (r == c && r < 2 ? 2.0 * mult : 0.0);
          }
          k++;
        }
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    x_final_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number obj, Number inf_pr,
                             Number inf_du, Number mu, Number, Number, Number, Number, Index,
                             const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    iterations_.push_back({static_cast<int>(iter), obj, inf_pr, inf_du, mu, 0});
    return !(stop_ && stop_());
  }

 private:
  const PlanProblem& p_;
  std::vector<Vec2> init_;
  std::vector<std::pair<int, int>> pairs_;
  int n_ = 0, m_ = 0;
  Eigen::MatrixXd A_, hess_f_;
  Eigen::VectorXd c_, x_final_;
  std::vector<IpoptIteration> iterations_;
  std::function<bool()> stop_;
};

}  // namespace

struct IpoptPlanner::App {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
};

IpoptPlanner::IpoptPlanner() : app_(std::make_unique<App>()) {
  app_->app = IpoptApplicationFactory();
  auto& o = *app_->app->Options();
  o.SetStringValue("sb", "yes");  // no banner
  o.SetIntegerValue("print_level", 0);
  o.SetStringValue("hessian_approximation", "exact");
  o.SetStringValue("linear_solver", "mumps");
  o.SetNumericValue("tol", 1e-7);
  o.SetNumericValue("constr_viol_tol", 1e-8);
  o.SetIntegerValue("max_iter", 500);
  o.SetNumericValue("max_cpu_time", 10.0);
  if (app_->app->Initialize() != Ipopt::Solve_Succeeded) ThrowRuntime("Ipopt failed to initialise");
}

IpoptPlanner::~IpoptPlanner() = default;

namespace {

// Constraint screening. A pair (knot, obstacle) enters the NLP when the knot's current guess
// lies within eps' + kScreenRadiusM of the point; after each solve every left-out pair is
// checked, and the solve repeats with the ones the plan came near. A final plan that keeps
// every left-out pair clear is a KKT point of the full problem (those constraints are inactive),
// so the answer is exact; the NLP is just 10-50x smaller. If the set has not settled after
// kMaxScreenPasses solves, a last solve takes every pair.
constexpr double kScreenRadiusM = 0.5;
constexpr double kRescreenSlackM = 0.15;
constexpr int kMaxScreenPasses = 6;

void AddNearPairs(const std::vector<Vec2>& waypoints, const std::vector<Vec2>& obstacles,
                  double radius_m, std::vector<std::vector<char>>* in_set,
                  std::vector<std::pair<int, int>>* pairs, int* added) {
  *added = 0;
  for (int j = 1; j < static_cast<int>(waypoints.size()); ++j)
    for (int o = 0; o < static_cast<int>(obstacles.size()); ++o)
      if (!(*in_set)[j][o] && (waypoints[j] - obstacles[o]).norm() < radius_m) {
        (*in_set)[j][o] = 1;
        pairs->emplace_back(j, o);
        ++*added;
      }
}

std::vector<std::pair<int, int>> AllPairs(const PlanProblem& p) {
  std::vector<std::pair<int, int>> pairs;
  for (int j = 1; j < p.waypoints; ++j)
    for (int o = 0; o < static_cast<int>(p.obstacles.size()); ++o) pairs.emplace_back(j, o);
  return pairs;
}

}  // namespace

PlanResult IpoptPlanner::Plan(const PlanProblem& p, const PlannerSettings& s) {
  ValidatePlanInput(p, s);
  const double t0 = NowSeconds();
  const bool warm = s.init == InitMode::kWarm;
  std::vector<Vec2> guess = InitialWaypoints(p, warm ? InitMode::kWarm : InitMode::kStraight);
  const std::vector<Vec2> first_guess = guess;
  auto& o = *app_->app->Options();

  PlanRound round;
  std::vector<std::vector<char>> in_set(p.waypoints, std::vector<char>(p.obstacles.size(), 0));
  std::vector<std::pair<int, int>> pairs;
  int added = 0;
  AddNearPairs(guess, p.obstacles, p.eps_m + kScreenRadiusM, &in_set, &pairs, &added);
  Eigen::VectorXd x;
  Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
  std::string stopped;
  for (int pass = 0; pass <= kMaxScreenPasses; ++pass) {
    if (pass == kMaxScreenPasses) {  // screening did not settle: solve the full problem
      pairs = AllPairs(p);
      added = 0;
    }
    // Every pass starts from the same first guess: a later solution may violate the pairs just
    // added, and a start that keeps them (the lm plan, when warm) is worth more than proximity.
    o.SetNumericValue("mu_init", warm ? 1e-4 : 0.1);
    o.SetNumericValue("bound_push", warm ? 1e-6 : 1e-2);
    Ipopt::SmartPtr<TrajectoryNlp> nlp =
        new TrajectoryNlp(p, first_guess, pairs, [&s, t0] { return !StopReason(s, t0).empty(); });
    status = app_->app->OptimizeTNLP(nlp);
    for (IpoptIteration it : nlp->iterations()) {
      it.pass = pass;
      round.ipopt_iterations.push_back(it);
    }
    round.ipopt_passes = pass + 1;
    x = nlp->solution();
    if (x.size() != nlp->n()) break;  // Ipopt gave no point at all
    for (int j = 1; j < p.waypoints; ++j)
      guess[j] = Vec2(x(TrajectoryNlp::PosIndex(j)), x(TrajectoryNlp::PosIndex(j) + 1));
    stopped = StopReason(s, t0);
    if (pass == kMaxScreenPasses || !stopped.empty()) break;
    AddNearPairs(guess, p.obstacles, p.eps_m + kRescreenSlackM, &in_set, &pairs, &added);
    if (added == 0) break;
  }

  PlanResult result;
  result.trace.solver = "ipopt";
  result.trace.preset = warm ? "warm" : "cold";
  result.trace.stopped = stopped;
  round.ipopt_status = StatusName(status);
  round.ipopt_constraints = static_cast<int>(pairs.size());
  round.iterations = static_cast<int>(round.ipopt_iterations.size());
  round.waypoints = guess;  // the last solution (or the initial guess if Ipopt gave none)
  round.waypoints[0] = Vec2::Zero();
  Eigen::VectorXd z = Eigen::VectorXd::Zero(4 * p.waypoints);  // knot 0 is fixed at zero
  if (x.size() == 4 * (p.waypoints - 1))
    z.tail(x.size()) = x;
  else
    z = StateFromPositions(round.waypoints, p.horizon_s / (p.waypoints - 1));
  round.cost = LeastSquaresModel(p, 1.0, p.eps_m).Cost(z);
  round.clearance = ComputeClearance(round.waypoints, p.obstacles);
  round.feasible = round.clearance.min_m >= p.eps_m - kFeasibilityToleranceM;
  round.ms = 1e3 * (NowSeconds() - t0);
  result.waypoints_ego = round.waypoints;
  result.clearance = round.clearance;
  result.feasible = round.feasible;
  result.trace.rounds.push_back(std::move(round));
  FillWorldFrame(p, &result);
  result.trace.ms_total = 1e3 * (NowSeconds() - t0);
  return result;
}

IpoptPlanner::Derivatives IpoptPlanner::Evaluate(const PlanProblem& p, const Eigen::VectorXd& x,
                                                 double obj_factor,
                                                 const Eigen::VectorXd& multipliers) {
  TrajectoryNlp nlp(p, std::vector<Vec2>(p.waypoints, Vec2::Zero()), AllPairs(p));
  Index n, m, nnz_jac, nnz_h;
  Ipopt::TNLP::IndexStyleEnum style;
  nlp.get_nlp_info(n, m, nnz_jac, nnz_h, style);
  Derivatives d;
  d.x = x;
  nlp.eval_f(n, x.data(), true, d.f);
  d.grad_f.resize(n);
  nlp.eval_grad_f(n, x.data(), true, d.grad_f.data());
  d.g.resize(m);
  nlp.eval_g(n, x.data(), true, m, d.g.data());
  std::vector<Index> rows(nnz_jac), cols(nnz_jac);
  std::vector<Number> vals(nnz_jac);
  nlp.eval_jac_g(n, x.data(), true, m, nnz_jac, rows.data(), cols.data(), nullptr);
  nlp.eval_jac_g(n, x.data(), true, m, nnz_jac, nullptr, nullptr, vals.data());
  d.jac_g = Eigen::MatrixXd::Zero(m, n);
  for (Index k = 0; k < nnz_jac; ++k) d.jac_g(rows[k], cols[k]) += vals[k];
  rows.assign(nnz_h, 0);
  cols.assign(nnz_h, 0);
  vals.assign(nnz_h, 0);
  nlp.eval_h(n, x.data(), true, obj_factor, m, multipliers.data(), true, nnz_h, rows.data(),
             cols.data(), nullptr);
  nlp.eval_h(n, x.data(), true, obj_factor, m, multipliers.data(), true, nnz_h, nullptr, nullptr,
             vals.data());
  d.hess_lag = Eigen::MatrixXd::Zero(n, n);
  for (Index k = 0; k < nnz_h; ++k) {
    d.hess_lag(rows[k], cols[k]) += vals[k];
    if (rows[k] != cols[k]) d.hess_lag(cols[k], rows[k]) += vals[k];
  }
  return d;
}

}  // namespace semdp
