// sandpile.sweep_point(): one point of a sweep file, run and analysed as `sandpile sweep --point K`
// does (the GIL released while it runs), so a Python script can farm a sweep's points itself.
// The whole-sweep farm of the command line spawns `sandpile` processes; from Python, farm the
// points with multiprocessing or a job array, then sandpile.sweep_table() writes the table.
#include <pybind11/stl.h>

#include <fstream>
#include <sstream>

#include "cli/sweep/results_table.hpp"
#include "cli/sweep/sweep_file.hpp"
#include "cli/sweep/sweep_point.hpp"
#include "python/bindings.hpp"

namespace py = pybind11;

namespace sandpile::python {
namespace {

py::object sweep_point(const std::string& file, const std::string& out, std::size_t point, int threads, bool quick,
                       bool keep_run) {
  if (threads < 1 || threads > 1024) throw std::invalid_argument("threads: expected 1 to 1024, got " + std::to_string(threads));
  const Sweep sweep = load_sweep(file, quick);
  validate_sweep(sweep);
  if (point >= sweep.points.size()) {
    throw std::invalid_argument("point " + std::to_string(point) + ": " + file + " has " +
                                std::to_string(sweep.points.size()) + " points (0 to " +
                                std::to_string(sweep.points.size() - 1) + ")");
  }
  std::filesystem::create_directories(std::filesystem::path(out) / "points");
  const SweepPoint& p = sweep.points[point];
  if (!point_finished(out, p)) {
    py::gil_scoped_release unlocked;
    run_point(sweep, p, out, PointOptions{threads, keep_run});
  }
  std::ifstream in(point_result(out, p.index));
  std::stringstream text;
  text << in.rdbuf();
  return to_python(text.str());
}

py::dict sweep_table(const std::string& file, const std::string& out, bool quick) {
  const Sweep sweep = load_sweep(file, quick);
  const TableCounts c = write_results_table(sweep, out);
  py::dict d;
  d["finished"] = c.finished, d["failed"] = c.failed, d["pending"] = c.pending;
  d["table"] = (std::filesystem::path(out) / "results.csv").string();
  return d;
}

}  // namespace

void bind_sweep(py::module_& m) {
  m.def("sweep_point", &sweep_point, py::arg("sweep"), py::arg("out"), py::arg("point"), py::kw_only(),
        py::arg("threads") = 1, py::arg("quick") = false, py::arg("keep_run") = true,
        "Runs point `point` of a sweep file into OUT/points/NNNN as `sandpile sweep --point` does (skipped when "
        "already finished) and returns its result.json as a dict.");
  m.def("sweep_table", &sweep_table, py::arg("sweep"), py::arg("out"), py::kw_only(), py::arg("quick") = false,
        "Writes OUT/results.csv and results.json from the points finished so far; returns the counts.");
}

}  // namespace sandpile::python
