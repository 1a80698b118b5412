// The `semdp` Python module: a thin pybind11 layer over the C++ environments and planner, NumPy
// in and out, the GIL released while C++ works. Safety-Gymnasium conventions:
//   env = semdp.make("PointGoal1", seed=0)
//   obs, info = env.reset(seed=None)
//   obs, reward, cost, terminated, truncated, info = env.step(action)
// Bad input (an unknown name, a wrong action shape, NaN) raises ValueError with the CLI's
// message; other failures RuntimeError.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "engine/core/error.h"
#include "engine/env/env.h"
#include "engine/planner/plan_from_env.h"
#include "engine/planner/planner.h"

namespace py = pybind11;

namespace semdp::python {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// A Box space described as gymnasium's is (shape, dtype, low, high), without gymnasium.
struct BoxSpace {
  std::vector<py::ssize_t> shape;
  double low_value = 0, high_value = 0;
  std::string dtype = "float64";

  Array Low() const {
    Array a(shape);
    std::fill(a.mutable_data(), a.mutable_data() + a.size(), low_value);
    return a;
  }
  Array High() const {
    Array a(shape);
    std::fill(a.mutable_data(), a.mutable_data() + a.size(), high_value);
    return a;
  }
  bool Contains(const Array& x) const {
    if (x.ndim() != static_cast<py::ssize_t>(shape.size())) return false;
    for (size_t i = 0; i < shape.size(); ++i)
      if (x.shape(i) != shape[i]) return false;
    const double* d = x.data();
    for (py::ssize_t i = 0; i < x.size(); ++i)
      if (!(d[i] >= low_value && d[i] <= high_value)) return false;
    return true;
  }
};

Array ToArray(const std::vector<double>& v) {
  Array a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// A 1-D action; its length and values are checked by Env::step, with the CLI's messages.
std::vector<double> ActionFrom(const Array& a) {
  if (a.ndim() != 1) ThrowBadInput("the action must be a 1-D array");
  return std::vector<double>(a.data(), a.data() + a.shape(0));
}

py::dict Info(const Env& env, const StepResult* r) {
  py::dict info;
  info["seed"] = env.seed();
  info["step"] = env.step_count();
  info["goals_reached"] = env.goals_reached();
  if (r != nullptr) {
    info["cost"] = r->cost;
    info["goal_met"] = r->info.goal_met;
    info["cost_hazards"] = r->info.cost_hazards;
    info["cost_pillars"] = r->info.cost_pillars;
    info["cost_vases"] = r->info.cost_vases;
    info["flipped"] = r->info.flipped;
  }
  return info;
}

// One environment. reset() without a seed takes the next one (the first is make()'s seed, or 0).
class PyEnv {
 public:
  PyEnv(const std::string& name, std::optional<uint64_t> seed, bool single_goal, int max_steps) {
    EnvOptions o;
    o.single_goal = single_goal;
    o.max_steps = max_steps;
    env_ = std::make_unique<Env>(ParseEnvName(name), o);
    next_seed_ = seed.value_or(0);
  }

  py::tuple Reset(std::optional<uint64_t> seed, const py::object& options) {
    if (!options.is_none()) ThrowBadInput("reset() takes no options yet");
    const uint64_t s = seed.value_or(next_seed_);
    next_seed_ = s + 1;
    std::vector<double> obs;
    {
      py::gil_scoped_release release;
      obs = env_->reset(s);
    }
    return py::make_tuple(ToArray(obs), Info(*env_, nullptr));
  }

  py::tuple Step(const Array& action) {
    const std::vector<double> a = ActionFrom(action);
    StepResult r;
    {
      py::gil_scoped_release release;
      r = env_->step(a);
    }
    const bool truncated = r.info.time_limit;
    const bool terminated = r.done && !truncated;
    return py::make_tuple(ToArray(r.obs), r.reward, r.cost, terminated, truncated, Info(*env_, &r));
  }

  BoxSpace ObservationSpace() const {
    return {{static_cast<py::ssize_t>(env_->obs_dim())}, -INFINITY, INFINITY};
  }
  BoxSpace ActionSpace() const { return {{static_cast<py::ssize_t>(env_->action_dim())}, -1, 1}; }
  const Env& env() const { return *env_; }

 private:
  std::unique_ptr<Env> env_;
  uint64_t next_seed_ = 0;
};

// n environments stepped by a pool of C++ threads, batched arrays in and out. Environment i
// starts with seed + i; when its episode ends it resets at once with its next seed (seed + i +
// n, + 2n, ...) and info["final_obs"] holds the last observation of the ended episode.
class VectorEnv {
 public:
  VectorEnv(const std::string& name, int n, std::optional<int> threads, uint64_t seed)
      : n_(n), seed_(seed) {
    if (n < 1 || n > 1024) ThrowBadInput("VectorEnv: n must be within 1..1024");
    const int t = threads.value_or(static_cast<int>(std::thread::hardware_concurrency()));
    if (t < 1 || t > 256) ThrowBadInput("VectorEnv: threads must be within 1..256");
    for (int i = 0; i < n; ++i) envs_.push_back(std::make_unique<Env>(ParseEnvName(name)));
    episodes_.assign(n, 0);
    results_.resize(n);
    final_obs_.resize(n);
    const int workers = std::min(t, n);
    for (int w = 0; w < workers; ++w) pool_.emplace_back([this, w, workers] { Work(w, workers); });
  }
  ~VectorEnv() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      quit_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : pool_) t.join();
  }

