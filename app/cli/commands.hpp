// The chainlab-cli commands. Each takes the arguments after the command name and returns the
// process exit code (cli_common.hpp).
#pragma once

#include <string>
#include <vector>

namespace chainlab::cli {

using Arguments = std::vector<std::string>;

int simulateCommand(const Arguments& args);
int slowFlowCommand(const Arguments& args);
int modesCommand(const Arguments& args);
int responseCommand(const Arguments& args);
int presetsCommand(const Arguments& args);

struct Command {
    const char* name;
    const char* summary;
    const char* usage;  // printed by `chainlab-cli COMMAND --help`
    int (*run)(const Arguments& args);
};

const std::vector<Command>& commands();

// True (and prints the command's usage) when args ask for help.
bool helpRequested(const char* commandName, const Arguments& args);

}  // namespace chainlab::cli
