#include "chainlab/files/hdf5_output.hpp"
#include "chainlab/files/sweep_files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include <nlohmann/json.hpp>

#ifdef CHAINLAB_HAVE_HDF5
#include <hdf5.h>
#endif

namespace chainlab {

#ifdef CHAINLAB_HAVE_HDF5

namespace {

constexpr unsigned kDeflateLevel = 4;
constexpr std::size_t kChunkDoubles = 131072;  // 1 MiB

// A temporary file beside the target, created empty (mkstemp) so the name is ours.
bool makeTemporary(const std::string& path, std::string& temporary, std::string* error) {
    std::string pattern = path + ".tmp-XXXXXX";
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    const int fd = ::mkstemp(name.data());
    if (fd < 0) {
        if (error) *error = "cannot write " + path + ": " + std::strerror(errno);
        return false;
    }
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, 0666 & ~mask);
    ::close(fd);
    temporary = name.data();
    return true;
}

// After H5Fclose: the data on disk, then the file under its name.
bool publish(const std::string& temporary, const std::string& path, std::string* error) {
    const int fd = ::open(temporary.c_str(), O_RDONLY);
    bool ok = fd >= 0 && ::fsync(fd) == 0;
    if (fd >= 0) ::close(fd);
    if (ok) ok = std::rename(temporary.c_str(), path.c_str()) == 0;
    if (!ok) {
        if (error) *error = "cannot write " + path + ": " + std::strerror(errno);
        ::unlink(temporary.c_str());
    }
    return ok;
}

// HDF5's own error stack goes to stderr unless silenced; the callers report by field instead.
void silenceHdf5() {
    static const bool once = [] { return H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr) >= 0; }();
    (void)once;
}

bool writeStringAttribute(hid_t object, const std::string& name, const std::string& value) {
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, H5T_VARIABLE);
    H5Tset_cset(type, H5T_CSET_UTF8);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attribute = H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
    const char* text = value.c_str();
    const bool ok = attribute >= 0 && H5Awrite(attribute, type, &text) >= 0;
    if (attribute >= 0) H5Aclose(attribute);
    H5Sclose(space);
    H5Tclose(type);
    return ok;
}

bool writeAttributes(hid_t file, const H5Attributes& attributes) {
    for (const auto& [name, value] : attributes) {
        if (!writeStringAttribute(file, name, value)) return false;
    }
    return true;
}

// A dataset of `rank` dimensions, the first growing, chunked and compressed.
hid_t createGrowing(hid_t file, const char* name, hid_t type, int rank, std::size_t columns,
                    std::size_t chunkRows, std::size_t chunkColumns) {
    hsize_t dims[2] = {0, columns};
    hsize_t maxDims[2] = {H5S_UNLIMITED, columns};
    hsize_t chunk[2] = {chunkRows, chunkColumns};
    const hid_t space = H5Screate_simple(rank, dims, maxDims);
    const hid_t properties = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(properties, rank, chunk);
    H5Pset_shuffle(properties);
    H5Pset_deflate(properties, kDeflateLevel);
    const hid_t dataset = H5Dcreate2(file, name, type, space, H5P_DEFAULT, properties, H5P_DEFAULT);
    H5Pclose(properties);
    H5Sclose(space);
    return dataset;
}

// Appends rows × columns values (row-major) to a growing dataset of `rank` 1 or 2.
bool appendRows(hid_t dataset, int rank, hsize_t at, hsize_t rows, hsize_t columns, hid_t type,
                const void* data) {
    if (rows == 0) return true;
    hsize_t extent[2] = {at + rows, columns};
    if (H5Dset_extent(dataset, extent) < 0) return false;
    const hid_t fileSpace = H5Dget_space(dataset);
    hsize_t start[2] = {at, 0};
    hsize_t count[2] = {rows, columns};
    H5Sselect_hyperslab(fileSpace, H5S_SELECT_SET, start, nullptr, count, nullptr);
    const hid_t memorySpace = H5Screate_simple(rank, count, nullptr);
    const bool ok = H5Dwrite(dataset, type, memorySpace, fileSpace, H5P_DEFAULT, data) >= 0;
    H5Sclose(memorySpace);
    H5Sclose(fileSpace);
    return ok;
}

