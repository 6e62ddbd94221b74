// HDF5 output (hdf5_output.hpp) read back with the HDF5 C API: a trace's datasets equal the
// chunks written, bit for bit, with the compression and attributes promised; a sweep's cells;
// nothing at the target path before commit, nothing left after a discarded file.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "chainlab/files/hdf5_output.hpp"
#include "chainlab/files/scenario_json.hpp"
#include "chainlab/files/sweep_files.hpp"
#include "chainlab/integrate/simulate.hpp"

namespace chainlab {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("chainlab_h5_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir / name;
}

std::vector<hsize_t> dimsOf(hid_t file, const char* name) {
    const hid_t d = H5Dopen2(file, name, H5P_DEFAULT);
    const hid_t space = H5Dget_space(d);
    std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
    H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    H5Sclose(space);
    H5Dclose(d);
    return dims;
}

template <class T>
std::vector<T> readAll(hid_t file, const char* name, hid_t type) {
    std::size_t count = 1;
    for (hsize_t d : dimsOf(file, name)) count *= d;
    std::vector<T> out(count);
    const hid_t d = H5Dopen2(file, name, H5P_DEFAULT);
    EXPECT_GE(H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), 0) << name;
    H5Dclose(d);
    return out;
}

std::string readStringAttribute(hid_t file, const char* name) {
    const hid_t a = H5Aopen(file, name, H5P_DEFAULT);
    const hid_t type = H5Aget_type(a);
    char* text = nullptr;
    H5Aread(a, type, &text);
    std::string out = text ? text : "";
    const hid_t space = H5Aget_space(a);
    H5Dvlen_reclaim(type, space, H5P_DEFAULT, &text);
    H5Sclose(space);
    H5Tclose(type);
    H5Aclose(a);
    return out;
}

bool deflated(hid_t file, const char* name) {
    const hid_t d = H5Dopen2(file, name, H5P_DEFAULT);
    const hid_t p = H5Dget_create_plist(d);
    bool found = false;
    for (int k = 0; k < H5Pget_nfilters(p); ++k) {
        unsigned flags = 0;
        std::size_t elements = 0;
        unsigned values[4];
        char filterName[64];
        unsigned config = 0;
        if (H5Pget_filter2(p, static_cast<unsigned>(k), &flags, &elements, values,
                           sizeof filterName, filterName, &config) == H5Z_FILTER_DEFLATE) {
            found = true;
        }
    }
    const bool chunked = H5Pget_layout(p) == H5D_CHUNKED;
    H5Pclose(p);
    H5Dclose(d);
    return found && chunked;
}

TEST(Hdf5Output, TraceReadsBackAsWritten) {
    if (!hdf5Available()) GTEST_SKIP() << kNoHdf5Message;
    Scenario s = basicScenario(5);
    s.run.tauEnd = 30;
    s.run.samplesPerPeriod = 50;
    const fs::path path = scratch("trace.h5");
    std::vector<double> tau, x0, X, V;
    {
        TraceH5Writer writer(path.string(), 5,
                             {{"scenario", scenarioToJson(s).dump()}, {"chainlab_version", "t"}});
        std::string error;
        ASSERT_TRUE(writer.open(&error)) << error;
        // Small chunks, so the file's rows cross several of the writer's chunk boundaries.
        Simulator simulator(s, 37);
        simulator.advanceTo(s.run.tauEnd, [&](TraceChunkPtr c) {
            writer.write(*c);
            tau.insert(tau.end(), c->tau.begin(), c->tau.end());
            x0.insert(x0.end(), c->x0.begin(), c->x0.end());
            X.insert(X.end(), c->X.begin(), c->X.end());
            V.insert(V.end(), c->V.begin(), c->V.end());
        });
        EXPECT_FALSE(fs::exists(path));  // not before commit
        ASSERT_TRUE(writer.commit(&error)) << error;
    }
    ASSERT_TRUE(fs::exists(path));
    for (const auto& entry : fs::directory_iterator(path.parent_path())) {
        EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos);
    }
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    EXPECT_EQ(dimsOf(file, "tau"), (std::vector<hsize_t>{tau.size()}));
    EXPECT_EQ(dimsOf(file, "X"), (std::vector<hsize_t>{tau.size(), 5}));
    EXPECT_EQ(dimsOf(file, "V"), (std::vector<hsize_t>{tau.size(), 5}));
    EXPECT_EQ(readAll<double>(file, "tau", H5T_NATIVE_DOUBLE), tau);
    EXPECT_EQ(readAll<double>(file, "X0", H5T_NATIVE_DOUBLE), x0);
    EXPECT_EQ(readAll<double>(file, "X", H5T_NATIVE_DOUBLE), X);
    EXPECT_EQ(readAll<double>(file, "V", H5T_NATIVE_DOUBLE), V);
    EXPECT_TRUE(deflated(file, "X"));
    EXPECT_TRUE(deflated(file, "tau"));
    EXPECT_EQ(readStringAttribute(file, "chainlab_version"), "t");
    const Parsed<Scenario> back =
        scenarioFromJson(nlohmann::json::parse(readStringAttribute(file, "scenario")));
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back.value->size(), 5u);
    H5Fclose(file);
    fs::remove_all(path.parent_path());
}

