// Atomic file writes (a temporary file beside the target, fsync, rename), so nothing is ever
// half-written, and whole-file reads; "-" is standard output or input.
#pragma once

#include <cstdio>
#include <optional>
#include <string>

namespace chainlab {

// The path that names standard input (readTextFile) or standard output (AtomicFile), as the
// command-line convention has it.
constexpr const char* kStandardStream = "-";
inline bool isStandardStream(const std::string& path) {
    return path == kStandardStream;
}

// Reads a whole file, or standard input for "-"; nullopt and a message when it cannot.
std::optional<std::string> readTextFile(const std::string& path, std::string* error = nullptr);

// Writes content to path atomically. Returns false and a message on failure (nothing left).
bool writeFileAtomically(const std::string& path, const std::string& content,
                         std::string* error = nullptr);

// A file being written that appears at its path only on commit(); removed if never committed.
// "-" writes to standard output as it goes: nothing there can be taken back.
class AtomicFile {
  public:
    explicit AtomicFile(std::string path);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    bool open(std::string* error = nullptr);
    std::FILE* stream() { return stream_; }
    bool commit(std::string* error = nullptr);
    void discard();

  private:
    std::string path_, temporaryPath_;
    std::FILE* stream_ = nullptr;
};

}  // namespace chainlab
