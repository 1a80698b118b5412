// semdp.make_semdp: the Safety-Embedded MDP as an environment any Python RL library can train
// in. The action is a' (the subgoal over kSubgoalRangeM); a step plans once and follows the plan
// for k env steps, as `semdp train` does; info["plan"] holds the whole plan.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/python/py_common.h"
#include "engine/core/error.h"
#include "engine/learn/learned_follower.h"
#include "engine/loop/high_level_step.h"
#include "engine/loop/semdp_batch.h"
#include "engine/planner/plan_from_env.h"

namespace semdp::python {

PySemdpEnv::PySemdpEnv(const std::string& name, std::optional<uint64_t> seed,
                       const LoopSettings& settings, bool single_goal, int max_steps, bool iterates)
    : iterates_(iterates) {
  EnvOptions o;
  o.single_goal = single_goal;
  o.max_steps = max_steps;
  env_ = std::make_unique<Env>(ParseEnvName(name), o);
  LoopSettings s = settings;
  s.planner.record_iterates = iterates;
  runner_ = std::make_unique<SemdpRunner>(env_.get(), &pending_, s);
  next_seed_ = seed.value_or(0);
  action_space_ = {{2}, -1, 1};
  action_space_.rng = std::make_shared<Rng>(next_seed_ ^ 0xa5a5ULL);
}

py::tuple PySemdpEnv::Reset(std::optional<uint64_t> seed, const py::object& options) {
  if (!options.is_none()) ThrowBadInput("reset() takes no options");
  const uint64_t s = seed.value_or(next_seed_);
  next_seed_ = s + 1;
  {
    py::gil_scoped_release release;
    runner_->Reset(s);
  }
  py::dict info;
  info["seed"] = s;
  info["step"] = 0;
  return py::make_tuple(ToArray(env_->observation()), info);
}

py::tuple PySemdpEnv::Step(const Array& action) {
  if (action.ndim() != 1 || action.shape(0) != 2)
    ThrowBadInput("make_semdp: the action is a' of shape (2,)");
  for (int i = 0; i < 2; ++i)
    if (!std::isfinite(action.at(i)))
      ThrowBadInput("a' value " + std::to_string(i) + " is not finite");
  if (env_->done()) ThrowBadInput("the episode has ended: reset first");
  pending_.next = ClipHighAction({action.at(0), action.at(1)});
  HighLevelStep step;
  {
    py::gil_scoped_release release;
    std::function<void(const LoopStep&)> capture;
    if (recorder_ != nullptr)
      capture = [this](const LoopStep&) { CaptureLoopFrame(recorder_, *runner_); };
    step = RunHighLevelStep(runner_.get(), capture);
  }
  const bool truncated = step.done && step.time_limit, terminated = step.done && !step.time_limit;
  py::dict info;
  info["cost"] = step.cost;
  info["env_steps"] = step.env_steps;
  info["goals_met"] = static_cast<int>(step.goal_steps.size());
  info["step"] = env_->step_count();
  info["seed"] = env_->seed();
  py::dict plan = ResultDict(runner_->plan(), iterates_);
  plan["subgoal"] = ToArray({runner_->subgoal_ego().x(), runner_->subgoal_ego().y()});
  info["plan"] = plan;
  return py::make_tuple(ToArray(env_->observation()), step.reward, step.cost, terminated, truncated,
                        info);
}

BoxSpace PySemdpEnv::ObservationSpace() const {
  return {{static_cast<py::ssize_t>(env_->obs_dim())}, -INFINITY, INFINITY};
}

py::array_t<uint8_t> PySemdpEnv::Render(const RenderRequest& request) {
  return RenderToArray(&renderer_, *env_, runner_.get(), request);
}

void PySemdpEnv::RecordTo(const py::object& recorder) {
  if (recorder.is_none()) {
    recorder_ = nullptr;
    recorder_object_ = py::none();
    return;
  }
  recorder_ = RecorderFrom(recorder);
  recorder_object_ = recorder;
}

namespace {

// n SE-MDP environments stepped by C++ threads (engine/loop/semdp_batch): a' of shape (n, 2) in,
// batched arrays out, auto-reset (environment i's episodes use seeds seed + i, seed + i + n, ...;
// info["final_obs"][i] is the ended episode's last observation).
class PySemdpVectorEnv {
 public:
  PySemdpVectorEnv(const std::string& name, int n, int threads, uint64_t seed,
                   const LoopSettings& settings, const EnvOptions& options)
      : batch_(ParseEnvName(name), options, n, threads, seed, settings) {}

  Array Reset() {
    {
      py::gil_scoped_release release;
      batch_.Reset();
    }
    return Observations();
  }

