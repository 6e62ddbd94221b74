// Runs chainlab-cli as a child process in a scratch directory and captures what it did: the
// exit code (or the signal that killed it), stdout and stderr.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace chainlab::hardening {

namespace fs = std::filesystem;

struct Outcome {
    int exitCode = -1;  // -1 when killed by a signal
    int signal = 0;
    bool timedOut = false;
    std::string out, err;
};

inline std::string slurp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// The chainlab-cli under test ($CHAINLAB_CLI, set by ctest).
inline std::string cliPath() {
    const char* path = std::getenv("CHAINLAB_CLI");
    return path != nullptr ? path : "";
}

// A fresh directory, removed with everything in it when the test ends.
class ScratchDir {
  public:
    ScratchDir() {
        std::string pattern = (fs::temp_directory_path() / "chainlab-hardening-XXXXXX").string();
        if (::mkdtemp(pattern.data()) != nullptr) path_ = pattern;
    }
    ~ScratchDir() {
        std::error_code ec;
        if (!path_.empty()) fs::remove_all(path_, ec);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    const fs::path& path() const { return path_; }

  private:
    fs::path path_;
};

// Starts `program args...` in `cwd` with stdout/stderr to files beside it; `whileRunning` is
// called every few milliseconds with the child's pid until it exits (e.g. to send a signal).
inline Outcome run(const std::vector<std::string>& args, const fs::path& cwd,
                   const fs::path& captureDir,
                   const std::function<void(pid_t, std::chrono::milliseconds)>& whileRunning = {},
                   std::chrono::seconds timeout = std::chrono::seconds(120)) {
    const fs::path outPath = captureDir / "stdout.txt", errPath = captureDir / "stderr.txt";
    std::vector<char*> argv;
    argv.reserve(args.size() + 1);
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const pid_t pid = ::fork();
    if (pid == 0) {
        const int out = ::open(outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int err = ::open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (out < 0 || err < 0 || ::chdir(cwd.c_str()) != 0) ::_exit(126);
        ::dup2(out, STDOUT_FILENO);
        ::dup2(err, STDERR_FILENO);
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    Outcome outcome;
    if (pid < 0) return outcome;
    const auto start = std::chrono::steady_clock::now();
    int status = 0;
    while (::waitpid(pid, &status, WNOHANG) == 0) {
        const auto elapsed = std::chrono::duration_cast<std::chrono::milliseconds>(
            std::chrono::steady_clock::now() - start);
        if (elapsed > timeout) {
            ::kill(pid, SIGKILL);
            ::waitpid(pid, &status, 0);
            outcome.timedOut = true;
            break;
        }
        if (whileRunning) whileRunning(pid, elapsed);
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (WIFEXITED(status)) outcome.exitCode = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) outcome.signal = WTERMSIG(status);
    outcome.out = slurp(outPath);
    outcome.err = slurp(errPath);
    return outcome;
}

// Every file below dir whose name contains ".tmp-" (an AtomicFile never committed).
inline std::vector<std::string> leftoverTemporaries(const fs::path& dir) {
    std::vector<std::string> found;
    std::error_code ec;
    for (const auto& entry : fs::recursive_directory_iterator(dir, ec)) {
        if (entry.path().filename().string().find(".tmp-") != std::string::npos) {
            found.push_back(entry.path().string());
        }
    }
    return found;
}

}  // namespace chainlab::hardening
