# libFuzzer target for the scenario parser. Needs clang (Debian: clang, libclang-rt-14-dev):
#   cmake -S . -B build/fuzz -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
#         -DCHAINLAB_FUZZ=ON -DCHAINLAB_BUILD_GUI=OFF -DCHAINLAB_BUILD_TESTS=OFF \
#         -DCHAINLAB_BUILD_BENCHMARKS=OFF
#   ninja -C build/fuzz fuzz-scenario     # 60 s run; or: ctest --test-dir build/fuzz/fuzz
# The whole core is instrumented (coverage + ASan + UBSan); inputs that crash land in
# build/fuzz/fuzz/artifacts/ and belong in tests/hardening/crashes/ once fixed.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CHAINLAB_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

set(fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer)
target_compile_options(chainlab_core PRIVATE -fsanitize=fuzzer-no-link ${fuzz_sanitizers})
target_link_options(chainlab_core INTERFACE -fsanitize=address,undefined)

add_executable(scenario_fuzzer scenario_fuzzer.cpp)
target_link_libraries(scenario_fuzzer PRIVATE chainlab::core)
target_compile_options(scenario_fuzzer PRIVATE ${CHAINLAB_WARNINGS} -fsanitize=fuzzer
                                               ${fuzz_sanitizers})
target_link_options(scenario_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)

set(CHAINLAB_FUZZ_SECONDS 60 CACHE STRING "Length of the fuzz-scenario run")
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

# The same run as a test of this (fuzz) build only: ctest --test-dir build/fuzz/fuzz
enable_testing()
add_test(NAME fuzz_scenario
         COMMAND sh -c [[mkdir -p "$0" "$1" && shift && exec "$@"]] ${work} ${artifacts}
                 ${fuzz_command})
set_tests_properties(fuzz_scenario PROPERTIES LABELS fuzz TIMEOUT 900)
