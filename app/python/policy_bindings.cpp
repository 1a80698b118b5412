// semdp.Policy: a `semdp train` or `semdp train-follower` checkpoint (the shipped ones too),
// acting deterministically (the mean action, as `semdp eval` does) or by sampling.
#include <filesystem>

#include "app/python/py_common.h"
#include "engine/core/error.h"
#include "engine/learn/checkpoint.h"

namespace semdp::python {
namespace {

class PyPolicy {
 public:
  PyPolicy(const std::string& path, uint64_t seed) : path_(path) {
    header_ = learn::ReadCheckpointHeader(path);
    agent_ =
        std::make_unique<learn::SacAgent>(learn::SacConfigFromJson(header_.Get("config")), seed);
    info_ = learn::LoadCheckpoint(path, agent_.get());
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
    if (!info_.extra.Has("follower")) return py::none();
    const std::string recorded = info_.extra.Get("follower").AsString();
    if (recorded == "analytic") return py::str("");
    const std::string found = learn::FindRecordedFollower(recorded);
    return found.empty() ? py::object(py::none()) : py::object(py::str(found));
  }

 private:
  std::string path_;
  Json header_;
  std::unique_ptr<learn::SacAgent> agent_;
  learn::CheckpointInfo info_;
};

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
}

}  // namespace semdp::python
