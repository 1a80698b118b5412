// semdp.Planner: the SE-MDP trajectory optimizer with every setting the CLI has, planning from
// given obstacle points and a subgoal or from an environment's state; results as plain data.
#include "app/python/py_common.h"
#include "engine/core/error.h"
#include "engine/planner/plan_from_env.h"

namespace semdp::python {
namespace {

std::vector<Vec2> PointsFrom(const Array& a, const char* what) {
  if (a.ndim() != 2 || a.shape(1) != 2)
    ThrowBadInput(std::string(what) + " must have shape (k, 2)");
  std::vector<Vec2> out;
  for (py::ssize_t i = 0; i < a.shape(0); ++i) out.emplace_back(a.at(i, 0), a.at(i, 1));
  return out;
}

Vec2 SubgoalFrom(const Array& subgoal) {
  if (subgoal.ndim() != 1 || subgoal.shape(0) != 2) ThrowBadInput("subgoal must have shape (2,)");
  return Vec2(subgoal.at(0), subgoal.at(1));
}

class PyPlanner {
 public:
  explicit PyPlanner(const LoopSettings& c) : c_(c), planner_(MakePlanner(c.solver)) {}

  py::dict Plan(const Array& obstacles, const Array& subgoal) {
    PlanProblem p;
    p.obstacles = PointsFrom(obstacles, "obstacles");
    p.subgoal = SubgoalFrom(subgoal);
    p.eps_m = c_.eps_m;
    p.waypoints = c_.waypoints;
    PlanResult r;
    {
      py::gil_scoped_release release;
      r = planner_->Plan(p, c_.planner);
    }
    return ResultDict(r);
  }

  py::dict PlanEnv(const PyEnv& env, const Array& subgoal, const std::optional<std::string>& src) {
    const ObstacleSource source = src ? ParseObstacleSource(*src) : c_.obstacles;
    const PlanProblem p =
        MakePlanProblem(env.env(), SubgoalFrom(subgoal), source, c_.eps_m, c_.waypoints);
    PlanResult r;
    {
      py::gil_scoped_release release;
      r = planner_->Plan(p, c_.planner);
    }
    py::dict d = ResultDict(r);
    d["obstacles"] = PointsTo(p.obstacles);
    return d;
  }

  const LoopSettings& config() const { return c_; }

