# Attractors, basins of attraction and multistability maps: the batch's stroboscopic probe, the
# single Duffing oscillator's two attractors against harmonic balance, the linear chain's one,
# the n = 3 basic set's two steady states, the classes of runs that do not settle or diverge.
add_executable(basin_tests
  probe_test.cpp
  basin_test.cpp
  multistability_test.cpp
  attractor_orbit_test.cpp
)
target_link_libraries(basin_tests PRIVATE chainlab::core GTest::gtest_main
                                          nlohmann_json::nlohmann_json)
chainlab_unity_build(basin_tests)
target_include_directories(basin_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_options(basin_tests PRIVATE ${CHAINLAB_WARNINGS})
gtest_discover_tests(basin_tests PROPERTIES LABELS basins DISCOVERY_TIMEOUT 60)

# The commands end to end, as a process.
add_executable(basin_cli_tests basin_cli_test.cpp)
target_link_libraries(basin_cli_tests PRIVATE chainlab::core GTest::gtest_main
                                              nlohmann_json::nlohmann_json)
target_include_directories(basin_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_options(basin_cli_tests PRIVATE ${CHAINLAB_WARNINGS})
target_compile_definitions(basin_cli_tests PRIVATE CHAINLAB_CLI="$<TARGET_FILE:chainlab-cli>")
if(TARGET chainlab_figures)
  target_compile_definitions(basin_cli_tests PRIVATE CHAINLAB_TEST_FIGURES=1)
endif()
chainlab_needs_program(basin_cli_tests chainlab-cli)
gtest_discover_tests(basin_cli_tests PROPERTIES LABELS "basins;cli" DISCOVERY_TIMEOUT 60
                     ENVIRONMENT QT_QPA_PLATFORM=offscreen)

# The Basins dock, offscreen (as tests/ui's GUI tests).
if(TARGET chainlab_basinsui AND CHAINLAB_BUILD_GUI)
  set(CMAKE_AUTOMOC ON)
  add_executable(basin_dock_test basin_dock_test.cpp)
  target_link_libraries(basin_dock_test PRIVATE chainlab::ui Qt6::Test)
  target_include_directories(basin_dock_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_options(basin_dock_test PRIVATE ${CHAINLAB_WARNINGS})
  chainlab_use_qt_pch(basin_dock_test)
  add_test(NAME ui.basin_dock_test COMMAND basin_dock_test)
  set_tests_properties(ui.basin_dock_test PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT_LOGGING_RULES=qt.qpa.*=false"
    TIMEOUT 180 LABELS "gui;basins")
endif()
