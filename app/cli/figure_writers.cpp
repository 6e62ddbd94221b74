#include "figure_writers.hpp"

#include <mutex>

#include "plugin_loader.hpp"

namespace chainlab::cli {

const FigureWriters* figureWriters(std::string* error) {
    static std::once_flag once;
    static const FigureWriters* writers = nullptr;
    static std::string reason;
    std::call_once(once, [] {
        using Entry = const FigureWriters* (*)();
        const auto entry = reinterpret_cast<Entry>(loadPluginEntry(
            "figure plugin", "CHAINLAB_FIGURES_PLUGIN", CHAINLAB_FIGURES_PLUGIN_NAME,
            CHAINLAB_FIGURES_PLUGIN_INSTALLED, kFigureWritersSymbol, reason));
        if (entry != nullptr) writers = entry();
    });
    if (writers == nullptr && error != nullptr) *error = reason;
    return writers;
}

}  // namespace chainlab::cli
