# The nonlinear-dynamics analyses of the core: initial velocities, stroboscopic sections and
# their response classes, bifurcation diagrams, Lyapunov exponents and amplitude spectra.
add_executable(analysis_tests
  initial_velocity_test.cpp
  section_test.cpp
  bifurcation_test.cpp
  lyapunov_test.cpp
  spectrum_test.cpp
  window_response_test.cpp
)
target_link_libraries(analysis_tests PRIVATE chainlab::core GTest::gtest_main
                                             nlohmann_json::nlohmann_json)
chainlab_unity_build(analysis_tests)
# The tests of the engine and steppers include core/src's private headers.
target_include_directories(analysis_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/core/src)
target_compile_options(analysis_tests PRIVATE ${CHAINLAB_WARNINGS})
gtest_discover_tests(analysis_tests PROPERTIES LABELS analysis DISCOVERY_TIMEOUT 60)
