set(CHAINLAB_CORE_TESTS
  model_test.cpp
  modes_test.cpp
  dynamics_test.cpp
  averaging_test.cpp
  linear_limit_test.cpp
  correlation_test.cpp
  simulator_test.cpp
  io_test.cpp
  lanes_test.cpp
  window_analysis_test.cpp
  fast_math_test.cpp
  batch_test.cpp
  chunk_pool_test.cpp
  transmission_test.cpp
  spacetime_test.cpp
  scenario_overrides_test.cpp
  blocked_stages_test.cpp
)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fast_paths_test.cpp)
  list(APPEND CHAINLAB_CORE_TESTS fast_paths_test.cpp)
endif()
add_executable(core_tests ${CHAINLAB_CORE_TESTS})
target_link_libraries(core_tests PRIVATE chainlab::core GTest::gtest_main nlohmann_json::nlohmann_json)
chainlab_unity_build(core_tests)
# The tests of the engine and steppers include core/src's private headers.
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/core/src)
target_compile_options(core_tests PRIVATE ${CHAINLAB_WARNINGS})
target_compile_definitions(core_tests PRIVATE
  CHAINLAB_PRESET_SOURCE_DIR="${PROJECT_SOURCE_DIR}/resources/presets")
gtest_discover_tests(core_tests PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)
if(CHAINLAB_HDF5)
  target_sources(core_tests PRIVATE hdf5_output_test.cpp)
  target_link_libraries(core_tests PRIVATE chainlab::hdf5 PkgConfig::CHAINLAB_HDF5_LIB)
endif()
# Its own executable: it replaces operator new to count the bytes live (long_chain_test.cpp).
add_executable(long_chain_tests long_chain_test.cpp)
target_link_libraries(long_chain_tests PRIVATE chainlab::core GTest::gtest_main)
target_compile_options(long_chain_tests PRIVATE ${CHAINLAB_WARNINGS})
gtest_discover_tests(long_chain_tests PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)
