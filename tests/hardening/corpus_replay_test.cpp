// Replays every input of the fuzzer's seed corpus (fuzz/corpus), every preset, and every input
// that once crashed the parser (tests/hardening/crashes) through the fuzz target's property, in
// every build: a crash fixed once stays fixed, without needing clang or libFuzzer.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "chainlab/files/scenario_json.hpp"
#include "scenario_input_check.hpp"

namespace chainlab::hardening {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> inputs() {
    std::vector<fs::path> files;
    for (const char* dir : {CHAINLAB_FUZZ_CORPUS_DIR, CHAINLAB_CRASHES_DIR, CHAINLAB_PRESETS_DIR}) {
        for (const auto& entry : fs::directory_iterator(dir)) {
            if (entry.is_regular_file() && entry.path().filename() != "README.md") {
                files.push_back(entry.path());
            }
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

TEST(CorpusReplay, EveryInputMeetsTheParserContract) {
    const std::vector<fs::path> files = inputs();
    ASSERT_GE(files.size(), 20u);  // seeds, crashes and presets were all found
    for (const fs::path& file : files) {
        std::ifstream in(file, std::ios::binary);
        std::ostringstream bytes;
        bytes << in.rdbuf();
        const std::string data = bytes.str();
        const std::string problem = fuzzing::checkScenarioInput(
            reinterpret_cast<const std::uint8_t*>(data.data()), data.size());
        EXPECT_TRUE(problem.empty()) << file << ": " << problem;
    }
}

// The presets are the one part of the corpus that must also be accepted.
TEST(CorpusReplay, EveryPresetIsAccepted) {
    for (const auto& entry : fs::directory_iterator(CHAINLAB_PRESETS_DIR)) {
        const Parsed<Scenario> parsed = loadScenarioFile(entry.path().string());
        EXPECT_TRUE(parsed.ok()) << entry.path() << ": "
                                 << (parsed.problems.empty() ? "" : toString(parsed.problems[0]));
    }
}

}  // namespace
}  // namespace chainlab::hardening
