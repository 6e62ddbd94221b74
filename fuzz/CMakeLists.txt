# libFuzzer target for the scenario parser. Needs clang (Debian: clang, libclang-rt-14-dev):
#   cmake -S . -B build/fuzz -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
#         -DCHAINLAB_FUZZ=ON -DCHAINLAB_BUILD_GUI=OFF -DCHAINLAB_BUILD_BENCHMARKS=OFF
#   ninja -C build/fuzz scenario_fuzzer
#   ctest --test-dir build/fuzz -L fuzz       # CHAINLAB_FUZZ_SECONDS (30 s) run
#   ninja -C build/fuzz fuzz-scenario         # the same run, output on the terminal
# Inputs that crash land in build/fuzz/fuzz/artifacts/ and belong in tests/hardening/crashes/
# once fixed (the corpus replay test re-checks them in every build).
#
# The fuzzer compiles only the core sources the parser runs (the scenario reader, the files it
# reads through, the model's validation and the predictions it checks), each instrumented,
# instead of linking an instrumented chainlab_core: the odeint-heavy sources are never built, so
# the target builds in well under a minute and can run in CI. chainlab_core itself is left
# uninstrumented.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CHAINLAB_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

set(core_src ${PROJECT_SOURCE_DIR}/core/src)
add_executable(scenario_fuzzer scenario_fuzzer.cpp ${core_src}/files/scenario_json.cpp
                               ${core_src}/files/atomic_file.cpp ${core_src}/model/model.cpp
                               ${core_src}/model/predictions.cpp)
target_include_directories(scenario_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/core/include)
target_link_libraries(scenario_fuzzer PRIVATE Eigen3::Eigen Boost::headers
                                              nlohmann_json::nlohmann_json)
# -O1 with line tables only: the parser is nlohmann-heavy, and -O2 -g under ASan/UBSan costs
# minutes of compile time for no extra coverage. Assertions stay on (nlohmann's JSON_ASSERT
# catches misuse that is silent undefined behaviour in a release build).
set(fuzz_flags -O1 -gline-tables-only -UNDEBUG -fsanitize=fuzzer,address,undefined
               -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_compile_options(scenario_fuzzer PRIVATE ${CHAINLAB_WARNINGS} ${fuzz_flags})
target_link_options(scenario_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)

set(CHAINLAB_FUZZ_SECONDS 30 CACHE STRING "Length of the fuzz_scenario run (seconds)")
set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus)
set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts/)
# New inputs go to the first (scratch) corpus; the seeds in the source tree stay untouched.
set(fuzz_command
    $<TARGET_FILE:scenario_fuzzer> -max_total_time=${CHAINLAB_FUZZ_SECONDS} -max_len=16384
    -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
    -dict=${CMAKE_CURRENT_SOURCE_DIR}/scenario.dict -artifact_prefix=${artifacts}
    ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus ${PROJECT_SOURCE_DIR}/resources/presets
    ${PROJECT_SOURCE_DIR}/tests/hardening/crashes)
add_custom_target(fuzz-scenario
  COMMAND ${CMAKE_COMMAND} -E make_directory ${work} ${artifacts}
  COMMAND ${fuzz_command}
  DEPENDS scenario_fuzzer
  USES_TERMINAL
  VERBATIM)

# The same run as a test, labelled fuzz: `ctest -L fuzz` in this build (the top-level
# enable_testing() needs CHAINLAB_BUILD_TESTS=ON; without it, ctest --test-dir <build>/fuzz).
enable_testing()
# A fixed seed: the same machine explores the same inputs on every run, so a red CI names a
# real regression, not a lucky draw (the fuzz-scenario target above keeps libFuzzer's random seed).
add_test(NAME fuzz_scenario
         COMMAND sh -c [[mkdir -p "$0" "$1" && shift && exec "$@"]] ${work} ${artifacts}
                 ${fuzz_command} -seed=1)
math(EXPR fuzz_timeout "${CHAINLAB_FUZZ_SECONDS} + 120")
set_tests_properties(fuzz_scenario PROPERTIES LABELS fuzz TIMEOUT ${fuzz_timeout})
