# ctest helper: chainlab-cli links no Qt library and no MPI (its figures and its MPI side are
# plugins loaded on demand, app/cli/plugin_loader.hpp), so a plain run pays for loading neither.
# Usage: cmake -DBINARY=<file> -P check_no_qt.cmake
find_program(LDD ldd REQUIRED)
execute_process(COMMAND ${LDD} ${BINARY} OUTPUT_VARIABLE libs RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ldd ${BINARY} failed")
endif()
if(libs MATCHES "libQt6|libQCustomPlot")
  message(FATAL_ERROR "${BINARY} links Qt:\n${libs}")
endif()
if(libs MATCHES "libmpi")
  message(FATAL_ERROR "${BINARY} links MPI:\n${libs}")
endif()
message(STATUS "links no Qt and no MPI")
