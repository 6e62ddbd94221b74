// Presets: scenario files in resources/presets (source tree), share/chainlab/presets (installed),
// or the directory named by CHAINLAB_PRESET_DIR. Each reproduces a figure of the paper or is a
// teaching demo, with a title and a note.
#pragma once

#include <string>
#include <vector>

#include "chainlab/model/model.hpp"
#include "chainlab/model/parsed.hpp"

namespace chainlab {

struct PresetInfo {
    std::string name;  // file name without .json, e.g. "fig6b"
    std::string path;
    std::string title;
    std::string note;
};

// Directories searched, in order: $CHAINLAB_PRESET_DIR, next to the executable
// (../share/chainlab/presets), the install prefix, the source tree.
std::vector<std::string> presetDirectories();
std::vector<PresetInfo> listPresets();
std::optional<std::string> findPreset(const std::string& name);
Parsed<Scenario> loadPreset(const std::string& name);

}  // namespace chainlab