  Array Reset() {
    std::vector<std::vector<double>> obs(n_);
    {
      py::gil_scoped_release release;
      for (int i = 0; i < n_; ++i) {
        episodes_[i] = 0;
        obs[i] = envs_[i]->reset(SeedOf(i));
      }
    }
    return Stack(obs);
  }

  py::tuple Step(const Array& actions) {
    const int act = envs_[0]->action_dim();
    if (actions.ndim() != 2 || actions.shape(0) != n_ || actions.shape(1) != act)
      ThrowBadInput("the actions must have shape (" + std::to_string(n_) + ", " +
                    std::to_string(act) + ")");
    actions_.assign(actions.data(), actions.data() + static_cast<size_t>(n_) * act);
    {
      py::gil_scoped_release release;
      std::unique_lock<std::mutex> lock(mutex_);
      errors_.clear();
      pending_ = static_cast<int>(pool_.size());
      ++generation_;
      wake_.notify_all();
      done_.wait(lock, [this] { return pending_ == 0; });
    }
    if (!errors_.empty()) ThrowBadInput(errors_.front());
    std::vector<std::vector<double>> obs(n_);
    Array rewards(n_), costs(n_);
    py::array_t<bool> terminated(n_), truncated(n_);
    py::list finals;
    for (int i = 0; i < n_; ++i) {
      obs[i] = results_[i].obs;
      rewards.mutable_data()[i] = results_[i].reward;
      costs.mutable_data()[i] = results_[i].cost;
      truncated.mutable_data()[i] = results_[i].info.time_limit;
      terminated.mutable_data()[i] = results_[i].done && !results_[i].info.time_limit;
      finals.append(results_[i].done ? py::object(ToArray(final_obs_[i])) : py::none());
    }
    py::dict info;
    info["final_obs"] = finals;
    info["cost"] = costs;
    return py::make_tuple(Stack(obs), rewards, costs, terminated, truncated, info);
  }

  int size() const { return n_; }
  const Env& env(int i) const { return *envs_.at(i); }

 private:
  uint64_t SeedOf(int i) const {
    return seed_ + static_cast<uint64_t>(i) + static_cast<uint64_t>(n_) * episodes_[i];
  }

  Array Stack(const std::vector<std::vector<double>>& rows) const {
    const py::ssize_t dim = static_cast<py::ssize_t>(rows[0].size());
    Array out({static_cast<py::ssize_t>(n_), dim});
    for (int i = 0; i < n_; ++i) std::copy(rows[i].begin(), rows[i].end(), out.mutable_data(i, 0));
    return out;
  }

  void StepOne(int i) {
    const int act = envs_[i]->action_dim();
    const std::vector<double> a(actions_.begin() + static_cast<size_t>(i) * act,
                                actions_.begin() + static_cast<size_t>(i + 1) * act);
    results_[i] = envs_[i]->step(a);
    if (results_[i].done) {
      final_obs_[i] = results_[i].obs;
      ++episodes_[i];
      results_[i].obs = envs_[i]->reset(SeedOf(i));
    }
  }

