#include "plugin_loader.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <vector>

namespace chainlab::cli {

namespace fs = std::filesystem;

void* loadPluginEntry(const char* what, const char* overrideVariable, const char* fileName,
                      const char* installedRelative, const char* symbol, std::string& error) {
    std::vector<fs::path> candidates;
    if (const char* forced = std::getenv(overrideVariable)) candidates.emplace_back(forced);
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        candidates.push_back(exe.parent_path() / fileName);
        candidates.push_back(exe.parent_path() / installedRelative);
    }
    error = std::string("the ") + what + " " + fileName + " was not found";
    for (const fs::path& path : candidates) {
        if (!fs::exists(path, ec)) continue;
        void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (handle == nullptr) {
            error = "cannot load " + path.string() + ": " + dlerror();
            continue;
        }
        if (void* entry = dlsym(handle, symbol)) return entry;
        error = path.string() + " is not a ChainLab " + what + " (no " + symbol + ")";
        dlclose(handle);
    }
    return nullptr;
}

}  // namespace chainlab::cli
