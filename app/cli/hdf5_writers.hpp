// The CLI's HDF5 output (--h5: traces, sweeps and maps), in a plugin loaded when --h5 is first
// asked for: libhdf5 and the libraries it pulls in (curl, krb5, gnutls, ...) are then mapped and
// relocated only by the runs that write HDF5, not at every start of the CLI.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "chainlab/batch/sweep.hpp"
#include "chainlab/files/hdf5_output.hpp"
#include "chainlab/integrate/trace.hpp"

namespace chainlab::cli {

// A trace file being written (TraceH5Writer behind the plugin's boundary); an uncommitted one
// is removed when destroyed.
class TraceFileWriter {
  public:
    virtual ~TraceFileWriter() = default;
    virtual bool open(std::string* error) = 0;
    // Appends the chunk's samples from `first` on.
    virtual void write(const TraceChunk& chunk, std::size_t first) = 0;
    virtual bool commit(std::string* error) = 0;
};

struct Hdf5Writers {
    std::unique_ptr<TraceFileWriter> (*traceWriter)(const std::string& path, std::size_t n,
                                                    const H5Attributes& attributes);
    bool (*writeSweep)(const std::string& path, const SweepResult& result,
                       const H5Attributes& attributes, std::string* error);
};

constexpr const char* kHdf5WritersSymbol = "chainlab_hdf5_writers";

// The writers, loaded on first use; nullptr and the reason in `error` when this build has no
// HDF5 output (kNoHdf5Message) or the plugin cannot be loaded.
const Hdf5Writers* hdf5Writers(std::string* error = nullptr);

}  // namespace chainlab::cli
