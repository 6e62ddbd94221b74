// The chainlab-cli commands. Each takes its parsed options (declared in command_table.cpp) and
// returns the process exit code (cli_common.hpp).
#pragma once

#include <string>
#include <vector>

#include "chainlab/batch/sweep.hpp"
#include "chainlab/files/hdf5_output.hpp"
#include "cli_common.hpp"
#include "command_spec.hpp"

namespace chainlab::cli {

using Arguments = std::vector<std::string>;

int simulateCommand(const Options& options);
int slowFlowCommand(const Options& options);
int modesCommand(const Options& options);
int responseCommand(const Options& options);
int presetsCommand(const Options& options);
int sweepCommand(const Options& options);           // sweep_commands.cpp
int mapCommand(const Options& options);             // sweep_commands.cpp
int reproduceCommand(const Options& options);       // reproduce_commands.cpp
int sectionCommand(const Options& options);         // section_commands.cpp
int bifurcationCommand(const Options& options);     // section_commands.cpp
int lyapunovCommand(const Options& options);        // analysis_commands.cpp
int spectrumCommand(const Options& options);        // analysis_commands.cpp
int mergeCommand(const Options& options);           // merge_command.cpp
int floquetCommand(const Options& options);         // floquet_commands.cpp
int basinsCommand(const Options& options);          // basin_commands.cpp
int multistabilityCommand(const Options& options);  // basin_commands.cpp
int steadyCommand(const Options& options);          // continuation_commands.cpp
int continueCommand(const Options& options);        // continuation_commands.cpp
int spaceTimeCommand(const Options& options);       // spacetime_commands.cpp
int completionCommand(const Options& options);      // completion_command.cpp

// The root attributes of an HDF5 trace (spacetime_commands.cpp): scenario, chainlab_version.
H5Attributes traceAttributes(const Scenario& scenario);

// Shared by sweep, map and reproduce (sweep_commands.cpp): runs with a progress line on stderr
// and Ctrl+C as cancel, over every rank when started by mpirun (distributed_jobs.hpp), or only
// `cells` (a shard) when given; writes a PNG through the GUI's plot classes when built with them.
struct SweepRunReport {
    SweepResult result;
    bool interrupted = false;
    std::string firstFailure;
};
SweepRunReport runSweepWithProgress(const SweepDefinition& definition, int threads, bool quiet,
                                    const std::string& label,
                                    const std::vector<std::size_t>& cells = {});
// An empty title: the figure is titled by the sweep (what was swept, Ω's rule, n).
bool writePng(const SweepResult& result, const std::string& path, const std::string& quantity,
              const std::string& title, std::string& error);

struct Command {
    CommandSpec spec;  // what it takes: the parser, --help and the completion's words
    int (*run)(const Options& options);
};

const std::vector<Command>& commands();
const Command* findCommand(const std::string& name);  // nullptr: no such command

}  // namespace chainlab::cli
