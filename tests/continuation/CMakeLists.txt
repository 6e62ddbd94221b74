# Continuation: the generic pseudo-arclength engine on algebraic problems with known folds,
# Hopf and branch points; the slow flow's steady states and their branches.
add_executable(continuation_tests
  continuation_engine_test.cpp
  steady_states_test.cpp
  steady_state_continuation_test.cpp
)
target_link_libraries(continuation_tests PRIVATE chainlab::core GTest::gtest_main
                                                 nlohmann_json::nlohmann_json)
target_include_directories(continuation_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_options(continuation_tests PRIVATE ${CHAINLAB_WARNINGS})
gtest_discover_tests(continuation_tests PROPERTIES LABELS continuation DISCOVERY_TIMEOUT 60)
