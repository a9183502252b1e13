#pragma once
// What the binding files of the `sandpile` Python module share: the Frame they hand to Python
// (the C++ Frame, owned here, with the plate its source gave) and each file's registration.
// The bindings only convert arguments; the measures are the functions the command line calls.
#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "analysis/frame.hpp"
#include "cli/frame_source.hpp"

namespace sandpile::python {

struct PyFrame {
  std::shared_ptr<const Frame> frame;
  cli::FrameSource source;            // what it was read from: the plate and the scene come from there
  std::optional<PlateGeometry> plate;  // from plate=, scene= or the run file's own scene
  std::string plate_problem;          // why there is none, said when a measure needs it
  std::string input;                  // the path read, as `sandpile angle` names it
  const PlateGeometry& require_plate() const;
};

// read()'s source options, as the command line's FrameSource; the keyword names are the options'.
using Path = std::variant<std::string, std::vector<std::string>>;
using FrameIndex = std::variant<long, std::string>;
using Strings = std::optional<std::vector<std::string>>;
cli::FrameSource frame_source(const Path& path, const FrameIndex& frame, std::optional<double> time,
                              const Strings& contacts, const Strings& wall_contacts, const Strings& contact_columns,
                              const Strings& wall_contact_columns, const Strings& liggghts_contacts,
                              const Strings& liggghts_wall_contacts, const std::optional<std::vector<double>>& plate,
                              const std::optional<std::string>& scene);

void bind_frame(pybind11::module_& m);
void bind_analysis(pybind11::module_& m);
void bind_run(pybind11::module_& m);
void bind_sweep(pybind11::module_& m);

// An nlohmann JSON document as the plain Python objects json.loads gives.
pybind11::object to_python(const std::string& json_text);

}  // namespace sandpile::python