// A whole dataset at once: `rows` (× `columns` when rank 2), compressed when large enough.
bool writeWhole(hid_t file, const char* name, hid_t type, int rank, std::size_t rows,
                std::size_t columns, const void* data) {
    hsize_t dims[2] = {rows, columns};
    const hid_t space = H5Screate_simple(rank, dims, nullptr);
    const hid_t properties = H5Pcreate(H5P_DATASET_CREATE);
    if (rows > 0 && columns > 0) {
        const std::size_t chunkColumns = rank == 2 ? std::min<std::size_t>(columns, 4096) : 1;
        hsize_t chunk[2] = {std::clamp<std::size_t>(kChunkDoubles / chunkColumns, 1, rows),
                            chunkColumns};
        H5Pset_chunk(properties, rank, chunk);
        H5Pset_shuffle(properties);
        H5Pset_deflate(properties, kDeflateLevel);
    }
    const hid_t dataset = H5Dcreate2(file, name, type, space, H5P_DEFAULT, properties, H5P_DEFAULT);
    bool ok = dataset >= 0;
    if (ok && rows > 0 && columns > 0) {
        ok = H5Dwrite(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0;
    }
    if (dataset >= 0) H5Dclose(dataset);
    H5Pclose(properties);
    H5Sclose(space);
    return ok;
}

}  // namespace

bool hdf5Available() {
    return true;
}

struct TraceH5Writer::Impl {
    std::string path, temporary;
    std::size_t n = 0;
    H5Attributes attributes;
    hid_t file = -1, tau = -1, x0 = -1, X = -1, V = -1;
    std::size_t chunkRows = 1, chunkColumns = 1;
    std::size_t written = 0;  // rows in the file
    // Rows wait here until a whole chunk's height is collected: a write of part of a
    // compressed chunk would read and recompress it.
    std::vector<double> pendingTau, pendingX0, pendingX, pendingV;
    bool failed = false;

    bool flush() {
        const std::size_t rows = pendingTau.size();
        if (rows == 0 || failed) return !failed;
        const auto at = static_cast<hsize_t>(written);
        failed = !(appendRows(tau, 1, at, rows, 1, H5T_NATIVE_DOUBLE, pendingTau.data()) &&
                   appendRows(x0, 1, at, rows, 1, H5T_NATIVE_DOUBLE, pendingX0.data()) &&
                   appendRows(X, 2, at, rows, n, H5T_NATIVE_DOUBLE, pendingX.data()) &&
                   appendRows(V, 2, at, rows, n, H5T_NATIVE_DOUBLE, pendingV.data()));
        written += rows;
        pendingTau.clear();
        pendingX0.clear();
        pendingX.clear();
        pendingV.clear();
        return !failed;
    }

    void close() {
        for (hid_t* id : {&tau, &x0, &X, &V}) {
            if (*id >= 0) H5Dclose(*id);
            *id = -1;
        }
        if (file >= 0) H5Fclose(file);
        file = -1;
    }

    void discard() {
        close();
        if (!temporary.empty()) ::unlink(temporary.c_str());
        temporary.clear();
    }
};

std::pair<std::size_t, std::size_t> TraceH5Writer::chunkShape(std::size_t n) {
    const std::size_t columns = std::clamp<std::size_t>(n, 1, 16384);
    const std::size_t rows = std::clamp<std::size_t>(kChunkDoubles / columns, 1, 4096);
    return {rows, columns};
}

TraceH5Writer::TraceH5Writer(std::string path, std::size_t n, H5Attributes attributes)
    : impl_(std::make_unique<Impl>()) {
    impl_->path = std::move(path);
    impl_->n = n;
    impl_->attributes = std::move(attributes);
    std::tie(impl_->chunkRows, impl_->chunkColumns) = chunkShape(n);
}

