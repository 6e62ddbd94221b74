// chainlab-cli run as a process from a test: a scratch directory per test, and the exit code,
// stdout and stderr of one command line.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "chainlab/files/atomic_file.hpp"

namespace chainlab::clitest {

struct Result {
    int code = -1;
    std::string out, err;
};

class CliTest : public ::testing::Test {
  protected:
    void SetUp() override {
        const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
        dir = std::filesystem::temp_directory_path() /
              (std::string("chainlab-cli-") + test->test_suite_name() + "-" + test->name());
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
    }
    void TearDown() override { std::filesystem::remove_all(dir); }

    // CHAINLAB_CLI with the arguments, through the shell; stderr captured in the scratch folder.
    Result run(const std::string& arguments) const {
        return runCommand(std::string(CHAINLAB_CLI) + " " + arguments);
    }
    // Any command line (e.g. the CLI under mpirun), the same way.
    Result runCommand(const std::string& commandLine) const {
        const std::string errFile = (dir / "stderr.txt").string();
        const std::string command = commandLine + " 2>" + errFile;
        Result r;
        FILE* pipe = popen(command.c_str(), "r");
        char buffer[4096];
        std::size_t got = 0;
        while ((got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) r.out.append(buffer, got);
        const int status = pclose(pipe);
        r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        r.err = readTextFile(errFile).value_or("");
        return r;
    }
    std::string path(const std::string& name) const { return (dir / name).string(); }
    std::string read(const std::string& name) const {
        return readTextFile(path(name)).value_or("");
    }
    // The files a command wrote: all but its captured stderr and the inputs a test wrote (*.in).
    std::size_t files() const {
        std::size_t count = 0;
        for (const auto& entry : std::filesystem::directory_iterator(dir)) {
            if (entry.path().filename() != "stderr.txt" && entry.path().extension() != ".in") {
                ++count;
            }
        }
        return count;
    }
    std::filesystem::path dir;
};

}  // namespace chainlab::clitest
