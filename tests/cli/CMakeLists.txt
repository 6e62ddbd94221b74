add_executable(cli_tests cli_test.cpp section_cli_test.cpp analysis_cli_test.cpp
                         longchain_cli_test.cpp conventions_cli_test.cpp options_cli_test.cpp)
target_link_libraries(cli_tests PRIVATE chainlab::core chainlab::hdf5 GTest::gtest_main nlohmann_json::nlohmann_json)
chainlab_unity_build(cli_tests)
target_compile_options(cli_tests PRIVATE ${CHAINLAB_WARNINGS})
target_compile_definitions(cli_tests PRIVATE CHAINLAB_CLI="$<TARGET_FILE:chainlab-cli>"
  CHAINLAB_PRESET_SOURCE_DIR="${PROJECT_SOURCE_DIR}/resources/presets")
chainlab_needs_program(cli_tests chainlab-cli)
if(CHAINLAB_PYTHON)  # the copied Python scripts are run with the built module
  target_compile_definitions(cli_tests PRIVATE
    CHAINLAB_PYTHON_MODULE_DIR="$<TARGET_FILE_DIR:chainlab_python>")
endif()
gtest_discover_tests(cli_tests PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)
add_test(NAME cli.links_no_optional_libraries
         COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:chainlab-cli>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli_libraries.cmake)
set_tests_properties(cli.links_no_optional_libraries PROPERTIES LABELS cli)

# The PNG figures of section, bifurcation and spectrum, read back with QImage (the test links
# Qt; the CLI under test does not).
if(TARGET chainlab_figures)
  add_executable(cli_figure_tests figure_cli_test.cpp)
  target_link_libraries(cli_figure_tests PRIVATE chainlab::core GTest::gtest_main Qt6::Gui Qt6::Svg)
  target_compile_options(cli_figure_tests PRIVATE ${CHAINLAB_WARNINGS})
  target_compile_definitions(cli_figure_tests PRIVATE CHAINLAB_CLI="$<TARGET_FILE:chainlab-cli>")
  chainlab_needs_program(cli_figure_tests chainlab-cli)
  gtest_discover_tests(cli_figure_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS cli ENVIRONMENT QT_QPA_PLATFORM=offscreen)
endif()
