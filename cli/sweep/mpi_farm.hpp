#pragma once
// Runs a sweep's points over MPI ranks (Open MPI, optional at build time): rank 0 hands out one
// point at a time to whichever rank asks next (points differ a lot in cost), the other ranks run
// them; rank 0 writes the table from the points' files, the same table as a local run.
#include <filesystem>
#include <vector>

#include "cli/sweep/local_farm.hpp"
#include "cli/sweep/sweep_file.hpp"

namespace sandpile {

bool mpi_available();  // false when sandpile was built without MPI
// Initialises MPI; returns this process's rank. Throws with the install hint without MPI.
int mpi_start();
void mpi_stop();
// Every rank calls this; returns the failed count on rank 0 (0 elsewhere).
std::size_t run_points_over_mpi(const Sweep& sweep, const std::filesystem::path& out,
                                const std::vector<std::size_t>& todo, const FarmOptions& options,
                                std::size_t already_finished);

}  // namespace sandpile
