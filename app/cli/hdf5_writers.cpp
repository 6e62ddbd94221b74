#include "hdf5_writers.hpp"

#include <mutex>

#include "plugin_loader.hpp"

namespace chainlab::cli {

const Hdf5Writers* hdf5Writers(std::string* error) {
#ifdef CHAINLAB_HDF5_PLUGIN_NAME
    static std::once_flag once;
    static const Hdf5Writers* writers = nullptr;
    static std::string reason;
    std::call_once(once, [] {
        using Entry = const Hdf5Writers* (*)();
        const auto entry = reinterpret_cast<Entry>(
            loadPluginEntry("HDF5 plugin", "CHAINLAB_HDF5_PLUGIN", CHAINLAB_HDF5_PLUGIN_NAME,
                            CHAINLAB_HDF5_PLUGIN_INSTALLED, kHdf5WritersSymbol, reason));
        if (entry != nullptr) writers = entry();
    });
    if (writers == nullptr && error != nullptr) *error = reason;
    return writers;
#else
    if (error != nullptr) *error = kNoHdf5Message;
    return nullptr;
#endif
}

}  // namespace chainlab::cli