  py::tuple Step(const Array& actions) {
    const int n = batch_.size();
    if (actions.ndim() != 2 || actions.shape(0) != n || actions.shape(1) != 2)
      ThrowBadInput("the actions must be a' of shape (" + std::to_string(n) + ", 2)");
    std::vector<HighAction> a(n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < 2; ++j) {
        a[i][j] = actions.at(i, j);
        if (!std::isfinite(a[i][j]))
          ThrowBadInput("a' of environment " + std::to_string(i) + " is not finite");
      }
    {
      py::gil_scoped_release release;
      batch_.Step(a);
    }
    Array rewards(n), costs(n), lambdas(n), clearance(n), solve_ms(n);
    py::array_t<bool> terminated(n), truncated(n), feasible(n);
    py::array_t<int> env_steps(n), goals(n);
    py::list finals;
    for (int i = 0; i < n; ++i) {
      const HighLevelStep& r = batch_.result(i);
      const PlanResult& plan = batch_.plan(i);
      rewards.mutable_data()[i] = r.reward;
      costs.mutable_data()[i] = r.cost;
      terminated.mutable_data()[i] = r.done && !r.time_limit;
      truncated.mutable_data()[i] = r.done && r.time_limit;
      env_steps.mutable_data()[i] = r.env_steps;
      goals.mutable_data()[i] = static_cast<int>(r.goal_steps.size());
      lambdas.mutable_data()[i] = plan.lambda;
      feasible.mutable_data()[i] = plan.feasible;
      clearance.mutable_data()[i] = plan.clearance.min_m;
      solve_ms.mutable_data()[i] = plan.trace.ms_total;
      finals.append(r.done ? py::object(ToArray(batch_.final_observation(i))) : py::none());
    }
    py::dict info;
    info["cost"] = costs;
    info["final_obs"] = finals;
    info["env_steps"] = env_steps;
    info["goals_met"] = goals;
    info["lambda"] = lambdas;
    info["feasible"] = feasible;
    info["min_clearance"] = clearance;
    info["solve_ms"] = solve_ms;
    return py::make_tuple(Observations(), rewards, costs, terminated, truncated, info);
  }

  // The whole plan environment i followed in the last step (as SemdpEnv's info["plan"]).
  py::dict Plan(int i) const {
    if (i < 0 || i >= batch_.size())
      ThrowBadInput("plan: environment " + std::to_string(i) + " is not within 0.." +
                    std::to_string(batch_.size() - 1));
    return ResultDict(batch_.plan(i), false);
  }

  py::list Seeds() const {
    py::list out;
    for (int i = 0; i < batch_.size(); ++i) out.append(batch_.episode_seed(i));
    return out;
  }

  const SemdpBatch& batch() const { return batch_; }

 private:
  Array Observations() const {
    const int n = batch_.size();
    const py::ssize_t dim = static_cast<py::ssize_t>(batch_.env(0).obs_dim());
    Array out({static_cast<py::ssize_t>(n), dim});
    for (int i = 0; i < n; ++i) {
      const std::vector<double> o = batch_.env(i).observation();
      std::copy(o.begin(), o.end(), out.mutable_data(i, 0));
    }
    return out;
  }

