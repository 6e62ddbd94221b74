# ctest helper: chainlab-cli links no Qt library, no MPI and no HDF5 (its figures, its MPI side
# and its HDF5 output are plugins loaded on demand, app/cli/plugin_loader.hpp), so a plain run
# pays for loading none of them.
# Usage: cmake -DBINARY=<file> -P check_cli_libraries.cmake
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
if(libs MATCHES "libhdf5")
  message(FATAL_ERROR "${BINARY} links HDF5:\n${libs}")
endif()
message(STATUS "links no Qt, no MPI and no HDF5")
