// io.cpp also holds the run-summary writer (runSummaryToJson), which names regimes and run
// statuses through correlation.cpp and simulate.cpp. The parser never calls it, and building
// simulate.cpp (odeint) would cost the fuzz build minutes: these two stand in for the real ones
// in the fuzzer only, and stop it loudly if the parser ever does reach them (then add the real
// source to fuzz/CMakeLists.txt).
#include <cstdio>
#include <cstdlib>

#include "chainlab/correlation.hpp"
#include "chainlab/simulate.hpp"

namespace chainlab {
namespace {

[[noreturn]] void notInTheParser(const char* name) {
    std::fprintf(stderr, "scenario fuzzer: the parser reached %s, which is not linked in\n", name);
    std::abort();
}

}  // namespace

const char* regimeName(Regime) {
    notInTheParser("regimeName");
}
const char* runStatusName(RunStatus) {
    notInTheParser("runStatusName");
}

}  // namespace chainlab
