// The chainlab-cli commands. Each takes the arguments after the command name and returns the
// process exit code (cli_common.hpp).
#pragma once

#include <string>
#include <vector>

#include "chainlab/batch/sweep.hpp"
#include "chainlab/files/hdf5_output.hpp"

namespace chainlab::cli {

using Arguments = std::vector<std::string>;

int simulateCommand(const Arguments& args);
int slowFlowCommand(const Arguments& args);
int modesCommand(const Arguments& args);
int responseCommand(const Arguments& args);
int presetsCommand(const Arguments& args);
int sweepCommand(const Arguments& args);           // sweep_commands.cpp
int mapCommand(const Arguments& args);             // sweep_commands.cpp
int reproduceCommand(const Arguments& args);       // reproduce_commands.cpp
int sectionCommand(const Arguments& args);         // section_commands.cpp
int bifurcationCommand(const Arguments& args);     // section_commands.cpp
int lyapunovCommand(const Arguments& args);        // analysis_commands.cpp
int spectrumCommand(const Arguments& args);        // analysis_commands.cpp
int mergeCommand(const Arguments& args);           // merge_command.cpp
int floquetCommand(const Arguments& args);         // floquet_commands.cpp
int basinsCommand(const Arguments& args);          // basin_commands.cpp
int multistabilityCommand(const Arguments& args);  // basin_commands.cpp
int steadyCommand(const Arguments& args);          // continuation_commands.cpp
int continueCommand(const Arguments& args);        // continuation_commands.cpp
int spaceTimeCommand(const Arguments& args);       // spacetime_commands.cpp
int completionCommand(const Arguments& args);      // completion_command.cpp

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
    const char* name;
    const char* summary;
    const char* usage;  // printed by `chainlab-cli COMMAND --help`
    int (*run)(const Arguments& args);
};

const std::vector<Command>& commands();
// The usage text --help prints: the command's own, with the scenario options when it reads one.
std::string commandUsage(const Command& command);

// True (and prints the command's usage) when args ask for help.
bool helpRequested(const char* commandName, const Arguments& args);

}  // namespace chainlab::cli
