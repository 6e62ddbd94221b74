// chainlab-cli under an MPI launcher (mpirun -np N chainlab-cli map ...): rank 0 runs the
// command as a single process would and hands the cells of its batches out to every rank,
// itself included, in chunks on request (dynamic work sharing); the other ranks only run
// chunks. Each rank runs its chunk with its own threads and SIMD lanes, and rank 0 writes what
// a single process writes. The MPI calls live in a plugin (chainlab-mpi.so) loaded only when the
// process was started by a launcher: a plain run neither loads Open MPI nor needs it installed.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace chainlab::cli {

// Runs the cells of a job (the text rank 0 gave distribute) on this rank; one payload per cell,
// in the order of `cells`.
using ChunkRunner = std::function<std::vector<std::string>(const std::string& job,
                                                           const std::vector<std::size_t>& cells)>;
using CellSink = std::function<void(std::size_t cell, const std::string& payload)>;

struct MpiJobs {
    int rank = 0, size = 1;
    int localSize = 1;  // ranks on this machine (they share its cores)
    // Rank 0: runs cells 0..cellCount−1 of `job` over all ranks in chunks of `chunkCells`;
    // every cell's payload reaches `sink` on the calling thread. Once `cancel` is set no chunk
    // is handed out, and the chunks out are waited for a few seconds; cells never reported
    // are not passed to sink. False, and the reason, when a rank did not answer.
    bool (*distribute)(const std::string& job, std::size_t cellCount, std::size_t chunkCells,
                       const ChunkRunner& run, const CellSink& sink,
                       const std::atomic<bool>& cancel, std::string& error);
    // Ranks > 0: runs the chunks rank 0 sends until rank 0 finishes.
    void (*serve)(const ChunkRunner& run);
    // Every rank, once, last: rank 0 releases the other ranks, then MPI ends. When a rank did
    // not answer, the job is aborted with exitCode (what rank 0 had to write is written).
    void (*finish)(int exitCode);
};

// The plugin's entry point: extern "C" const MpiJobs* chainlab_mpi_jobs(), which initialises
// MPI (threads: funnelled, only the calling thread talks to MPI).
constexpr const char* kMpiJobsSymbol = "chainlab_mpi_jobs";

// True when an MPI launcher started this process (its environment says so).
bool startedByMpiLauncher();

// The MPI side, loaded and initialised on the first call when startedByMpiLauncher() (main does
// it first thing); nullptr otherwise, or with the reason in error when the plugin cannot load.
const MpiJobs* mpiJobs(std::string* error = nullptr);

}  // namespace chainlab::cli
