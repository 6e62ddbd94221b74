// chainlab-cli: the headless front end of the ChainLab core, for batch work and scripts.
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "distributed_jobs.hpp"
#include "mpi_jobs.hpp"
#include "provenance.hpp"

#ifndef CHAINLAB_VERSION
#define CHAINLAB_VERSION "0.0.0"
#endif

namespace chainlab::cli {

void printHelp(std::FILE* out = stdout) {
    std::fprintf(out,
                 "chainlab-cli %s — periodically driven chain of coupled Duffing oscillators\n\n"
                 "usage: chainlab-cli COMMAND [OPTIONS]\n\ncommands:\n",
                 CHAINLAB_VERSION);
    for (const Command& c : commands()) {
        std::fprintf(out, "  %-15s %s\n", c.spec.name.c_str(), c.spec.summary.c_str());
    }
    std::fprintf(
        out,
        "\n`chainlab-cli COMMAND --help` shows a command's options.\n"
        "files: - is standard output for --csv, --json, --png (one of them; the table is then\n"
        "       left out) and standard input for --scenario and --load; --png FILE writes PDF\n"
        "       or SVG when FILE ends in .pdf or .svg; every JSON written carries provenance:\n"
        "       chainlab_version, command_line and the whole scenario\n"
        "exit codes: 0 ok, 2 bad input (one line per problem, naming the field),\n"
        "            3 solver failure (data computed so far is written), 130 interrupted\n");
}

}  // namespace chainlab::cli

namespace {

// Parses the command's options by its declaration and runs it: --help prints the help made
// from the same declaration; a refused option is a usage error naming it.
int runParsed(const chainlab::cli::Command& command, const chainlab::cli::Arguments& args) {
    using namespace chainlab::cli;
    Options options(command.spec);
    std::vector<std::string> errors;
    switch (parseArguments(command.spec, args, options, errors)) {
        case ParseOutcome::HelpAsked:
            std::fputs(helpText(command.spec).c_str(), stdout);
            return kExitOk;
        case ParseOutcome::Refused:
            for (const std::string& e : errors) std::cerr << "chainlab-cli: " << e << "\n";
            return kExitBadInput;
        case ParseOutcome::Parsed:
            break;
    }
    try {
        return command.run(options);
    } catch (const std::logic_error& e) {  // a command reading an option it does not declare
        std::cerr << "chainlab-cli: internal error: " << e.what() << "\n";
        return 1;
    }
}

int runCommand(int argc, char** argv) {
    using namespace chainlab::cli;
    if (argc < 2) {
        printHelp(stderr);  // a usage error: the help goes to stderr, stdout stays clean
        return kExitBadInput;
    }
    const std::string name = argv[1];
    if (name == "help" && argc > 2) {  // `chainlab-cli help COMMAND` = `COMMAND --help`
        if (const Command* c = findCommand(argv[2])) return runParsed(*c, {"--help"});
    }
    if (name == "--help" || name == "-h" || name == "help") {
        printHelp();
        return kExitOk;
    }
    if (name == "--version" || name == "-V") {
        std::printf("chainlab-cli %s\n", CHAINLAB_VERSION);
        return kExitOk;
    }
    if (const Command* c = findCommand(name))
        return runParsed(*c, Arguments(argv + 2, argv + argc));
    std::cerr << "chainlab-cli: unknown command \"" << name << "\" (see chainlab-cli --help)\n";
    return kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace chainlab::cli;
    recordCommandLine(argc, argv);
    if (!startedByMpiLauncher()) return runCommand(argc, argv);
    // Under mpirun every rank starts here: rank 0 runs the command, the others serve its cells.
    std::string error;
    const MpiJobs* mpi = mpiJobs(&error);
    if (mpi == nullptr) {
        std::cerr << "chainlab-cli: started by an MPI launcher, but " << error << "\n";
        return kExitBadInput;
    }
    if (mpi->rank != 0) {
        {
            const InterruptGuard guard;
            mpi->serve(runJobCells);
        }
        mpi->finish(kExitOk);
        return kExitOk;
    }
    const int code = runCommand(argc, argv);
    mpi->finish(code);
    return code;
}
