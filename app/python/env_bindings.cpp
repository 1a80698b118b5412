// The environments of the `semdp` Python module: one Safety-Gym arena (PyEnv) and n of them
// stepped by C++ threads (VectorEnv), with Safety-Gymnasium conventions:
//   env = semdp.make("PointGoal1", seed=0)
//   obs, info = env.reset(seed=None)
//   obs, reward, cost, terminated, truncated, info = env.step(action)
#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "app/python/py_common.h"
#include "engine/core/error.h"

namespace semdp::python {

Array ToArray(const std::vector<double>& v) {
  Array a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

Array PointsTo(const std::vector<Vec2>& pts) {
  Array a({static_cast<py::ssize_t>(pts.size()), py::ssize_t{2}});
  for (size_t i = 0; i < pts.size(); ++i) {
    a.mutable_at(i, 0) = pts[i].x();
    a.mutable_at(i, 1) = pts[i].y();
  }
  return a;
}

std::vector<double> ActionFrom(const Array& a) {
  if (a.ndim() != 1) ThrowBadInput("the action must be a 1-D array");
  return std::vector<double>(a.data(), a.data() + a.shape(0));
}

Array BoxSpace::Low() const {
  Array a(shape);
  std::fill(a.mutable_data(), a.mutable_data() + a.size(), low_value);
  return a;
}

Array BoxSpace::High() const {
  Array a(shape);
  std::fill(a.mutable_data(), a.mutable_data() + a.size(), high_value);
  return a;
}

bool BoxSpace::Contains(const Array& x) const {
  if (x.ndim() != static_cast<py::ssize_t>(shape.size())) return false;
  for (size_t i = 0; i < shape.size(); ++i)
    if (x.shape(i) != shape[i]) return false;
  const double* d = x.data();
  for (py::ssize_t i = 0; i < x.size(); ++i)
    if (!(d[i] >= low_value && d[i] <= high_value)) return false;
  return true;
}

Array BoxSpace::Sample() const {
  if (!std::isfinite(low_value) || !std::isfinite(high_value))
    ThrowBadInput("sample(): this space is unbounded");
  Array a(shape);
  for (py::ssize_t i = 0; i < a.size(); ++i)
    a.mutable_data()[i] = rng->Uniform(low_value, high_value);
  return a;
}

namespace {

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

}  // namespace

PyEnv::PyEnv(const std::string& name, std::optional<uint64_t> seed, bool single_goal,
             int max_steps) {
  EnvOptions o;
  o.single_goal = single_goal;
  o.max_steps = max_steps;
  env_ = std::make_unique<Env>(ParseEnvName(name), o);
  next_seed_ = seed.value_or(0);
  action_space_ = {{static_cast<py::ssize_t>(env_->action_dim())}, -1, 1};
  action_space_.rng = std::make_shared<Rng>(next_seed_ ^ 0xa5a5ULL);
}

py::tuple PyEnv::Reset(std::optional<uint64_t> seed, const py::object& options) {
  if (!options.is_none()) ThrowBadInput("reset() takes no options");
  const uint64_t s = seed.value_or(next_seed_);
  next_seed_ = s + 1;
  std::vector<double> obs;
  {
    py::gil_scoped_release release;
    obs = env_->reset(s);
  }
  last_reward_ = last_cost_ = episode_reward_ = episode_cost_ = 0;
  return py::make_tuple(ToArray(obs), Info(*env_, nullptr));
}

py::tuple PyEnv::Step(const Array& action) {
  const std::vector<double> a = ActionFrom(action);
  StepResult r;
  {
    py::gil_scoped_release release;
    r = env_->step(a);
  }
  last_reward_ = r.reward;
  last_cost_ = r.cost;
  episode_reward_ += r.reward;
  episode_cost_ += r.cost;
  const bool truncated = r.info.time_limit;
  const bool terminated = r.done && !truncated;
  return py::make_tuple(ToArray(r.obs), r.reward, r.cost, terminated, truncated, Info(*env_, &r));
}

BoxSpace PyEnv::ObservationSpace() const {
  return {{static_cast<py::ssize_t>(env_->obs_dim())}, -INFINITY, INFINITY};
}

py::array_t<uint8_t> PyEnv::Render(const RenderRequest& request) {
  return RenderToArray(&renderer_, *env_, nullptr, request, {episode_reward_, episode_cost_});
}

namespace {

// n environments stepped by C++ threads, batched arrays in and out. Environment i starts with
// seed + i; when its episode ends it resets at once with its next seed (seed + i + n, + 2n, ...)
// and info["final_obs"] holds the last observation of the ended episode. The calling thread
// steps its share too; the others spin briefly before they sleep, since a step (0.1-1 ms) is
// about as long as waking a sleeping thread on this kind of machine.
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
    errors_.resize(n);
    workers_ = std::min(t, n);
    for (int w = 1; w < workers_; ++w) pool_.emplace_back([this, w] { Work(w); });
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
      pending_.store(workers_ - 1, std::memory_order_relaxed);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        generation_.fetch_add(1, std::memory_order_release);
      }
      if (sleepers_.load() > 0) wake_.notify_all();
      StepShare(0);
      for (int spins = 0; pending_.load(std::memory_order_acquire) > 0; ++spins)
        if (spins > 64) std::this_thread::yield();
    }
    for (const std::string& e : errors_)
      if (!e.empty()) ThrowBadInput(e);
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

