# Qt Test GUI tests on the offscreen platform, and the responsiveness benchmark (not a test).
set(CMAKE_AUTOMOC ON)

function(chainlab_gui_test name)
  add_executable(${name} ${name}.cpp ui_test_support.hpp)
  target_link_libraries(${name} PRIVATE chainlab::ui Qt6::Test)
  target_compile_options(${name} PRIVATE ${CHAINLAB_WARNINGS})
  chainlab_use_qt_pch(${name})
  target_compile_definitions(${name} PRIVATE
    CHAINLAB_GUI_EXECUTABLE="$<TARGET_FILE:chainlab>"
    CHAINLAB_SOURCE_PRESETS="${PROJECT_SOURCE_DIR}/resources/presets")
  add_test(NAME ui.${name} COMMAND ${name})
  set_tests_properties(ui.${name} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT_LOGGING_RULES=qt.qpa.*=false"
    TIMEOUT 180 LABELS gui)
endfunction()

chainlab_gui_test(mainwindow_test)
chainlab_gui_test(session_test)
chainlab_gui_test(desktop_test)
chainlab_gui_test(screenshot_test)
chainlab_gui_test(helpbrowser_test)
chainlab_gui_test(lyapunov_panel_test)
chainlab_gui_test(section_spectrum_test)
chainlab_gui_test(spacetime_view_test)
chainlab_gui_test(live_session_test)
chainlab_gui_test(undo_test)
chainlab_gui_test(figure_export_test)
chainlab_gui_test(chainview_header_test)
chainlab_gui_test(chainview_export_test)
chainlab_gui_test(presentation_layout_test)
chainlab_needs_program(screenshot_test chainlab)
# The longest GUI tests start first under a parallel ctest (a fresh build has no timings to
# order by), so that none runs alone at the end.
set_tests_properties(ui.screenshot_test PROPERTIES COST 25)
set_tests_properties(ui.helpbrowser_test PROPERTIES COST 12)
if(TARGET chainlab_bifurcationui)
  chainlab_gui_test(bifurcation_dock_test)
endif()
if(TARGET chainlab_continuationui)
  chainlab_gui_test(continuation_dock_test)
endif()
if(TARGET chainlab_continuationui AND TARGET chainlab_basinsui AND TARGET chainlab_bifurcationui)
  chainlab_gui_test(dock_files_test)
endif()

add_executable(gui_responsiveness_bench gui_responsiveness_bench.cpp)
target_link_libraries(gui_responsiveness_bench PRIVATE chainlab::ui)
target_compile_options(gui_responsiveness_bench PRIVATE ${CHAINLAB_WARNINGS})
chainlab_use_qt_pch(gui_responsiveness_bench)

# The live line plots' pixel-column decimation (no GUI needed).
add_executable(column_decimation_test column_decimation_test.cpp)
target_link_libraries(column_decimation_test PRIVATE chainlab::ui GTest::gtest_main)
target_compile_options(column_decimation_test PRIVATE ${CHAINLAB_WARNINGS})
gtest_discover_tests(column_decimation_test TEST_PREFIX "ui.column_decimation." DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" LABELS gui)

# The live run's data off the GUI: the store's bounded history, the slow-flow curves, the live
# analysis's lanes (no GUI needed).
add_executable(live_data_test tracestore_test.cpp slowflow_curves_test.cpp live_analysis_test.cpp)
target_link_libraries(live_data_test PRIVATE chainlab::ui GTest::gtest_main)
target_compile_options(live_data_test PRIVATE ${CHAINLAB_WARNINGS})
chainlab_use_qt_pch(live_data_test)
gtest_discover_tests(live_data_test TEST_PREFIX "ui." DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" LABELS gui)
