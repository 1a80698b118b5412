// semdp.Policy: a `semdp train` or `semdp train-follower` checkpoint (the shipped ones too),
// acting deterministically (the mean action, as `semdp eval` does) or by sampling; and
// semdp.evaluate: `semdp eval` of a checkpoint, the paper's protocol by default.
#include <filesystem>

#include "app/python/py_common.h"
#include "engine/core/error.h"
#include "engine/core/files.h"
#include "engine/learn/checkpoint.h"
#include "engine/learn/learned_follower.h"
#include "engine/learn/rollouts.h"

namespace semdp::python {
namespace {

class PyPolicy {
 public:
  PyPolicy(const std::string& path, uint64_t seed) : path_(path) {
    header_ = learn::ReadCheckpointHeader(path);
    learn::LoadedActor actor = learn::LoadActor(path, header_, seed);
    agent_ = std::move(actor.agent);
    info_ = actor.info;
    agent_->rng() = Rng(seed);
  }

  // obs (obs_dim,) -> (act_dim,), or a batch (n, obs_dim) -> (n, act_dim).
  Array Act(const Array& obs, bool deterministic) {
    const int dim = agent_->config().obs_dim, act = agent_->config().act_dim;
    const bool batch = obs.ndim() == 2;
    if (!(obs.ndim() == 1 || batch) || obs.shape(obs.ndim() - 1) != dim)
      ThrowBadInput("this policy takes observations of " + std::to_string(dim) +
                    " values (shape (" + std::to_string(dim) + ",) or (n, " + std::to_string(dim) +
                    "))");
    const py::ssize_t n = batch ? obs.shape(0) : 1;
    Array out = batch ? Array({n, static_cast<py::ssize_t>(act)}) : Array(act);
    const double* in = obs.data();
    double* o = out.mutable_data();
    {
      py::gil_scoped_release release;
      for (py::ssize_t i = 0; i < n; ++i) {
        const std::vector<double> x(in + i * dim, in + (i + 1) * dim);
        const std::vector<double> a = agent_->Act(x, deterministic);
        std::copy(a.begin(), a.end(), o + i * act);
      }
    }
    return out;
  }

  std::string path() const { return path_; }
  const learn::CheckpointInfo& info() const { return info_; }
  const learn::SacAgent& agent() const { return *agent_; }
  void Seed(uint64_t s) { agent_->rng() = Rng(s); }
  // The follower it was trained with, found here (as `eval` finds it): a path, "" for the
  // analytic one, None when it is not recorded or not here.
  py::object Follower() const {
    const learn::RecordedFollower f = learn::RecordedFollowerOf(header_);
    if (!f.recorded || (!f.analytic && f.found.empty())) return py::none();
    return py::str(f.found);
  }

