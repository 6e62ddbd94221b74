# ThreadSanitizer runs of the multi-threaded tests, selected with `ctest -L tsan` in a
# -fsanitize=thread build (nothing is added otherwise). Each runs a whole test executable in one
# process with the environment that makes TSan conclusive, and fails on any TSan report
# (exit code 66). See README.md for why each setting is needed.
string(FIND "${CMAKE_CXX_FLAGS}" "-fsanitize=thread" chainlab_tsan_pos)
if(chainlab_tsan_pos EQUAL -1)
  return()
endif()

# tsan.supp says why each suppression is there.
set(tsan_options "suppressions=${CMAKE_CURRENT_SOURCE_DIR}/tsan.supp exitcode=66 second_deadlock_stack=1 history_size=4")
set(tsan_env "TSAN_OPTIONS=${tsan_options}")

# OpenMP: LLVM's libomp with the Archer tool makes the OpenMP synchronisation visible to TSan.
# GCC's libgomp is not instrumented and has no such tool: every `omp critical` would be a false
# report, so the OpenMP tests are only run against libomp.
set(chainlab_libomp "")
foreach(lib IN LISTS OpenMP_CXX_LIB_NAMES)
  if(lib STREQUAL "omp")
    set(chainlab_libomp "${OpenMP_omp_LIBRARY}")
  endif()
endforeach()
set(omp_env "")
if(chainlab_libomp)
  get_filename_component(omp_dir "${chainlab_libomp}" DIRECTORY)
  find_library(CHAINLAB_ARCHER_LIBRARY archer HINTS "${omp_dir}" NO_DEFAULT_PATH)
  if(CHAINLAB_ARCHER_LIBRARY)
    set(omp_env "OMP_TOOL_LIBRARIES=${CHAINLAB_ARCHER_LIBRARY};ARCHER_OPTIONS=verbose=0")
  endif()
endif()
if(NOT omp_env)
  message(STATUS "TSan: OpenMP is not libomp + Archer; the OpenMP tests are left out of -L tsan")
endif()

function(chainlab_tsan_test name target)
  if(NOT TARGET ${target})
    return()
  endif()
  add_test(NAME tsan.${name} COMMAND ${target} ${ARGN})
  set_tests_properties(tsan.${name} PROPERTIES LABELS tsan TIMEOUT 900
                       ENVIRONMENT "${tsan_env};${omp_env}")
endfunction()

if(omp_env)
  chainlab_tsan_test(sweep_tests sweep_tests)
  chainlab_tsan_test(core_tests core_tests)
  # Bifurcation diagrams run their two directions on OpenMP threads; sweeps their cells' chaos
  # tests after the batch.
  chainlab_tsan_test(analysis_tests analysis_tests --gtest_filter=Bifurcation*:Lyapunov.Cancel*:WindowResponse.SweepCells*)
  # Basin and multistability maps (cells on the batch's threads, scouts, shot orbits), multiple
  # shooting (segments in parallel) and the continuations that use it.
  chainlab_tsan_test(basin_tests basin_tests)
  chainlab_tsan_test(orbit_tests orbit_tests)
  chainlab_tsan_test(continuation_tests continuation_tests)
endif()

# The GUI tests that run the SimulationWorker on its QThread (and the sweep dock's thread, the
# slow flow's and the live analysis's QuietLanes).
if(CHAINLAB_BUILD_GUI)
  add_library(chainlab_qt_tsan_sync SHARED qt_tsan_sync.cpp)
  target_link_libraries(chainlab_qt_tsan_sync PRIVATE Qt6::Core ${CMAKE_DL_LIBS})
  # Not instrumented itself: it is inherited by child processes built without TSan.
  target_compile_options(chainlab_qt_tsan_sync PRIVATE ${CHAINLAB_WARNINGS} -fno-sanitize=thread)
  set(gui_env "QT_QPA_PLATFORM=offscreen;QT_LOGGING_RULES=qt.qpa.*=false"
              "LD_PRELOAD=$<TARGET_FILE:chainlab_qt_tsan_sync>")
  foreach(t mainwindow_test session_test sweep_ui_tests bifurcation_dock_test lyapunov_panel_test
            section_spectrum_test basin_dock_test continuation_dock_test live_data_test)
    if(TARGET ${t} AND (omp_env OR NOT t MATCHES
                                   "^(sweep_ui_tests|bifurcation_dock_test|basin_dock_test)$"))
      add_test(NAME tsan.${t} COMMAND ${t})
      set_tests_properties(tsan.${t} PROPERTIES LABELS tsan TIMEOUT 900
                           ENVIRONMENT "${tsan_env};${omp_env};${gui_env}")
      add_dependencies(${t} chainlab_qt_tsan_sync)
    endif()
  endforeach()
endif()