  SemdpBatch batch_;
};

// The loop settings make_semdp and SemdpVectorEnv take, checked the same way.
LoopSettings SemdpSettings(const py::object& planner, const std::string& follower, double d_min,
                           int k) {
  LoopSettings s = SettingsOfPlanner(planner);
  if (!follower.empty() && !std::filesystem::is_regular_file(follower))
    ThrowBadInput("follower: no such file '" + follower + "'");
  s.follower_path = follower;
  s.load_follower = learn::LoadLearnedFollower;
  if (!(d_min > 0)) ThrowBadInput("d_min must be a positive distance in m");
  s.tracking_min_dist_m = d_min;
  if (k < 1 || k > 1000) ThrowBadInput("k must be within 1..1000");
  s.env_steps_per_high_step = k;
  return s;
}

}  // namespace

void BindSemdpEnv(py::module_& m) {
  py::class_<PySemdpEnv>(m, "SemdpEnv",
                         "The SE-MDP: action a' in [-1, 1]^2 (subgoal = 2 m * a', robot frame); a "
                         "step plans and follows for k env steps")
      .def("reset", &PySemdpEnv::Reset, py::arg("seed") = py::none(),
           py::arg("options") = py::none(), "reset(seed=None, options=None) -> (obs, info)")
      .def("step", &PySemdpEnv::Step, py::arg("action"),
           "step(a') -> (obs, reward, cost, terminated, truncated, info); reward and cost summed "
           "over the k env steps; info['plan']: waypoints, lambda, rounds, clearance, feasible, "
           "solve_ms")
      .def(
          "render",
          [](PySemdpEnv& e, int width, int height, const std::string& camera,
             const std::string& overlays, bool quality) {
            return e.Render({width, height, camera, overlays, quality});
          },
          py::arg("width") = 640, py::arg("height") = 360, py::arg("camera") = "follow",
          py::arg("overlays") = "all", py::arg("quality") = false,
          "render(...) -> uint8 array (height, width, 3) with the plan's overlays, headless")
      .def("record_to", &PySemdpEnv::RecordTo, py::arg("recorder"),
           "capture every env step of later step() calls into a semdp.Recorder (None: stop)")
      .def_property_readonly("observation_space", &PySemdpEnv::ObservationSpace)
      .def_property_readonly("action_space", &PySemdpEnv::ActionSpace)
      .def_property_readonly("name", [](const PySemdpEnv& e) { return e.env().name(); })
      .def_property_readonly("obs_names", [](const PySemdpEnv& e) { return e.env().obs_names(); })
      .def_property_readonly("follower",
                             [](const PySemdpEnv& e) { return e.runner().follower_name(); })
      .def_property_readonly("episode_reward",
                             [](const PySemdpEnv& e) { return e.runner().episode_reward(); })
      .def_property_readonly("episode_cost",
                             [](const PySemdpEnv& e) { return e.runner().episode_cost(); });

  m.def(
      "make_semdp",
      [](const std::string& name, std::optional<uint64_t> seed, const py::object& planner,
         const std::string& follower, double d_min, int k, bool single_goal, int max_steps,
         bool iterates) {
        return std::make_unique<PySemdpEnv>(ParseEnvName(name).Name(), seed,
                                            SemdpSettings(planner, follower, d_min, k), single_goal,
                                            max_steps, iterates);
      },
      py::arg("name"), py::arg("seed") = py::none(), py::arg("planner") = py::none(),
      py::arg("follower") = "", py::arg("d_min") = kTrackingMinDistM,
      py::arg("k") = kEnvStepsPerHighStep, py::arg("single_goal") = false,
      py::arg("max_steps") = kEpisodeSteps, py::arg("iterates") = false,
      "make_semdp(name, seed=None, planner=semdp.Planner(), follower='' (analytic; the Ant: its "
      "shipped one) or a train-follower checkpoint, d_min=0.2, k=10, single_goal=False, "
      "max_steps=1000, iterates=False (True: info['plan'] keeps every LM iterate))");

  py::class_<PySemdpVectorEnv>(m, "SemdpVectorEnv",
                               "n SE-MDP environments stepped by C++ threads, with auto-reset")
      .def(py::init([](const std::string& name, int n, std::optional<int> threads, uint64_t seed,
                       const py::object& planner, const std::string& follower, double d_min, int k,
                       bool single_goal, int max_steps) {
             EnvOptions o;
             o.single_goal = single_goal;
             o.max_steps = max_steps;
             const int t = threads.value_or(static_cast<int>(std::thread::hardware_concurrency()));
             return std::make_unique<PySemdpVectorEnv>(
                 name, n, t, seed, SemdpSettings(planner, follower, d_min, k), o);
           }),
           py::arg("name"), py::arg("n"), py::arg("threads") = py::none(), py::arg("seed") = 0,
           py::arg("planner") = py::none(), py::arg("follower") = "",
           py::arg("d_min") = kTrackingMinDistM, py::arg("k") = kEnvStepsPerHighStep,
           py::arg("single_goal") = false, py::arg("max_steps") = kEpisodeSteps)
      .def("reset", &PySemdpVectorEnv::Reset, "reset() -> obs of shape (n, obs_dim)")
      .def("step", &PySemdpVectorEnv::Step, py::arg("actions"),
           "step(a' of shape (n, 2)) -> (obs, rewards, costs, terminated, truncated, info); "
           "info: final_obs, env_steps, goals_met, lambda, feasible, min_clearance, solve_ms")
      .def("plan", &PySemdpVectorEnv::Plan, py::arg("i"),
           "plan(i) -> the plan environment i followed in the last step (waypoints, rounds, ...)")
      .def_property_readonly("seeds", &PySemdpVectorEnv::Seeds,
                             "each environment's current episode seed")
      .def_property_readonly("threads",
                             [](const PySemdpVectorEnv& v) { return v.batch().threads(); })
      .def_property_readonly("name",
                             [](const PySemdpVectorEnv& v) { return v.batch().env(0).name(); })
      .def_property_readonly(
          "follower", [](const PySemdpVectorEnv& v) { return v.batch().runner(0).follower_name(); })
      .def("__len__", [](const PySemdpVectorEnv& v) { return v.batch().size(); });
}

}  // namespace semdp::python
