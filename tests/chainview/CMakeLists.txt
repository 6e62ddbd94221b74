# Tests of the chain view. Golden references live in tests/golden (README there).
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

# The windowless hosts of this build; tests that draw run once per host (CHAINLAB_GL_HOST).
# A test whose host cannot run here skips with the reason, and ctest reports it as skipped.
set(chainview_hosts egl)
if(TARGET PkgConfig::OSMesa)
  list(APPEND chainview_hosts osmesa)
  set(chainview_osmesa ON)
else()
  set(chainview_osmesa OFF)
endif()
set(chainview_skipped "\\[  SKIPPED \\]")

# One ctest entry per host: the golden test's cases of that host (named *_EGL, *_OSMesa).
chainview_widget_test(chainview_golden_test test_golden.cpp)
add_test(NAME chainview_golden_egl
         COMMAND chainview_golden_test --gtest_filter=*EGL:ChainViewImageCompare.*:ChainViewAutoHost.*
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# The EGL host's fallback display, Mesa's surfaceless platform (llvmpipe here: no GPU, or
# LIBGL_ALWAYS_SOFTWARE=1 where there is one).
add_test(NAME chainview_golden_egl_surfaceless COMMAND chainview_golden_test --gtest_filter=*EGL
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(chainview_golden_egl_surfaceless PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;CHAINLAB_EGL_DISPLAY=surfaceless;LIBGL_ALWAYS_SOFTWARE=1"
  SKIP_REGULAR_EXPRESSION "${chainview_skipped}")
add_test(NAME chainview_golden_osmesa COMMAND chainview_golden_test --gtest_filter=*OSMesa
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(chainview_golden_egl chainview_golden_osmesa PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen" SKIP_REGULAR_EXPRESSION "${chainview_skipped}")
add_test(NAME chainview_links_egl_not_libgl
         COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:chainview_golden_test>
                 -DOSMESA=${chainview_osmesa} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_links.cmake)

# The hosts agree: EGL against OSMesa offscreen; the QOpenGLWidget host under Xvfb against the
# references.
chainview_widget_test(chainview_hosts_test test_hosts.cpp)
add_test(NAME chainview_hosts_offscreen_agree
         COMMAND chainview_hosts_test --gtest_filter=*OffscreenHosts*
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(chainview_hosts_offscreen_agree PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen" SKIP_REGULAR_EXPRESSION "${chainview_skipped}")
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME chainview_hosts_agree
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1080x24" $<TARGET_FILE:chainview_hosts_test>
                   --gtest_filter=*QOpenGLWidgetHost.*
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
else()
  # Without xvfb-run the test runs on whatever display there is, and skips without one.
  add_test(NAME chainview_hosts_agree COMMAND chainview_hosts_test
           --gtest_filter=*QOpenGLWidgetHost.*
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()
set_tests_properties(chainview_hosts_agree PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1;GALLIUM_DRIVER=llvmpipe"
  SKIP_REGULAR_EXPRESSION "${chainview_skipped}")

# The friction toggle: live switch in the core, signal from the view.
chainview_widget_test(chainview_friction_test test_friction.cpp)
foreach(host IN LISTS chainview_hosts)
  add_test(NAME chainview_friction_toggle_${host} COMMAND chainview_friction_test)
  set_tests_properties(chainview_friction_toggle_${host} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;CHAINLAB_GL_HOST=${host}")
endforeach()

# Frame time of a windowless host at 1280×360 for n = 10 and n = 1000 (run by hand; not a test).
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
  foreach(host IN LISTS chainview_hosts)
    add_test(NAME chainview_gui_smoke_${host} COMMAND chainview_gui_smoke_test
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(chainview_gui_smoke_${host} PROPERTIES
      ENVIRONMENT "QT_QPA_PLATFORM=offscreen;CHAINLAB_GL_HOST=${host}" TIMEOUT 200)
  endforeach()
endif()

# Play-back (live, replay, scrubber, speed) and export (PNG, numbered sequence).
chainview_widget_test(chainview_view_test test_view.cpp)
foreach(host IN LISTS chainview_hosts)
  add_test(NAME chainview_playback_export_${host} COMMAND chainview_view_test)
  set_tests_properties(chainview_playback_export_${host} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;CHAINLAB_GL_HOST=${host}")
endforeach()