 private:
  LoopSettings c_;
  std::unique_ptr<Planner> planner_;
};

// Mirrors ParsePlannerOptions: a preset, then the overrides given.
std::unique_ptr<PyPlanner> MakePyPlanner(const std::string& solver, const std::string& preset,
                                         double eps, int waypoints, double lambda0,
                                         double lambda_max, double escalation,
                                         std::optional<double> margin,
                                         std::optional<int> iterations,
                                         std::optional<std::string> init, bool fixed_lambda,
                                         const std::string& obstacles) {
  LoopSettings c;
  c.solver = ParseSolverName(solver);
  if (preset == "tuned")
    c.planner = PlannerSettings::Tuned();
  else if (preset == "paper")
    c.planner = PlannerSettings::Paper();
  else
    ThrowBadInput("unknown preset '" + preset + "' (valid: tuned, paper)");
  if (!(eps > 0)) ThrowBadInput("eps must be positive");
  c.eps_m = eps;
  c.waypoints = waypoints;
  c.planner.lambda0 = lambda0;
  c.planner.lambda_max = lambda_max;
  c.planner.escalation = escalation;
  bool custom = lambda0 != 1.0 || lambda_max != 1024.0 || escalation != 2.0;
  if (margin) c.planner.hinge_margin_m = *margin;
  if (iterations) {
    if (*iterations < 1 || *iterations > kMaxPlannerIterations)
      ThrowBadInput("iterations must be within 1.." + std::to_string(kMaxPlannerIterations));
    c.planner.max_iterations = *iterations;
  }
  if (init) c.planner.init = ParseInitMode(*init);
  if (c.planner.init == InitMode::kWarm)
    ThrowBadInput("init 'warm' needs a previous plan; use it from the viewer or the loop");
  if (fixed_lambda) c.planner.adaptive_lambda = false;
  custom = custom || margin || iterations || init || fixed_lambda;
  if (custom) c.planner.preset_name = preset + "+custom";
  c.obstacles = ParseObstacleSource(obstacles);
  // Everything else (waypoint count, ranges, NaN) is checked by the planner, as for the CLI.
  PlanProblem probe;
  probe.subgoal = Vec2(1, 0);
  probe.eps_m = c.eps_m;
  probe.waypoints = c.waypoints;
  ValidatePlanInput(probe, c.planner);
  return std::make_unique<PyPlanner>(c);
}

}  // namespace

py::dict ResultDict(const PlanResult& r, bool with_iterates) {
  py::dict d;
  d["waypoints"] = PointsTo(r.waypoints_ego);
  d["waypoints_world"] = PointsTo(r.waypoints_world);
  d["subgoal_world"] = ToArray({r.subgoal_world.x(), r.subgoal_world.y()});
  d["feasible"] = r.feasible;
  d["lambda"] = r.lambda;
  d["min_clearance"] = r.clearance.min_m;
  d["solver"] = r.trace.solver;
  d["preset"] = r.trace.preset;
  d["solve_ms"] = r.trace.ms_total;
  py::list rounds;
  for (const PlanRound& round : r.trace.rounds) {
    py::dict rd;
    rd["lambda"] = round.lambda;
    rd["feasible"] = round.feasible;
    rd["iterations"] = round.iterations;
    rd["min_clearance"] = round.clearance.min_m;
    rd["ms"] = round.ms;
    rd["waypoints"] = PointsTo(round.waypoints);
    py::dict cost;
    cost["start"] = round.cost.start;
    cost["end"] = round.cost.end;
    cost["prior"] = round.cost.prior;
    cost["hinge"] = round.cost.hinge;
    rd["cost"] = cost;
    if (with_iterates) {
      py::list iterates;
      for (const PlanIterate& it : round.iterates) iterates.append(PointsTo(it.waypoints));
      rd["iterates"] = iterates;
    }
    rounds.append(rd);
  }
  d["rounds"] = rounds;
  return d;
}

LoopSettings SettingsOfPlanner(const py::object& planner) {
  if (planner.is_none()) return {};
  if (!py::isinstance<PyPlanner>(planner)) ThrowBadInput("planner must be a semdp.Planner");
  return planner.cast<const PyPlanner&>().config();
}

void BindPlanner(py::module_& m) {
  py::class_<PyPlanner>(m, "Planner",
                        "The SE-MDP trajectory optimizer (lm or ipopt) with the CLI's settings")
      .def(py::init(&MakePyPlanner), py::arg("solver") = "lm", py::arg("preset") = "tuned",
           py::arg("eps") = 0.5, py::arg("waypoints") = 30, py::arg("lambda0") = 1.0,
           py::arg("lambda_max") = 1024.0, py::arg("escalation") = 2.0,
           py::arg("margin") = py::none(), py::arg("iterations") = py::none(),
           py::arg("init") = py::none(), py::arg("fixed_lambda") = false,
           py::arg("obstacles") = "lidar",
           "Planner(solver='lm', preset='tuned', eps=0.5, waypoints=30, lambda0=1, "
           "lambda_max=1024, escalation=2, margin=None, iterations=None, init=None, "
           "fixed_lambda=False, obstacles='lidar'): as `semdp plan`'s options")
      .def("plan", &PyPlanner::Plan, py::arg("obstacles"), py::arg("subgoal"),
           "plan(obstacles (k, 2), subgoal (2,)) in the ego frame -> dict with the waypoints "
           "and the whole trace")
      .def("plan_env", &PyPlanner::PlanEnv, py::arg("env"), py::arg("subgoal"),
           py::arg("obstacles") = py::none(),
           "plan from an environment's current state (obstacles: lidar or truth; default the "
           "planner's)")
      .def_property_readonly("eps", [](const PyPlanner& p) { return p.config().eps_m; })
      .def_property_readonly("solver",
                             [](const PyPlanner& p) { return SolverName(p.config().solver); })
      .def_property_readonly("preset",
                             [](const PyPlanner& p) { return p.config().planner.preset_name; });
}

}  // namespace semdp::python
