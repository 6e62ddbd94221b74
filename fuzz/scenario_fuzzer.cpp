// libFuzzer target for the scenario parser (core io: scenarioFromText, applyOverride,
// scenarioFromJson/scenarioToJson). Build with clang: cmake -DCHAINLAB_FUZZ=ON (see
// fuzz/CMakeLists.txt); every crash input found goes to tests/hardening/crashes/, which the
// corpus replay test re-checks in every build.
#include <cstdio>
#include <cstdlib>

#include "scenario_input_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string problem = chainlab::fuzzing::checkScenarioInput(data, size);
    if (!problem.empty()) {
        std::fprintf(stderr, "scenario fuzzer: %s\n", problem.c_str());
        std::abort();  // libFuzzer saves the input as crash-<sha1>
    }
    return 0;
}
