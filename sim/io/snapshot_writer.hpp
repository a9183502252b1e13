#pragma once
// Writes run.h5: particle time series laid out after H5MD 1.1, every touching contact per frame
// in the /contacts group, observables, the walls and the scene text (docs/FORMAT.md). The file
// is in SWMR mode and flushed after each frame, so a killed run leaves every finished frame
// readable (open it with SWMR read, e.g. h5py.File(path, "r", swmr=True), or run h5clear -s).
// Every dataset carries a Fletcher32 checksum. A write that fails (a full disk) throws one line
// naming the file and the frame; the frames flushed before it stay readable.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

namespace sandpile {

class Simulation;
struct Observables;

// How far a run.h5 has got: what a checkpoint records so a resumed run continues the file.
struct SnapshotCounts {
  std::uint64_t frames = 0;        // rows of the particle and contact frame series
  std::uint64_t observations = 0;  // rows of the observables series
  std::uint64_t pair_rows = 0, wall_rows = 0;  // rows of the per-contact datasets
};

class SnapshotWriter {
 public:
  // A new file (refuses nothing: the caller decides whether an old one may go).
  SnapshotWriter(const std::filesystem::path& file, const Simulation& simulation,
                 const std::string& time_step_explanation, bool write_contacts);
  // An existing file of an interrupted run, cut back to `keep` and continued from there.
  SnapshotWriter(const std::filesystem::path& file, const SnapshotCounts& keep, bool write_contacts);
  ~SnapshotWriter();
  SnapshotWriter(const SnapshotWriter&) = delete;
  SnapshotWriter& operator=(const SnapshotWriter&) = delete;

  void write_frame(const Simulation& simulation);
  void write_observables(const Simulation& simulation, const Observables& observables);
  std::size_t frames() const;
  SnapshotCounts counts() const;
  // Closes the file now, reporting a failure (the destructor cannot).
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sandpile
