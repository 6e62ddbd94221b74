#include "chainlab/files/trace_csv.hpp"

#include <charconv>

namespace chainlab {

std::string formatDouble(double value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

namespace {
// Appends the shortest round-trip text of v and a separator to out.
inline void appendField(std::string& out, double v, char separator) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    out.append(buffer, result.ptr);
    out.push_back(separator);
}
}  // namespace

TraceCsvWriter::TraceCsvWriter(std::string path, std::size_t n) : file_(std::move(path)), n_(n) {}

bool TraceCsvWriter::open(std::string* error) {
    return file_.open(error);
}

void TraceCsvWriter::write(const TraceChunk& chunk) {
    if (!headerWritten_) {
        std::string header = "tau,X0";
        for (std::size_t i = 1; i <= n_; ++i) header += ",X" + std::to_string(i);
        for (std::size_t i = 1; i <= n_; ++i) header += ",V" + std::to_string(i);
        header += "\n";
        std::fputs(header.c_str(), file_.stream());
        headerWritten_ = true;
    }
    std::string line;
    for (std::size_t s = 0; s < chunk.samples(); ++s) {
        line.clear();
        appendField(line, chunk.tau[s], ',');
        appendField(line, chunk.x0[s], ',');
        for (std::size_t i = 0; i < n_; ++i) appendField(line, chunk.position(s, i), ',');
        for (std::size_t i = 0; i < n_; ++i) {
            appendField(line, chunk.velocity(s, i), i + 1 == n_ ? '\n' : ',');
        }
        std::fwrite(line.data(), 1, line.size(), file_.stream());
    }
}

void TraceCsvWriter::write(const SlowFlowChunk& chunk) {
    if (!headerWritten_) {
        std::string header = "tau";
        for (std::size_t i = 1; i <= n_; ++i) header += ",a" + std::to_string(i);
        for (std::size_t i = 1; i <= n_; ++i) header += ",phi" + std::to_string(i);
        header += "\n";
        std::fputs(header.c_str(), file_.stream());
        headerWritten_ = slowFlowHeader_ = true;
    }
    std::string line;
    for (std::size_t s = 0; s < chunk.samples(); ++s) {
        line.clear();
        appendField(line, chunk.tau[s], ',');
        for (std::size_t i = 0; i < n_; ++i) appendField(line, chunk.a[s * n_ + i], ',');
        for (std::size_t i = 0; i < n_; ++i) {
            appendField(line, chunk.phi[s * n_ + i], i + 1 == n_ ? '\n' : ',');
        }
        std::fwrite(line.data(), 1, line.size(), file_.stream());
    }
}

bool TraceCsvWriter::commit(std::string* error) {
    if (std::ferror(file_.stream())) {
        if (error) *error = "write error";
        file_.discard();
        return false;
    }
    return file_.commit(error);
}

}  // namespace chainlab
