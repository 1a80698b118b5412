// What the binding files of the `semdp` Python module share: array conversion, the Box space,
// the environment wrappers (PyEnv, PySemdpEnv) and the functions each file registers.
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/rng.h"
#include "engine/env/env.h"
#include "engine/learn/sac_policies.h"
#include "engine/loop/semdp_runner.h"
#include "engine/planner/obstacle_points.h"
#include "engine/planner/planner.h"

namespace semdp::python {

namespace py = pybind11;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

Array ToArray(const std::vector<double>& v);
Array PointsTo(const std::vector<Vec2>& pts);  // (k, 2)
// A 1-D action; its length and values are checked by Env::step, with the CLI's messages.
std::vector<double> ActionFrom(const Array& a);

// A Box space described as gymnasium's is (shape, dtype, low, high), without gymnasium.
struct BoxSpace {
  std::vector<py::ssize_t> shape;
  double low_value = 0, high_value = 0;
  std::string dtype = "float64";
  std::shared_ptr<Rng> rng = std::make_shared<Rng>(0);

  Array Low() const;
  Array High() const;
  bool Contains(const Array& x) const;
  Array Sample() const;  // uniform within bounds (bounded boxes only)
};

// The planner's settings as Python gives them (the CLI's options): a preset and overrides.
// The settings of a semdp.Planner object (planner_bindings.cpp), for make_semdp: the loop's one
// configuration type (its planner part; the follower is make_semdp's).
LoopSettings SettingsOfPlanner(const py::object& planner);

// The plan of a PlanResult as plain Python data: waypoints, clearance, rounds and (with
// `iterates`) every round's LM iterates, the costly part.
py::dict ResultDict(const PlanResult& r, bool iterates = true);

// Offscreen rendering (render_bindings.cpp): an OSMesa context and a scene renderer for one
// model, made on first use.
struct RenderRequest {
  int width = 640, height = 360;
  std::string camera = "follow";
  std::string overlays = "all";
  bool quality = false;
};
class FrameRenderer;
struct FrameRendererDeleter {
  void operator()(FrameRenderer* r) const;
};
using FrameRendererPtr = std::unique_ptr<FrameRenderer, FrameRendererDeleter>;

// One environment. reset() without a seed takes the next one (the first is make()'s seed, or 0).
class PyEnv {
 public:
  PyEnv(const std::string& name, std::optional<uint64_t> seed, bool single_goal, int max_steps);
  py::tuple Reset(std::optional<uint64_t> seed, const py::object& options);
  py::tuple Step(const Array& action);
  BoxSpace ObservationSpace() const;
  BoxSpace ActionSpace() const { return action_space_; }
  py::array_t<uint8_t> Render(const RenderRequest& request);
  const Env& env() const { return *env_; }
  double last_reward() const { return last_reward_; }
  double last_cost() const { return last_cost_; }
  double episode_reward() const { return episode_reward_; }
  double episode_cost() const { return episode_cost_; }

 private:
  std::unique_ptr<Env> env_;
  uint64_t next_seed_ = 0;
  BoxSpace action_space_;
  double last_reward_ = 0, last_cost_ = 0, episode_reward_ = 0, episode_cost_ = 0;
  FrameRendererPtr renderer_;
};

class PyRecorder;

// The SE-MDP as an environment (semdp_env_bindings.cpp): the action is a' in [-1, 1]^2 (the
// subgoal is kSubgoalRangeM * a' in the robot's frame); a step plans once and follows the plan
// for k env steps; reward and cost are the sums over those steps.
class PySemdpEnv {
 public:
  PySemdpEnv(const std::string& name, std::optional<uint64_t> seed, const LoopSettings& settings,
             bool single_goal, int max_steps, bool iterates);
  py::tuple Reset(std::optional<uint64_t> seed, const py::object& options);
  py::tuple Step(const Array& action);
  BoxSpace ObservationSpace() const;
  BoxSpace ActionSpace() const { return action_space_; }
  py::array_t<uint8_t> Render(const RenderRequest& request);
  // Every env step of later step() calls is captured into `recorder` (None: stop).
  void RecordTo(const py::object& recorder);
  const Env& env() const { return *env_; }
  const SemdpRunner& runner() const { return *runner_; }

 private:
  std::unique_ptr<Env> env_;
  PendingActionPolicy pending_{"python"};
  std::unique_ptr<SemdpRunner> runner_;
  uint64_t next_seed_ = 0;
  bool iterates_ = false;  // info["plan"] keeps every iterate
  BoxSpace action_space_;
  FrameRendererPtr renderer_;
  py::object recorder_object_;      // keeps the recorder alive
  PyRecorder* recorder_ = nullptr;  // the same, used with the GIL released
};

// Renders env (with the loop's overlays when `runner` is given) into *slot's renderer, made
// or remade for this model and request. Returns H x W x 3 uint8, rows top-down. Without a
// runner, `totals` are the episode's reward and cost for the heads-up text.
py::array_t<uint8_t> RenderToArray(FrameRendererPtr* slot, const Env& env,
                                   const SemdpRunner* runner, const RenderRequest& request,
                                   std::pair<double, double> totals = {0, 0});

// The recorder in a Python object; bad input unless it is a semdp.Recorder.
PyRecorder* RecorderFrom(const py::object& recorder);
// Captures one frame of a loop into a recorder (with the GIL released).
void CaptureLoopFrame(PyRecorder* recorder, const SemdpRunner& runner);

void BindEnvs(py::module_& m);
void BindPlanner(py::module_& m);
void BindSemdpEnv(py::module_& m);
void BindRender(py::module_& m);
void BindPolicy(py::module_& m);

}  // namespace semdp::python