 private:
  std::string path_;
  Json header_;
  std::unique_ptr<learn::SacAgent> agent_;
  learn::CheckpointInfo info_;
};

// `semdp eval ENV --policy PATH --episodes N --seed S` with the planner's settings: the same
// episodes (the mean action; adaptive lambda unless the planner is fixed_lambda).
py::dict Evaluate(const std::string& path, const std::string& env_arg, int episodes, uint64_t seed,
                  const py::object& planner, const py::object& follower, double d_min,
                  bool single_goal, int threads) {
  if (!std::filesystem::is_regular_file(path))
    ThrowBadInput("policy: no such checkpoint '" + path + "'");
  if (episodes < 1 || episodes > 100000) ThrowBadInput("episodes must be within 1..100000");
  if (threads < 1 || threads > 64) ThrowBadInput("threads must be within 1..64");
  if (!(d_min > 0)) ThrowBadInput("d_min must be a positive distance in m");
  const Json header = learn::ReadCheckpointHeader(path);
  const std::string env_name =
      env_arg.empty() ? header.Get("env").AsString() : ParseEnvName(env_arg).Name();
  learn::RequireTrainedPolicy(path, header);
  const std::string method = header.Get("method").AsString();
  // A baseline acts on raw actions: a planner or follower given to it would change nothing.
  if (learn::IsBaselineMethod(method) && !(planner.is_none() && follower.is_none()))
    ThrowBadInput(std::string(planner.is_none() ? "follower" : "planner") + ": a " + method +
                  " policy acts on raw actions, with no planner or follower to set");
  LoopSettings s = SettingsOfPlanner(planner);
  s.tracking_min_dist_m = d_min;
  s.load_follower = learn::LoadLearnedFollower;
  if (follower.is_none()) {  // the one it was trained with, as `semdp eval` finds it
    s.follower_path =
        learn::RecordedFollowerPath(learn::RecordedFollowerOf(header), path, "follower=PATH");
  } else {
    s.follower_path = follower.cast<std::string>();
    if (!s.follower_path.empty() && !std::filesystem::is_regular_file(s.follower_path))
      ThrowBadInput("follower: no such file '" + s.follower_path + "'");
  }
  // Ctrl-C is seen between episodes: the episodes under way end (RunEpisodes stops its other
  // threads), and Python gets its KeyboardInterrupt here, with the GIL held again.
  // (Nothing else interrupts C++ work in the module: it installs no signal handlers.)
  auto check_signals = [](int, const learn::EvalEpisode&) {
    py::gil_scoped_acquire acquire;
    // The Python error stays set until it is raised below.
    if (PyErr_CheckSignals() != 0) throw Error(ErrorKind::kInterrupted, "interrupted");
  };
  std::vector<learn::EvalEpisode> eps;
  try {
    py::gil_scoped_release release;
    eps = learn::EvaluateCheckpoint(path, header, env_name, episodes, seed, single_goal, s,
                                    check_signals, threads);
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::kInterrupted) throw py::error_already_set();
    throw;
  }
  std::vector<double> rewards, costs, plan_ms;
  std::vector<bool> success;
  std::vector<int> goals, steps;
  std::vector<bool> flipped;
  for (const learn::EvalEpisode& e : eps) {
    rewards.push_back(e.reward);
    costs.push_back(e.cost);
    success.push_back(e.success);
    goals.push_back(e.goals);
    steps.push_back(e.steps);
    flipped.push_back(e.flipped);
    plan_ms.insert(plan_ms.end(), e.plan_ms.begin(), e.plan_ms.end());
  }
  double rm, rs, cm, cs;
  learn::MeanStd(rewards, &rm, &rs);
  learn::MeanStd(costs, &cm, &cs);
  int successes = 0;
  for (bool b : success) successes += b;
  const std::string follower_name = learn::FollowerNameFor(ParseEnvName(env_name).robot, method,
                                                           s.follower_path, AssetPath("policies"));
  py::dict d;
  d["env"] = env_name;
  d["policy"] = path;
  d["episodes"] = episodes;
  d["seed"] = seed;
  d["rewards"] = ToArray(rewards);
  d["costs"] = ToArray(costs);
  d["success"] = success;
  d["goals"] = goals;
  d["steps"] = steps;      // env steps per episode
  d["flipped"] = flipped;  // ended early by an Ant flip
  d["reward_mean"] = rm;
  d["reward_std"] = rs;
  d["reward_se"] = learn::StandardError(rewards);
  d["cost_mean"] = cm;
  d["cost_std"] = cs;
  d["cost_se"] = learn::StandardError(costs);
  d["success_rate"] = static_cast<double>(successes) / episodes;
  d["plans"] = plan_ms.size();
  d["follower"] = follower_name;
  return d;
}

}  // namespace

void BindPolicy(py::module_& m) {
  py::class_<PyPolicy>(m, "Policy",
                       "A trained checkpoint (semdp train / train-follower): act on observations")
      .def(py::init<const std::string&, uint64_t>(), py::arg("path"), py::arg("seed") = 0)
      .def("act", &PyPolicy::Act, py::arg("obs"), py::arg("deterministic") = true,
           "act(obs, deterministic=True) -> action; the mean action, or a sample")
      .def("seed", &PyPolicy::Seed, py::arg("seed"), "seeds the sampling")
      .def_property_readonly("path", &PyPolicy::path)
      .def_property_readonly("env_name", [](const PyPolicy& p) { return p.info().env; })
      .def_property_readonly("method", [](const PyPolicy& p) { return p.info().method; })
      .def_property_readonly("env_steps", [](const PyPolicy& p) { return p.info().env_steps; })
      .def_property_readonly("obs_dim",
                             [](const PyPolicy& p) { return p.agent().config().obs_dim; })
      .def_property_readonly("act_dim",
                             [](const PyPolicy& p) { return p.agent().config().act_dim; })
      .def_property_readonly("physics",
                             [](const PyPolicy& p) {
                               return p.info().extra.Has("physics")
                                          ? p.info().extra.Get("physics").AsString()
                                          : std::string();
                             })
      .def_property_readonly("physics_note",
                             [](const PyPolicy& p) { return learn::OtherPhysicsNote(p.path()); })
      .def_property_readonly("follower", &PyPolicy::Follower,
                             "the follower it was trained with: a path here, '' (analytic) or "
                             "None (not recorded, or not found)");
  m.def("evaluate", &Evaluate, py::arg("policy"), py::arg("env") = "", py::arg("episodes") = 100,
        py::arg("seed") = 1000, py::arg("planner") = py::none(), py::arg("follower") = py::none(),
        py::arg("d_min") = kTrackingMinDistM, py::arg("single_goal") = false,
        py::arg("threads") = 1,
        "evaluate(policy_path, env='' (the checkpoint's), episodes=100, seed=1000, "
        "planner=semdp.Planner() (eps' 0.5, adaptive lambda), follower=None (the one it was "
        "trained with; '' analytic; or a path; neither for a baseline), d_min=0.2, "
        "single_goal=False, threads=1) -> dict: "
        "the episodes of `semdp eval` (the paper's protocol by default; the same episodes on any "
        "number of threads) with rewards, costs, success, goals and their summary");
}

}  // namespace semdp::python
