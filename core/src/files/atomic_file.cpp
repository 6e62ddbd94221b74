#include "chainlab/files/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

namespace chainlab {

std::optional<std::string> readTextFile(const std::string& path, std::string* error) {
    if (isStandardStream(path)) {
        std::ostringstream buffer;
        buffer << std::cin.rdbuf();
        if (std::cin.bad()) {
            if (error) *error = "read error on standard input";
            return std::nullopt;
        }
        return buffer.str();
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        if (error) *error = std::string("cannot open: ") + std::strerror(errno);
        return std::nullopt;
    }
    // A directory opens as a stream that reads nothing, which would pass for an empty file.
    struct stat info {};
    if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode)) {
        if (error) *error = "cannot read: is a directory";
        return std::nullopt;
    }
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) {
        if (error) *error = "read error";
        return std::nullopt;
    }
    return buffer.str();
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {}

AtomicFile::~AtomicFile() {
    discard();
}

bool AtomicFile::open(std::string* error) {
    discard();
    if (isStandardStream(path_)) {
        stream_ = stdout;
        return true;
    }
    std::string pattern = path_ + ".tmp-XXXXXX";
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    const int fd = ::mkstemp(name.data());
    if (fd < 0) {
        if (error) *error = "cannot write " + path_ + ": " + std::strerror(errno);
        return false;
    }
    temporaryPath_ = name.data();
    stream_ = ::fdopen(fd, "wb");
    if (stream_ == nullptr) {
        ::close(fd);
        ::unlink(temporaryPath_.c_str());
        temporaryPath_.clear();
        if (error) *error = "cannot write " + path_ + ": " + std::strerror(errno);
        return false;
    }
    // mkstemp creates 0600; a data file should have the usual permissions.
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, 0666 & ~mask);
    return true;
}

bool AtomicFile::commit(std::string* error) {
    if (stream_ == nullptr) {
        if (error) *error = "cannot write " + path_ + ": not open";
        return false;
    }
    if (isStandardStream(path_)) {
        stream_ = nullptr;
        if (std::fflush(stdout) == 0) return true;
        if (error) *error = std::string("cannot write standard output: ") + std::strerror(errno);
        return false;
    }
    bool ok = std::fflush(stream_) == 0 && ::fsync(::fileno(stream_)) == 0;
    ok = (std::fclose(stream_) == 0) && ok;
    stream_ = nullptr;
    if (ok) ok = std::rename(temporaryPath_.c_str(), path_.c_str()) == 0;
    if (!ok) {
        if (error) *error = "cannot write " + path_ + ": " + std::strerror(errno);
        ::unlink(temporaryPath_.c_str());
    }
    temporaryPath_.clear();
    return ok;
}

void AtomicFile::discard() {
    if (isStandardStream(path_)) {
        stream_ = nullptr;  // what went out stays out; standard output stays open
        return;
    }
    if (stream_ != nullptr) {
        std::fclose(stream_);
        stream_ = nullptr;
    }
    if (!temporaryPath_.empty()) {
        ::unlink(temporaryPath_.c_str());
        temporaryPath_.clear();
    }
}

bool writeFileAtomically(const std::string& path, const std::string& content, std::string* error) {
    AtomicFile file(path);
    if (!file.open(error)) return false;
    if (std::fwrite(content.data(), 1, content.size(), file.stream()) != content.size()) {
        if (error) *error = "cannot write " + path + ": " + std::strerror(errno);
        return false;
    }
    return file.commit(error);
}

}  // namespace chainlab
