// The presets of the source tree, read by the core as the CLI under test finds them (the
// test target defines CHAINLAB_PRESET_SOURCE_DIR).
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "chainlab/files/scenario_json.hpp"

namespace chainlab::clitest {

inline Scenario presetScenario(const std::string& name) {
    const auto parsed =
        loadScenarioFile(std::string(CHAINLAB_PRESET_SOURCE_DIR) + "/" + name + ".json");
    EXPECT_TRUE(parsed.ok()) << name;
    return parsed.value.value_or(Scenario{});
}

}  // namespace chainlab::clitest
