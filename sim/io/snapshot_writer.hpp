#pragma once
// Writes run.h5: particle time series laid out after H5MD 1.1, every touching contact per frame
// in the /contacts group, observables, the walls and the scene text (docs/FORMAT.md). The file
// is in SWMR mode and flushed after each frame, so a killed run leaves every finished frame
// readable (open it with SWMR read, e.g. h5py.File(path, "r", swmr=True), or run h5clear -s).
#include <filesystem>
#include <memory>

namespace sandpile {

class Simulation;
struct Observables;

class SnapshotWriter {
 public:
  SnapshotWriter(const std::filesystem::path& file, const Simulation& simulation,
                 const std::string& time_step_explanation, bool write_contacts);
  ~SnapshotWriter();
  SnapshotWriter(const SnapshotWriter&) = delete;
  SnapshotWriter& operator=(const SnapshotWriter&) = delete;

  void write_frame(const Simulation& simulation);
  void write_observables(const Simulation& simulation, const Observables& observables);
  std::size_t frames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sandpile