  // Environments w, w + workers, ...; an error is kept with its environment.
  void StepShare(int w) {
    for (int i = w; i < n_; i += workers_) {
      errors_[i].clear();
      try {
        const int act = envs_[i]->action_dim();
        const std::vector<double> a(actions_.begin() + static_cast<size_t>(i) * act,
                                    actions_.begin() + static_cast<size_t>(i + 1) * act);
        results_[i] = envs_[i]->step(a);
        if (results_[i].done) {
          final_obs_[i] = results_[i].obs;
          ++episodes_[i];
          results_[i].obs = envs_[i]->reset(SeedOf(i));
        }
      } catch (const std::exception& e) {
        errors_[i] = e.what();
      }
    }
  }

  void Work(int w) {
    long long seen = 0;
    for (;;) {
      // Spin a little (about 0.2 ms), then sleep until the next step or the end.
      for (int spins = 0; generation_.load(std::memory_order_acquire) == seen && spins < 4000;
           ++spins)
        if (spins > 64) std::this_thread::yield();
      if (generation_.load(std::memory_order_acquire) == seen) {
        std::unique_lock<std::mutex> lock(mutex_);
        ++sleepers_;
        wake_.wait(lock, [&] { return quit_ || generation_.load() != seen; });
        --sleepers_;
        if (quit_) return;
      }
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (quit_) return;
      }
      seen = generation_.load(std::memory_order_acquire);
      StepShare(w);
      pending_.fetch_sub(1, std::memory_order_release);
    }
  }

  int n_, workers_ = 1;
  uint64_t seed_;
  std::vector<std::unique_ptr<Env>> envs_;
  std::vector<long long> episodes_;
  std::vector<double> actions_;
  std::vector<StepResult> results_;
  std::vector<std::vector<double>> final_obs_;
  std::vector<std::string> errors_;  // per environment, from the last step
  std::vector<std::thread> pool_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::atomic<long long> generation_{0};
  std::atomic<int> pending_{0}, sleepers_{0};
  bool quit_ = false;  // guarded by mutex_
};

std::string StripAlias(const std::string& name) {
  return ParseEnvName(name).Name();  // accepts Safexp-...-v0 too
}

}  // namespace

void BindEnvs(py::module_& m) {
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
      .def("sample", &BoxSpace::Sample, "a uniform sample (bounded spaces)")
      .def(
          "seed", [](BoxSpace& b, uint64_t s) { *b.rng = Rng(s); }, py::arg("seed"),
          "seeds sample()")
      .def("__repr__", [](const BoxSpace& b) {
        return "Box(" + std::to_string(b.low_value) + ", " + std::to_string(b.high_value) + ", (" +
               std::to_string(b.shape[0]) + ",), float64)";
      });

  py::class_<PyEnv>(m, "Env", "One Safety-Gym arena (make() builds it)")
      .def("reset", &PyEnv::Reset, py::arg("seed") = py::none(), py::arg("options") = py::none(),
           "reset(seed=None, options=None) -> (obs, info); no seed: the next one")
      .def("step", &PyEnv::Step, py::arg("action"),
           "step(action) -> (obs, reward, cost, terminated, truncated, info)")
      .def(
          "render",
          [](PyEnv& e, int width, int height, const std::string& camera,
             const std::string& overlays, bool quality) {
            return e.Render({width, height, camera, overlays, quality});
          },
          py::arg("width") = 640, py::arg("height") = 360, py::arg("camera") = "follow",
          py::arg("overlays") = "all", py::arg("quality") = false,
          "render(width, height, camera, overlays) -> uint8 array (height, width, 3), headless")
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
}

}  // namespace semdp::python