TEST(Hdf5Output, UncommittedTraceLeavesNothing) {
    if (!hdf5Available()) GTEST_SKIP() << kNoHdf5Message;
    const fs::path path = scratch("dropped.h5");
    {
        TraceH5Writer writer(path.string(), 3, {});
        ASSERT_TRUE(writer.open());
    }
    EXPECT_TRUE(fs::is_empty(path.parent_path()));
    std::string error;
    TraceH5Writer nowhere((path.parent_path() / "missing" / "x.h5").string(), 3, {});
    EXPECT_FALSE(nowhere.open(&error));
    EXPECT_NE(error.find("missing"), std::string::npos) << error;
    fs::remove_all(path.parent_path());
}

TEST(Hdf5Output, LongChainChunksStayNearOneMebibyte) {
    const auto [rows, columns] = TraceH5Writer::chunkShape(100000);
    EXPECT_LE(rows * columns * sizeof(double), 1u << 20);
    EXPECT_GE(rows * columns * sizeof(double), 1u << 19);
    EXPECT_EQ(TraceH5Writer::chunkShape(3).second, 3u);
}

TEST(Hdf5Output, SweepCellsAsDatasets) {
    if (!hdf5Available()) GTEST_SKIP() << kNoHdf5Message;
    SweepResult r;
    r.definition.base = basicScenario(3);
    r.definition.axes = {{"a0", {0.1, 0.2}}, {"Omega", {1.0, 1.5, 2.0}}};
    r.definition.oscillators = {1, kLastOscillator};
    for (std::size_t c = 0; c < 6; ++c) {
        SweepCell cell;
        cell.values = {0.1 * double(1 + c % 2), 1.0 + 0.5 * double(c / 2)};
        cell.Omega = cell.values[1];
        cell.status = c == 4 ? CellStatus::Failed : CellStatus::Ok;
        for (std::size_t k = 0; k < 2; ++k) {
            CellOscillator o;
            o.i = k == 0 ? 1 : 3;
            if (cell.status == CellStatus::Ok) o.amplitude = double(10 * c + k);
            cell.oscillators.push_back(o);
        }
        r.cells.push_back(cell);
    }
    const fs::path path = scratch("map.h5");
    std::string error;
    ASSERT_TRUE(writeSweepH5(path.string(), r, {{"chainlab_version", "t"}}, &error)) << error;
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    EXPECT_EQ(dimsOf(file, "amplitude"), (std::vector<hsize_t>{6, 2}));
    const auto amplitude = readAll<double>(file, "amplitude", H5T_NATIVE_DOUBLE);
    EXPECT_EQ(amplitude[5 * 2 + 1], 51.0);
    EXPECT_TRUE(std::isnan(amplitude[4 * 2]));
    EXPECT_EQ(readAll<int>(file, "status", H5T_NATIVE_INT)[4], 2);
    EXPECT_EQ(readAll<double>(file, "Omega", H5T_NATIVE_DOUBLE)[5], 2.0);
    EXPECT_EQ(readAll<double>(file, "x", H5T_NATIVE_DOUBLE)[1], 0.2);
    EXPECT_EQ(readAll<double>(file, "y", H5T_NATIVE_DOUBLE)[5], 2.0);
    EXPECT_EQ(readStringAttribute(file, "axes"), "a0,Omega");
    EXPECT_EQ(readStringAttribute(file, "oscillators"), "1,last");
    EXPECT_TRUE(
        sweepDefinitionFromJson(nlohmann::json::parse(readStringAttribute(file, "definition")))
            .ok());
    H5Fclose(file);
    fs::remove_all(path.parent_path());
}

}  // namespace
}  // namespace chainlab
