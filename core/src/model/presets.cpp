#include "chainlab/model/presets.hpp"
#include "chainlab/files/scenario_json.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace chainlab {

namespace fs = std::filesystem;

std::vector<std::string> presetDirectories() {
    std::vector<std::string> dirs;
    if (const char* env = std::getenv("CHAINLAB_PRESET_DIR"); env != nullptr && *env != '\0') {
        dirs.emplace_back(env);
    }
    // Relative to the running executable, so a relocated install still finds its presets.
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) dirs.push_back((exe.parent_path().parent_path() / "share/chainlab/presets").string());
#ifdef CHAINLAB_INSTALL_PRESET_DIR
    dirs.emplace_back(CHAINLAB_INSTALL_PRESET_DIR);
#endif
#ifdef CHAINLAB_SOURCE_PRESET_DIR
    dirs.emplace_back(CHAINLAB_SOURCE_PRESET_DIR);
#endif
    return dirs;
}

std::vector<PresetInfo> listPresets() {
    std::vector<PresetInfo> presets;
    for (const std::string& dir : presetDirectories()) {
        std::error_code ec;
        if (!fs::is_directory(dir, ec)) continue;
        for (const auto& entry : fs::directory_iterator(dir, ec)) {
            if (entry.path().extension() != ".json") continue;
            const std::string name = entry.path().stem().string();
            const bool seen = std::any_of(presets.begin(), presets.end(),
                                          [&](const PresetInfo& p) { return p.name == name; });
            if (seen) continue;  // an earlier directory overrides a later one
            PresetInfo info;
            info.name = name;
            info.path = entry.path().string();
            const Parsed<Scenario> parsed = loadScenarioFile(info.path);
            if (parsed.ok()) {
                info.title = parsed.value->title;
                info.note = parsed.value->note;
            } else {
                info.title = "(unreadable preset)";
            }
            presets.push_back(std::move(info));
        }
        if (!presets.empty()) break;  // the first directory that has presets wins
    }
    std::sort(presets.begin(), presets.end(),
              [](const PresetInfo& a, const PresetInfo& b) { return a.name < b.name; });
    return presets;
}

std::optional<std::string> findPreset(const std::string& name) {
    if (name.empty() || name.find('/') != std::string::npos) return std::nullopt;
    for (const std::string& dir : presetDirectories()) {
        const fs::path path = fs::path(dir) / (name + ".json");
        std::error_code ec;
        if (fs::is_regular_file(path, ec)) return path.string();
    }
    return std::nullopt;
}

Parsed<Scenario> loadPreset(const std::string& name) {
    const std::optional<std::string> path = findPreset(name);
    if (!path) {
        Parsed<Scenario> result;
        std::string known;
        for (const PresetInfo& p : listPresets()) known += (known.empty() ? "" : ", ") + p.name;
        result.problems.push_back(
            {"preset", "no preset named \"" + name + "\" (known: " + known + ")"});
        return result;
    }
    return loadScenarioFile(*path);
}

}  // namespace chainlab
