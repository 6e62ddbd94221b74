// HDF5 files of traces and of sweep and map results, for runs whose CSV would be gigabytes:
// chunked, shuffled and deflate-compressed datasets that h5py, pandas or any HDF5 reader opens.
// Written as a temporary file beside the target and renamed on commit, as files/atomic_file.hpp's
// AtomicFile. Optional at build time (CHAINLAB_HDF5): without it every writer fails with
// kNoHdf5Message.
//
// A trace: datasets tau (K), X0 (K), X (K × n), V (K × n) in row order of the samples, and the
// string attributes given (e.g. scenario, chainlab_version) on the root group.
// A sweep or map: one dataset per cell quantity in cell order (index = ix + nx·iy for a map):
// the axis values x (and y for a map; the parameter in their attribute "parameter", both in the
// root's "axes"), Omega, status (0 pending, 1 ok, 2 failed,
// 3 cancelled), period (0 unless periodic), and per reported oscillator (cells × oscillators)
// dtau_max, r_max, dtau_max_neighbour, r_max_neighbour, amplitude, harmonic_amplitude, range
// (NaN when not computed); attributes definition (the sweep JSON's definition), oscillators, and
// those given.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "chainlab/batch/sweep.hpp"
#include "chainlab/integrate/trace.hpp"

namespace chainlab {

bool hdf5Available();
constexpr const char* kNoHdf5Message =
    "this build of ChainLab has no HDF5 output (rebuild with libhdf5-dev installed and "
    "-DCHAINLAB_HDF5=ON)";

// String attributes of a file's root group: name, value.
using H5Attributes = std::vector<std::pair<std::string, std::string>>;

class TraceH5Writer {
  public:
    TraceH5Writer(std::string path, std::size_t n, H5Attributes attributes);
    ~TraceH5Writer();  // an uncommitted file is removed
    TraceH5Writer(const TraceH5Writer&) = delete;
    TraceH5Writer& operator=(const TraceH5Writer&) = delete;

    bool open(std::string* error = nullptr);
    // Appends the chunk's samples from `first` on.
    void write(const TraceChunk& chunk, std::size_t first = 0);
    std::size_t samples() const;
    bool commit(std::string* error = nullptr);

    // The datasets' chunk shape (rows, columns) for a trace of n oscillators: about 1 MiB each.
    static std::pair<std::size_t, std::size_t> chunkShape(std::size_t n);

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

bool writeSweepH5(const std::string& path, const SweepResult& result,
                  const H5Attributes& attributes, std::string* error = nullptr);

}  // namespace chainlab