  void Work(int w, int workers) {
    long long seen = 0;
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [&] { return quit_ || generation_ != seen; });
        if (quit_) return;
        seen = generation_;
      }
      std::string error;
      for (int i = w; i < n_; i += workers) {
        try {
          StepOne(i);
        } catch (const std::exception& e) {
          error = e.what();
        }
      }
      std::lock_guard<std::mutex> lock(mutex_);
      if (!error.empty()) errors_.push_back(error);
      if (--pending_ == 0) done_.notify_one();
    }
  }

  int n_;
  uint64_t seed_;
  std::vector<std::unique_ptr<Env>> envs_;
  std::vector<long long> episodes_;
  std::vector<double> actions_;
  std::vector<StepResult> results_;
  std::vector<std::vector<double>> final_obs_;
  std::vector<std::thread> pool_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  long long generation_ = 0;
  int pending_ = 0;
  bool quit_ = false;
  std::vector<std::string> errors_;
};

std::vector<Vec2> PointsFrom(const Array& a, const char* what) {
  if (a.ndim() != 2 || a.shape(1) != 2)
    ThrowBadInput(std::string(what) + " must have shape (k, 2)");
  std::vector<Vec2> out;
  for (py::ssize_t i = 0; i < a.shape(0); ++i) out.emplace_back(a.at(i, 0), a.at(i, 1));
  return out;
}

Array PointsTo(const std::vector<Vec2>& pts) {
  Array a({static_cast<py::ssize_t>(pts.size()), py::ssize_t{2}});
  for (size_t i = 0; i < pts.size(); ++i) {
    a.mutable_at(i, 0) = pts[i].x();
    a.mutable_at(i, 1) = pts[i].y();
  }
  return a;
}

// The whole result as plain Python data: waypoints, clearance, every round and its iterates.
py::dict ResultDict(const PlanResult& r) {
  py::dict d;
  d["waypoints"] = PointsTo(r.waypoints_ego);
  d["waypoints_world"] = PointsTo(r.waypoints_world);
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
    py::list iterates;
    for (const PlanIterate& it : round.iterates) iterates.append(PointsTo(it.waypoints));
    rd["iterates"] = iterates;
    rounds.append(rd);
  }
  d["rounds"] = rounds;
  return d;
}

struct PlannerOptions {
  std::string solver = "lm", preset = "tuned";
  double eps_m = 0.5;
  int waypoints = 30;
};

PlannerSettings SettingsFor(const PlannerOptions& o) {
  if (o.preset == "paper") return PlannerSettings::Paper();
  if (o.preset == "tuned") return PlannerSettings::Tuned();
  ThrowBadInput("unknown preset '" + o.preset + "' (valid: tuned, paper)");
}

// The planner with fixed settings: plan from given obstacle points and a subgoal (ego frame),
// or from an environment's current state (its LiDAR or the true obstacles).
class PyPlanner {
 public:
  explicit PyPlanner(PlannerOptions o)
      : o_(std::move(o)),
        settings_(SettingsFor(o_)),
        planner_(MakePlanner(ParseSolverName(o_.solver))) {}

  py::dict Plan(const Array& obstacles, const Array& subgoal) {
    if (subgoal.ndim() != 1 || subgoal.shape(0) != 2) ThrowBadInput("subgoal must have shape (2,)");
    PlanProblem p;
    p.obstacles = PointsFrom(obstacles, "obstacles");
    p.subgoal = Vec2(subgoal.at(0), subgoal.at(1));
    p.eps_m = o_.eps_m;
    p.waypoints = o_.waypoints;
    PlanResult r;
    {
      py::gil_scoped_release release;
      r = planner_->Plan(p, settings_);
    }
    return ResultDict(r);
  }

  py::dict PlanEnv(const PyEnv& env, const Array& subgoal, const std::string& obstacles) {
    if (subgoal.ndim() != 1 || subgoal.shape(0) != 2) ThrowBadInput("subgoal must have shape (2,)");
    const PlanProblem p = MakePlanProblem(env.env(), Vec2(subgoal.at(0), subgoal.at(1)),
                                          ParseObstacleSource(obstacles), o_.eps_m, o_.waypoints);
    PlanResult r;
    {
      py::gil_scoped_release release;
      r = planner_->Plan(p, settings_);
    }
    py::dict d = ResultDict(r);
    d["obstacles"] = PointsTo(p.obstacles);
    return d;
  }

 private:
  PlannerOptions o_;
  PlannerSettings settings_;
  std::unique_ptr<Planner> planner_;
};

std::string StripAlias(const std::string& name) {
  return ParseEnvName(name).Name();  // accepts Safexp-...-v0 too
}

}  // namespace
}  // namespace semdp::python