TraceH5Writer::~TraceH5Writer() {
    impl_->discard();
}

bool TraceH5Writer::open(std::string* error) {
    silenceHdf5();
    Impl& w = *impl_;
    if (!makeTemporary(w.path, w.temporary, error)) return false;
    w.file = H5Fcreate(w.temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (w.file >= 0) {
        w.tau = createGrowing(w.file, "tau", H5T_NATIVE_DOUBLE, 1, 1, w.chunkRows, 1);
        w.x0 = createGrowing(w.file, "X0", H5T_NATIVE_DOUBLE, 1, 1, w.chunkRows, 1);
        w.X = createGrowing(w.file, "X", H5T_NATIVE_DOUBLE, 2, w.n, w.chunkRows, w.chunkColumns);
        w.V = createGrowing(w.file, "V", H5T_NATIVE_DOUBLE, 2, w.n, w.chunkRows, w.chunkColumns);
    }
    if (w.file < 0 || w.tau < 0 || w.x0 < 0 || w.X < 0 || w.V < 0 ||
        !writeAttributes(w.file, w.attributes)) {
        if (error) *error = "cannot write " + w.path + ": HDF5 could not create the datasets";
        w.discard();
        return false;
    }
    return true;
}

void TraceH5Writer::write(const TraceChunk& chunk, std::size_t first) {
    Impl& w = *impl_;
    if (w.file < 0 || w.failed) return;
    for (std::size_t s = first; s < chunk.samples(); ++s) {
        w.pendingTau.push_back(chunk.tau[s]);
        w.pendingX0.push_back(chunk.x0[s]);
        const auto row = static_cast<std::ptrdiff_t>(s * w.n);
        w.pendingX.insert(w.pendingX.end(), chunk.X.begin() + row,
                          chunk.X.begin() + row + static_cast<std::ptrdiff_t>(w.n));
        w.pendingV.insert(w.pendingV.end(), chunk.V.begin() + row,
                          chunk.V.begin() + row + static_cast<std::ptrdiff_t>(w.n));
        if (w.pendingTau.size() == w.chunkRows) w.flush();
    }
}

std::size_t TraceH5Writer::samples() const {
    return impl_->written + impl_->pendingTau.size();
}

bool TraceH5Writer::commit(std::string* error) {
    Impl& w = *impl_;
    if (w.file < 0) {
        if (error) *error = "cannot write " + w.path + ": not open";
        return false;
    }
    const bool ok = w.flush() && H5Fflush(w.file, H5F_SCOPE_GLOBAL) >= 0;
    w.close();
    if (!ok) {
        if (error) *error = "cannot write " + w.path + ": HDF5 write error";
        w.discard();
        return false;
    }
    const bool published = publish(w.temporary, w.path, error);
    w.temporary.clear();
    return published;
}

bool writeSweepH5(const std::string& path, const SweepResult& result,
                  const H5Attributes& attributes, std::string* error) {
    silenceHdf5();
    std::string temporary;
    if (!makeTemporary(path, temporary, error)) return false;
    const hid_t file = H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    bool ok = file >= 0;
    const std::size_t cells = result.cells.size();
    const std::size_t m = result.definition.oscillators.size();
    const SweepDefinition& definition = result.definition;
    std::string axes;
    for (std::size_t a = 0; ok && a < definition.axes.size(); ++a) {
        std::vector<double> values(cells, kNotComputed);
        for (std::size_t c = 0; c < cells; ++c) {
            if (a < result.cells[c].values.size()) values[c] = result.cells[c].values[a];
        }
        const char* name = a == 0 ? "x" : "y";
        ok = writeWhole(file, name, H5T_NATIVE_DOUBLE, 1, cells, 1, values.data());
        const hid_t axis = ok ? H5Dopen2(file, name, H5P_DEFAULT) : -1;
        ok = axis >= 0 && writeStringAttribute(axis, "parameter", definition.axes[a].parameter);
        if (axis >= 0) H5Dclose(axis);
        axes += (a ? "," : "") + definition.axes[a].parameter;
    }
    ok = ok && writeStringAttribute(file, "axes", axes);
    std::vector<double> Omega(cells);
    std::vector<int> status(cells), period(cells);
    for (std::size_t c = 0; c < cells; ++c) {
        const SweepCell& cell = result.cells[c];
        Omega[c] = cell.Omega;
        status[c] = static_cast<int>(cell.status);
        period[c] = cell.response && cell.response->kind == ResponseKind::Periodic
                        ? cell.response->period
                        : 0;
    }
    ok = ok && writeWhole(file, "Omega", H5T_NATIVE_DOUBLE, 1, cells, 1, Omega.data());
    ok = ok && writeWhole(file, "status", H5T_NATIVE_INT, 1, cells, 1, status.data());
    ok = ok && writeWhole(file, "period", H5T_NATIVE_INT, 1, cells, 1, period.data());
    const std::pair<const char*, double CellOscillator::*> quantities[] = {
        {"dtau_max", &CellOscillator::dtauMax},
        {"r_max", &CellOscillator::rMax},
        {"dtau_max_neighbour", &CellOscillator::dtauMaxNeighbour},
        {"r_max_neighbour", &CellOscillator::rMaxNeighbour},
        {"amplitude", &CellOscillator::amplitude},
        {"harmonic_amplitude", &CellOscillator::harmonicAmplitude},
        {"range", &CellOscillator::range}};
    std::vector<double> table(cells * m);
    for (const auto& [name, member] : quantities) {
        for (std::size_t c = 0; c < cells; ++c) {
            const auto& oscillators = result.cells[c].oscillators;
            for (std::size_t k = 0; k < m; ++k) {
                table[c * m + k] = k < oscillators.size() ? oscillators[k].*member : kNotComputed;
            }
        }
        ok = ok && writeWhole(file, name, H5T_NATIVE_DOUBLE, 2, cells, m, table.data());
    }
    std::string labels;
    for (std::size_t i : definition.oscillators) {
        labels += (labels.empty() ? "" : ",") + oscillatorLabel(i);
    }
    ok = ok && writeStringAttribute(file, "definition", sweepDefinitionToJson(definition).dump());
    ok = ok && writeStringAttribute(file, "oscillators", labels);
    ok = ok && writeStringAttribute(file, "status_names", "0 pending, 1 ok, 2 failed, 3 cancelled");
    if (definition.isMap()) {
        ok = ok &&
             writeStringAttribute(file, "grid",
                                  "cell index = ix + nx*iy, nx = " +
                                      std::to_string(definition.axes[0].values.size()) +
                                      ", ny = " + std::to_string(definition.axes[1].values.size()));
    }
    ok = ok && writeAttributes(file, attributes);
    if (file >= 0 && H5Fclose(file) < 0) ok = false;
    if (!ok) {
        if (error) *error = "cannot write " + path + ": HDF5 write error";
        ::unlink(temporary.c_str());
        return false;
    }
    return publish(temporary, path, error);
}

#else  // no HDF5 in this build

bool hdf5Available() {
    return false;
}

struct TraceH5Writer::Impl {};

std::pair<std::size_t, std::size_t> TraceH5Writer::chunkShape(std::size_t n) {
    return {1, std::max<std::size_t>(n, 1)};
}

TraceH5Writer::TraceH5Writer(std::string, std::size_t, H5Attributes) {}
TraceH5Writer::~TraceH5Writer() = default;

bool TraceH5Writer::open(std::string* error) {
    if (error) *error = kNoHdf5Message;
    return false;
}

void TraceH5Writer::write(const TraceChunk&, std::size_t) {}

std::size_t TraceH5Writer::samples() const {
    return 0;
}

bool TraceH5Writer::commit(std::string* error) {
    if (error) *error = kNoHdf5Message;
    return false;
}

bool writeSweepH5(const std::string&, const SweepResult&, const H5Attributes&, std::string* error) {
    if (error) *error = kNoHdf5Message;
    return false;
}

#endif

}  // namespace chainlab
