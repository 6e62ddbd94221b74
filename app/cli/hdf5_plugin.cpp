// The plugin side of hdf5_writers.hpp: the core's HDF5 writers behind one table.
#include "hdf5_writers.hpp"

namespace {

class Hdf5TraceFile final : public chainlab::cli::TraceFileWriter {
  public:
    Hdf5TraceFile(const std::string& path, std::size_t n, const chainlab::H5Attributes& attributes)
        : writer_(path, n, attributes) {}
    bool open(std::string* error) override { return writer_.open(error); }
    void write(const chainlab::TraceChunk& chunk, std::size_t first) override {
        writer_.write(chunk, first);
    }
    bool commit(std::string* error) override { return writer_.commit(error); }

  private:
    chainlab::TraceH5Writer writer_;
};

std::unique_ptr<chainlab::cli::TraceFileWriter> traceWriter(
    const std::string& path, std::size_t n, const chainlab::H5Attributes& attributes) {
    return std::make_unique<Hdf5TraceFile>(path, n, attributes);
}

const chainlab::cli::Hdf5Writers kWriters{&traceWriter, &chainlab::writeSweepH5};

}  // namespace

extern "C" __attribute__((visibility("default"))) const chainlab::cli::Hdf5Writers*
chainlab_hdf5_writers() {
    return &kWriters;
}
