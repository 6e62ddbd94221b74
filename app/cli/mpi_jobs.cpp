#include "mpi_jobs.hpp"

#include <cstdlib>
#include <mutex>

#include "plugin_loader.hpp"

namespace chainlab::cli {

bool startedByMpiLauncher() {
    // Open MPI's mpirun, and the PMI/PMIx launchers of MPICH, Slurm's srun and others.
    for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"}) {
        if (std::getenv(variable) != nullptr) return true;
    }
    return false;
}

const MpiJobs* mpiJobs(std::string* error) {
    static std::once_flag once;
    static const MpiJobs* jobs = nullptr;
    static std::string reason = "not started by an MPI launcher";
    std::call_once(once, [] {
        if (!startedByMpiLauncher()) return;
#ifdef CHAINLAB_MPI_PLUGIN_NAME
        using Entry = const MpiJobs* (*)();
        const auto entry = reinterpret_cast<Entry>(
            loadPluginEntry("MPI plugin", "CHAINLAB_MPI_PLUGIN", CHAINLAB_MPI_PLUGIN_NAME,
                            CHAINLAB_MPI_PLUGIN_INSTALLED, kMpiJobsSymbol, reason));
        if (entry != nullptr) jobs = entry();
#else
        reason = "this chainlab-cli was built without MPI (CHAINLAB_MPI=OFF)";
#endif
    });
    if (jobs == nullptr && error != nullptr) *error = reason;
    return jobs;
}

}  // namespace chainlab::cli