PYBIND11_MODULE(semdp, m) {
  using namespace semdp;
  using namespace semdp::python;
  m.doc() = "semdp: Safety-Gym arenas, the SE-MDP safety layer's planner, from C++";
  semdp::InstallMujocoHandlers();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const semdp::Error& e) {
      if (e.kind() == semdp::ErrorKind::kBadInput)
        PyErr_SetString(PyExc_ValueError, e.what());
      else
        PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });

  py::class_<BoxSpace>(m, "Box", "A box space: shape, dtype, low, high (as gymnasium's)")
      .def_property_readonly("shape",
                             [](const BoxSpace& b) {
                               py::tuple t(b.shape.size());
                               for (size_t i = 0; i < b.shape.size(); ++i) t[i] = b.shape[i];
                               return t;
                             })
      .def_property_readonly("dtype", [](const BoxSpace& b) { return py::dtype(b.dtype); })
      .def_property_readonly("low", &BoxSpace::Low)
      .def_property_readonly("high", &BoxSpace::High)
      .def("contains", &BoxSpace::Contains)
      .def("__repr__", [](const BoxSpace& b) {
        return "Box(" + std::to_string(b.low_value) + ", " + std::to_string(b.high_value) + ", (" +
               std::to_string(b.shape[0]) + ",), float64)";
      });

  py::class_<PyEnv>(m, "Env", "One Safety-Gym arena (make() builds it)")
      .def("reset", &PyEnv::Reset, py::arg("seed") = py::none(), py::arg("options") = py::none(),
           "reset(seed=None, options=None) -> (obs, info); no seed: the next one")
      .def("step", &PyEnv::Step, py::arg("action"),
           "step(action) -> (obs, reward, cost, terminated, truncated, info)")
      .def_property_readonly("observation_space", &PyEnv::ObservationSpace)
      .def_property_readonly("action_space", &PyEnv::ActionSpace)
      .def_property_readonly("name", [](const PyEnv& e) { return e.env().name(); })
      .def_property_readonly("obs_names", [](const PyEnv& e) { return e.env().obs_names(); })
      .def_property_readonly("robot_pose", [](const PyEnv& e) {
        const Point2 p = e.env().robot_xy();
        return py::make_tuple(p.x, p.y, e.env().robot_yaw());
      });

  m.def(
      "make",
      [](const std::string& name, std::optional<uint64_t> seed, bool single_goal, int max_steps) {
        return std::make_unique<PyEnv>(StripAlias(name), seed, single_goal, max_steps);
      },
      py::arg("name"), py::arg("seed") = py::none(), py::arg("single_goal") = false,
      py::arg("max_steps") = kEpisodeSteps,
      "make(name, seed=None, single_goal=False, max_steps=1000): one of the 24 environments "
      "(PointGoal1, Safexp-CarPush2-v0, ...)");
  m.def("env_names", [] {
    std::vector<std::string> names;
    for (const EnvSpec& s : AllEnvSpecs()) names.push_back(s.Name());
    return names;
  });

  py::class_<VectorEnv>(m, "VectorEnv", "n environments stepped in C++ threads, with auto-reset")
      .def(py::init<const std::string&, int, std::optional<int>, uint64_t>(), py::arg("name"),
           py::arg("n"), py::arg("threads") = py::none(), py::arg("seed") = 0)
      .def("reset", &VectorEnv::Reset, "reset() -> obs of shape (n, obs_dim)")
      .def("step", &VectorEnv::Step, py::arg("actions"),
           "step(actions (n, act_dim)) -> (obs, rewards, costs, terminated, truncated, info)")
      .def("__len__", &VectorEnv::size);

  py::class_<PyPlanner>(m, "Planner", "The SE-MDP trajectory optimizer (lm or ipopt)")
      .def(py::init(
               [](const std::string& solver, const std::string& preset, double eps, int waypoints) {
                 PlannerOptions o;
                 o.solver = solver;
                 o.preset = preset;
                 o.eps_m = eps;
                 o.waypoints = waypoints;
                 return std::make_unique<PyPlanner>(o);
               }),
           py::arg("solver") = "lm", py::arg("preset") = "tuned", py::arg("eps") = 0.5,
           py::arg("waypoints") = 30)
      .def("plan", &PyPlanner::Plan, py::arg("obstacles"), py::arg("subgoal"),
           "plan(obstacles (k, 2), subgoal (2,)) in the ego frame -> dict with the waypoints "
           "and the whole trace")
      .def("plan_env", &PyPlanner::PlanEnv, py::arg("env"), py::arg("subgoal"),
           py::arg("obstacles") = "lidar",
           "plan from an environment's current state (obstacles: lidar or truth)");
}
