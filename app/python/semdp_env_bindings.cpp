// semdp.make_semdp: the Safety-Embedded MDP as an environment any Python RL library can train
// in. The action is a' (the subgoal over kSubgoalRangeM); a step plans once and follows the plan
// for k env steps, as `semdp train` does; info["plan"] holds the whole plan.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "app/python/py_common.h"
#include "engine/core/error.h"
#include "engine/learn/learned_follower.h"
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
  s.load_follower = learn::LoadLearnedFollower;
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
  // Out-of-range a' is clipped, as Safety Gym clips its actions to the control range.
  pending_.next = {std::clamp(action.at(0), -1.0, 1.0), std::clamp(action.at(1), -1.0, 1.0)};
  double reward = 0, cost = 0;
  int taken = 0, goals = 0;
  bool terminated = false, truncated = false;
  {
    py::gil_scoped_release release;
    runner_->PlanNow();
    const int k = runner_->settings().env_steps_per_high_step;
    for (int i = 0; i < k; ++i) {
      const LoopStep& s = runner_->Step();
      reward += s.env.reward;
      cost += s.env.cost;
      goals += s.env.info.goal_met;
      ++taken;
      if (recorder_ != nullptr) CaptureLoopFrame(recorder_, *runner_);
      if (s.env.done) {
        truncated = s.env.info.time_limit;
        terminated = !truncated;
        break;
      }
    }
  }
  py::dict info;
  info["cost"] = cost;
  info["env_steps"] = taken;
  info["goals_met"] = goals;
  info["step"] = env_->step_count();
  info["seed"] = env_->seed();
  py::dict plan = ResultDict(runner_->plan(), iterates_);
  plan["subgoal"] = ToArray({runner_->subgoal_ego().x(), runner_->subgoal_ego().y()});
  info["plan"] = plan;
  return py::make_tuple(ToArray(env_->observation()), reward, cost, terminated, truncated, info);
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
        LoopSettings s = SettingsOfPlanner(planner);
        if (!follower.empty() && !std::filesystem::is_regular_file(follower))
          ThrowBadInput("follower: no such file '" + follower + "'");
        s.follower_path = follower;
        if (!(d_min > 0)) ThrowBadInput("d_min must be a positive distance in m");
        s.tracking_min_dist_m = d_min;
        if (k < 1 || k > 1000) ThrowBadInput("k must be within 1..1000");
        s.env_steps_per_high_step = k;
        return std::make_unique<PySemdpEnv>(ParseEnvName(name).Name(), seed, s, single_goal,
                                            max_steps, iterates);
      },
      py::arg("name"), py::arg("seed") = py::none(), py::arg("planner") = py::none(),
      py::arg("follower") = "", py::arg("d_min") = kTrackingMinDistM,
      py::arg("k") = kEnvStepsPerHighStep, py::arg("single_goal") = false,
      py::arg("max_steps") = kEpisodeSteps, py::arg("iterates") = false,
      "make_semdp(name, seed=None, planner=semdp.Planner(), follower='' (analytic; the Ant: its "
      "shipped one) or a train-follower checkpoint, d_min=0.2, k=10, single_goal=False, "
      "max_steps=1000, iterates=False (True: info['plan'] keeps every LM iterate))");
}

}  // namespace semdp::python
