// The `sandpile._sandpile` extension: frames as numpy arrays without copies, the analysis the
// command line runs, and runs of scenes (python/sandpile/__init__.py is its public face).
#include <pybind11/pybind11.h>

#include "python/bindings.hpp"
#include "sim/scene/scene_error.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_sandpile, m) {
  m.doc() = "sandpile: DEM of spheres with rolling friction, and heap analysis (C++ core)";
  // A scene the parser refuses is a ValueError whose message names the file, key and what was expected.
  py::register_exception<sandpile::SceneError>(m, "SceneError", PyExc_ValueError);
  sandpile::python::bind_frame(m);
  sandpile::python::bind_analysis(m);
  sandpile::python::bind_run(m);
  sandpile::python::bind_sweep(m);
}
