# Periodic orbits of the full equations: shooting, Floquet multipliers and their continuation,
# against closed forms (the linear chain, harmonic balance) and long runs.
add_executable(orbit_tests
  shooting_test.cpp
  period_doubling_test.cpp
  orbit_continuation_test.cpp
)
target_link_libraries(orbit_tests PRIVATE chainlab::core GTest::gtest_main
                                          nlohmann_json::nlohmann_json)
chainlab_unity_build(orbit_tests)
target_include_directories(orbit_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_options(orbit_tests PRIVATE ${CHAINLAB_WARNINGS})
gtest_discover_tests(orbit_tests PROPERTIES LABELS orbits DISCOVERY_TIMEOUT 60)

add_executable(orbit_cli_tests floquet_cli_test.cpp)
target_link_libraries(orbit_cli_tests PRIVATE chainlab::core GTest::gtest_main
                                              nlohmann_json::nlohmann_json)
target_include_directories(orbit_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_options(orbit_cli_tests PRIVATE ${CHAINLAB_WARNINGS})
target_compile_definitions(orbit_cli_tests PRIVATE CHAINLAB_CLI="$<TARGET_FILE:chainlab-cli>")
chainlab_needs_program(orbit_cli_tests chainlab-cli)
gtest_discover_tests(orbit_cli_tests PROPERTIES LABELS "orbits;cli" DISCOVERY_TIMEOUT 60)
