// The jobs that the ranks of an MPI run share (mpi_jobs.hpp): sweeps, maps and basin maps by
// cells, bifurcation diagrams by direction. The job text every rank runs cells of, and rank 0's
// assembly of the result that a single process would have computed.
#pragma once

#include <string>
#include <vector>

#include "chainlab/batch/basins.hpp"
#include "chainlab/batch/bifurcation.hpp"
#include "chainlab/batch/sweep.hpp"
#include "mpi_jobs.hpp"

namespace chainlab::cli {

// Runs the cells of any job text this file writes, on the calling rank, polling Ctrl+C (and
// the launcher's SIGTERM) as cancel: the ChunkRunner of every rank.
std::vector<std::string> runJobCells(const std::string& job, const std::vector<std::size_t>& cells);

// The sweep's cells run over every rank (rank 0 included), the result assembled in cell order:
// the same cells as runSweep's. options.threads (0: this machine's cores shared among its
// ranks) are the threads per rank; cells not reached after a cancel or a lost rank are
// Cancelled. options.onCell is called on this thread.
SweepResult runSweepOverRanks(const MpiJobs& mpi, const SweepDefinition& definition,
                              const SweepOptions& options, std::string& error);

// The basin map's cells run over every rank, each to its verdict; rank 0 catalogues the
// attractors in cell order, as runBasinMap does. options.onCell is called on this thread.
BasinMap runBasinMapOverRanks(const MpiJobs& mpi, const BasinMapDefinition& definition,
                              const BasinOptions& options, std::string& error);

// Both directions of the diagram at once on two ranks (each a chain of cells continued from the
// one before, so a direction is the unit). options.onCell is called once per direction's cells
// as they arrive. A direction not returned (a cancel, a lost rank) is Cancelled.
BifurcationResult runBifurcationOverRanks(const MpiJobs& mpi,
                                          const BifurcationDefinition& definition,
                                          const BifurcationOptions& options, std::string& error);

}  // namespace chainlab::cli
