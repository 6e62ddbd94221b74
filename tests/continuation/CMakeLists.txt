# Continuation: the generic pseudo-arclength engine on algebraic problems with known folds,
# Hopf and branch points; the slow flow's steady states and their branches.
add_executable(continuation_tests
  continuation_engine_test.cpp
  steady_states_test.cpp
  steady_state_continuation_test.cpp
)
target_link_libraries(continuation_tests PRIVATE chainlab::core GTest::gtest_main
                                                 nlohmann_json::nlohmann_json)
chainlab_unity_build(continuation_tests)
target_include_directories(continuation_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_options(continuation_tests PRIVATE ${CHAINLAB_WARNINGS})
gtest_discover_tests(continuation_tests PROPERTIES LABELS continuation DISCOVERY_TIMEOUT 60)

# steady and continue end to end (the CLI as a process).
add_executable(continuation_cli_tests continuation_cli_test.cpp)
target_link_libraries(continuation_cli_tests PRIVATE chainlab::core GTest::gtest_main
                                                     nlohmann_json::nlohmann_json)
target_include_directories(continuation_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests
                                                          ${PROJECT_SOURCE_DIR}/tests/cli)
target_compile_options(continuation_cli_tests PRIVATE ${CHAINLAB_WARNINGS})
target_compile_definitions(continuation_cli_tests PRIVATE CHAINLAB_CLI="$<TARGET_FILE:chainlab-cli>")
chainlab_needs_program(continuation_cli_tests chainlab-cli)
gtest_discover_tests(continuation_cli_tests PROPERTIES LABELS "continuation;cli"
                     DISCOVERY_TIMEOUT 60)
