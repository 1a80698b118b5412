// The `semdp._semdp` extension: a thin pybind11 layer over the C++ environments, the SE-MDP
// loop, the planner, checkpoints and the headless renderer; NumPy in and out (float64), the GIL
// released while C++ works. Bad input (an unknown name, a wrong shape, NaN) raises ValueError
// with the CLI's message; other failures RuntimeError. The package `semdp` (semdp/__init__.py)
// re-exports it and adds the gymnasium-style wrapper.
#include "app/python/py_common.h"
#include "engine/core/error.h"

PYBIND11_MODULE(_semdp, m) {
  namespace py = pybind11;
  m.doc() = "semdp: Safety-Gym arenas, the SE-MDP safety layer and its renderer, from C++";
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
  semdp::python::BindEnvs(m);
  semdp::python::BindPlanner(m);
  semdp::python::BindRender(m);
  semdp::python::BindSemdpEnv(m);
  semdp::python::BindPolicy(m);
}
