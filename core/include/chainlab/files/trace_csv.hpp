// CSV writers that stream trace chunks into an atomic file, and the shortest round-trip text of a
// double.
#pragma once

#include <cstddef>
#include <string>

#include "chainlab/files/atomic_file.hpp"
#include "chainlab/integrate/trace.hpp"

namespace chainlab {

// Streams trace chunks as CSV rows: tau,X0,X1..Xn,V1..Vn (full precision).
class TraceCsvWriter {
  public:
    TraceCsvWriter(std::string path, std::size_t n);
    bool open(std::string* error = nullptr);
    void write(const TraceChunk& chunk);
    void write(const SlowFlowChunk& chunk);  // tau,a1..an,phi1..phin (slow-flow files)
    bool commit(std::string* error = nullptr);

  private:
    AtomicFile file_;
    std::size_t n_;
    bool slowFlowHeader_ = false, headerWritten_ = false;
};

// Shortest round-trip text of a double (for CSV).
std::string formatDouble(double value);

}  // namespace chainlab
