# Tests of the chain view (issue #7). Golden references live in tests/golden (README there).
set(chainview_golden_dir ${CMAKE_CURRENT_SOURCE_DIR}/../golden)

add_executable(chainview_scene_test test_chainscene.cpp)
target_link_libraries(chainview_scene_test PRIVATE chainlab_chainview GTest::gtest_main)
target_compile_options(chainview_scene_test PRIVATE ${CHAINLAB_WARNINGS})
gtest_discover_tests(chainview_scene_test TEST_PREFIX "chainview_scene." DISCOVERY_TIMEOUT 30)

# Widget tests create a QApplication before any test, so they are registered as one ctest
# entry each (discovery would need a display at build time).
function(chainview_widget_test name)
  add_executable(${name} ${ARGN} test_main.cpp)
  target_link_libraries(${name} PRIVATE chainlab_chainview GTest::gtest Qt6::Test)
  target_compile_options(${name} PRIVATE ${CHAINLAB_WARNINGS})
  target_compile_definitions(${name} PRIVATE CHAINLAB_GOLDEN_DIR="${chainview_golden_dir}")
endfunction()

chainview_widget_test(chainview_golden_test test_golden.cpp)
add_test(NAME chainview_golden COMMAND chainview_golden_test
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(chainview_golden PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
add_test(NAME chainview_links_osmesa_not_libgl
         COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:chainview_golden_test>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_links.cmake)

# The hosts agree: the QOpenGLWidget host under Xvfb against the OSMesa references.
chainview_widget_test(chainview_hosts_test test_hosts.cpp)
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME chainview_hosts_agree
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1080x24" $<TARGET_FILE:chainview_hosts_test>
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
else()
  # Without xvfb-run the test runs on whatever display there is, and skips without one.
  add_test(NAME chainview_hosts_agree COMMAND chainview_hosts_test
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()
set_tests_properties(chainview_hosts_agree PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1;GALLIUM_DRIVER=llvmpipe")

# The friction toggle: live switch in the core, signal from the view.
chainview_widget_test(chainview_friction_test test_friction.cpp)
add_test(NAME chainview_friction_toggle COMMAND chainview_friction_test)
set_tests_properties(chainview_friction_toggle PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# Frame time of the OSMesa host at 1280×360 for n = 10 and n = 1000 (run by hand; not a test).
add_executable(chainview_bench bench_chainview.cpp)
target_link_libraries(chainview_bench PRIVATE chainlab_chainview)
target_compile_options(chainview_bench PRIVATE ${CHAINLAB_WARNINGS})

# GUI smoke test: the chainlab executable's --screenshot shows the chain in the chain view.
if(TARGET chainlab AND TARGET chainlab_ui)
  add_executable(chainview_gui_smoke_test test_gui_smoke.cpp test_main.cpp)
  target_link_libraries(chainview_gui_smoke_test PRIVATE chainlab_ui GTest::gtest Qt6::Test)
  target_compile_options(chainview_gui_smoke_test PRIVATE ${CHAINLAB_WARNINGS})
  chainlab_use_qt_pch(chainview_gui_smoke_test)
  target_compile_definitions(chainview_gui_smoke_test PRIVATE
    CHAINLAB_GUI_EXE="$<TARGET_FILE:chainlab>")
  chainlab_needs_program(chainview_gui_smoke_test chainlab)
  add_test(NAME chainview_gui_smoke COMMAND chainview_gui_smoke_test
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(chainview_gui_smoke PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 200)
endif()

# Play-back (live, replay, scrubber, speed) and export (PNG, numbered sequence).
chainview_widget_test(chainview_view_test test_view.cpp)
add_test(NAME chainview_playback_export COMMAND chainview_view_test)
set_tests_properties(chainview_playback_export PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
