#pragma once
// What the binding files of the `sandpile` Python module share: the Frame they hand to Python
// (the C++ Frame, owned here, with the plate its source gave) and each file's registration.
// The bindings only convert arguments; the measures are the functions the command line calls.
#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <string>

#include "analysis/frame.hpp"

namespace sandpile::python {

struct PyFrame {
  std::shared_ptr<const Frame> frame;
  std::optional<PlateGeometry> plate;  // from plate=, scene= or the run file's own scene
  std::string plate_problem;          // why there is none, said when a measure needs it
  std::string input;                  // the path read, as `sandpile angle` names it
  const PlateGeometry& require_plate() const;
};

void bind_frame(pybind11::module_& m);
void bind_analysis(pybind11::module_& m);
void bind_run(pybind11::module_& m);

// An nlohmann JSON document as the plain Python objects json.loads gives.
pybind11::object to_python(const std::string& json_text);

}  // namespace sandpile::python
