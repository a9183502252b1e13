// sandpile.run(): a scene run as `sandpile run` runs it, with Python's GIL released while it
// steps. Ctrl-C stops it at a checkpoint (KeyboardInterrupt), SIGTERM at a checkpoint and then
// takes its course; a progress callable is called with each progress line's numbers and may stop
// the run by returning something false or raising.
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <cmath>
#include <csignal>
#include <fstream>
#include <iostream>
#include <sstream>

#include "analysis/formats/particle_import.hpp"
#include "cli/made_directory.hpp"
#include "cli/run_output.hpp"
#include "python/bindings.hpp"
#include "sim/run_driver.hpp"
#include "sim/scene/scene_overrides.hpp"

namespace py = pybind11;

namespace sandpile::python {
namespace {

// A Python value as TOML value text for an override: bools, integers (anything with __index__,
// numpy's too) and floats (anything with __float__, written with every digit), strings quoted and
// escaped, lists and tuples as arrays, dicts as inline tables. Raw TOML text: wrap it in
// sandpile.Toml("...").
std::string toml_text(const py::handle& value, const std::string& key) {
  const py::object builtins = py::module_::import("builtins");
  if (py::isinstance<py::bool_>(value) || py::str(py::type::of(value).attr("__name__")).cast<std::string>() == "bool_") {
    return PyObject_IsTrue(value.ptr()) == 1 ? "true" : "false";
  }
  if (py::hasattr(value, "raw_toml")) return value.attr("raw_toml").cast<std::string>();
  if (py::isinstance<py::str>(value)) {
    std::string quoted = "\"";
    for (const char c : value.cast<std::string>()) {
      if (c == '"' || c == '\\') quoted += '\\', quoted += c;
      else if (c == '\n') quoted += "\\n";
      else if (c == '\t') quoted += "\\t";
      else quoted += c;
    }
    return quoted + "\"";
  }
  if (py::hasattr(value, "__index__")) return py::str(builtins.attr("int")(value)).cast<std::string>();
  if (py::hasattr(value, "__float__")) {
    const double x = builtins.attr("float")(value).cast<double>();
    if (!std::isfinite(x)) throw std::invalid_argument("set: " + key + " = " + py::repr(value).cast<std::string>() +
                                                       ": expected a finite number");
    return py::repr(py::float_(x)).cast<std::string>();
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    std::string text = "[";
    for (const py::handle item : value) text += (text.size() > 1 ? ", " : "") + toml_text(item, key);
    return text + "]";
  }
  if (py::isinstance<py::dict>(value)) {
    std::string text = "{";
    for (const auto& [k, v] : value.cast<py::dict>()) {
      text += (text.size() > 1 ? ", " : " ") + py::str(k).cast<std::string>() + " = " + toml_text(v, key);
    }
    return text + " }";
  }
  throw std::invalid_argument("set: " + key + " = " + py::repr(value).cast<std::string>() +
                              ": expected a bool, number, string, list or dict");
}

py::dict progress_dict(const RunProgress& p) {
  py::dict d;
  d["time_s"] = p.time, d["step"] = p.step, d["steps_per_second"] = p.steps_per_second;
  d["particles"] = p.particles, d["above_plate"] = p.above_plate, d["kinetic_energy_J"] = p.kinetic_energy;
  d["eta_s"] = p.eta_seconds;
  return d;
}

// The run's log goes to Python's sys.stdout (a notebook shows it), a line at a time with the GIL.
class PythonLog : public std::stringbuf {
 protected:
  int sync() override {
    const std::string text = str();
    str("");
    if (!text.empty()) {
      py::gil_scoped_acquire locked;
      py::module_::import("sys").attr("stdout").attr("write")(text);
    }
    return 0;
  }
};

py::object run(const std::optional<std::string>& scene_path, const std::optional<std::string>& out,
               const std::optional<py::dict>& set, std::optional<std::int64_t> seed, int threads,
               const std::optional<py::function>& progress, double progress_every, bool force,
               std::optional<double> checkpoint_every, const std::optional<std::string>& resume, bool quiet) {
  // As the command line's --threads, --progress and --checkpoint-every take them.
  if (threads < 1 || threads > 1024) throw std::invalid_argument("threads: expected 1 to 1024, got " + std::to_string(threads));
  if (!(std::isfinite(progress_every) && progress_every >= 0.0)) {
    throw std::invalid_argument("progress_every: expected seconds >= 0, got " + std::to_string(progress_every));
  }
  if (progress && !(progress_every > 0.0)) {
    throw std::invalid_argument("progress: a callback is called every progress_every seconds; give progress_every > 0");
  }
  if (checkpoint_every && !(std::isfinite(*checkpoint_every) && *checkpoint_every >= 0.0)) {
    throw std::invalid_argument("checkpoint_every: expected simulated seconds >= 0, got " + std::to_string(*checkpoint_every));
  }
  RunOptions options;
  options.threads = threads;
  options.progress_every_seconds = progress_every;
  options.force = force;
  options.checkpoint_interval = checkpoint_every;
  // SIGINT (Ctrl-C): a checkpoint, then KeyboardInterrupt; SIGTERM: a checkpoint, then the signal.
  options.stop_on_signals = true;

  std::optional<py::error_already_set> raised;
  if (progress) {
    const py::function callback = *progress;
    options.on_progress = [callback, &raised](const RunProgress& p) {
      py::gil_scoped_acquire locked;
      try {
        const py::object answer = callback(progress_dict(p));
        if (answer.is_none()) return true;
        const int truth = PyObject_IsTrue(answer.ptr());  // Python's own truth, whatever the type
        if (truth < 0) throw py::error_already_set();
        return truth == 1;
      } catch (py::error_already_set& e) {
        raised = std::move(e);  // re-raised once the run has stopped at its checkpoint
        return false;
      }
    };
  }
  PythonLog buffer;
  std::ostream python_log(&buffer);
  std::ostringstream discarded;
  std::ostream& log = quiet ? static_cast<std::ostream&>(discarded) : python_log;

  RunSummary summary;
  std::filesystem::path dir;
  if (resume) {
    if (scene_path || out) throw std::invalid_argument("resume=DIR continues the run in DIR with its stored scene: give no scene or out");
    dir = *resume;
    options.out_dir = dir;
    py::gil_scoped_release unlocked;
    summary = resume_run(options, log);
  } else {
    if (!scene_path) throw std::invalid_argument("run: give a scene file (or resume=DIR)");
    std::vector<SceneOverride> overrides;
    if (seed) overrides.push_back({"run.seed", std::to_string(*seed)});
    if (set) {
      for (const auto& [key, value] : *set) {
        if (!py::isinstance<py::str>(key)) {
          throw std::invalid_argument("set: keys are dotted scene keys as strings (\"table.key\"), got " +
                                      py::repr(key).cast<std::string>());
        }
        overrides.push_back({key.cast<std::string>(), toml_text(value, key.cast<std::string>())});
      }
    }
    Scene scene = load_scene_with_overrides(*scene_path, overrides);
    load_imported_particles(scene);
    const cli::MadeDirectory made(cli::output_directory_of(*scene_path, out.value_or("")));
    dir = cli::prepare_output_directory(*scene_path, out.value_or(""));
    options.out_dir = dir;
    py::gil_scoped_release unlocked;
    summary = run_scene(scene, options, log);
  }
  log.flush();
  if (raised) throw *raised;
  if (summary.interrupted_by_signal == SIGINT) {
    const std::string message = "interrupted at t = " + std::to_string(summary.simulated_time) + " s (step " +
                                std::to_string(summary.steps) + "): checkpoint written; continue with "
                                "sandpile.run(resume=\"" + dir.string() + "\")";
    PyErr_SetString(PyExc_KeyboardInterrupt, message.c_str());
    throw py::error_already_set();
  }
  if (summary.interrupted_by_signal == SIGTERM) {
    // Stopped at its checkpoint; now the signal does what it was sent for: the handler the run
    // found is back, so with none the process ends as the command line does (143), and a Python
    // handler runs here.
    std::raise(SIGTERM);
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  }
  py::dict result;
  if (summary.interrupted_by_signal != 0 || summary.stopped_by_caller) {
    result["stopped"] = true;
    result["signal"] = summary.interrupted_by_signal;
    result["simulated_time"] = summary.simulated_time;
    result["steps"] = summary.steps;
  } else {
    std::ifstream in(dir / "summary.json");
    std::stringstream text;
    text << in.rdbuf();
    result = to_python(text.str());
    result["stopped"] = false;
  }
  result["out"] = dir.string();
  return result;
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("run", &run, py::arg("scene") = py::none(), py::kw_only(), py::arg("out") = py::none(),
        py::arg("set") = py::none(), py::arg("seed") = py::none(), py::arg("threads") = 1,
        py::arg("progress") = py::none(), py::arg("progress_every") = 5.0, py::arg("force") = false,
        py::arg("checkpoint_every") = py::none(), py::arg("resume") = py::none(), py::arg("quiet") = false,
        "Runs a scene as `sandpile run` does, writing OUT/run.h5 and OUT/summary.json, and returns the summary "
        "as a dict (with 'out'). set: {'table.key': value} overrides (docs/SCENE.md); seed: run.seed. "
        "progress(dict) is called every progress_every seconds of wall time with time_s, step, steps_per_second, "
        "particles, above_plate, kinetic_energy_J, eta_s; returning False (or raising) stops the run at a "
        "checkpoint. Ctrl-C stops it at a checkpoint and raises KeyboardInterrupt; resume=OUT continues it.");
}

}  // namespace sandpile::python
