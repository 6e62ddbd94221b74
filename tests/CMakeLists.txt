find_package(GTest REQUIRED)
include(GoogleTest)

# A test that runs a built program (the CLI, the GUI) needs it before it runs, not before it
# compiles: add_dependencies makes CMake's Ninja generator hold back every compile of the test
# until the program is linked (the CLI catalogue test then compiled alone at the end of the
# build: 21 s of the optimised and 44 s of the ASan build). So the link step alone depends on
# the program's file, by its plain path: a generator expression naming the target, also in the
# test's properties, makes CMake add the target-level dependency again.
function(chainlab_program_path program out)
  get_target_property(dir ${program} BINARY_DIR)
  get_target_property(file ${program} OUTPUT_NAME)
  if(NOT file)
    set(file ${program})
  endif()
  set(${out} ${dir}/${file}${CMAKE_EXECUTABLE_SUFFIX} PARENT_SCOPE)
endfunction()
function(chainlab_needs_program test program)
  chainlab_program_path(${program} path)
  set_property(TARGET ${test} APPEND PROPERTY LINK_DEPENDS ${path})
endfunction()

# Each folder adds its own tests; folders owned by other work land as they appear. The folders
# with the longest compiles first (core: fast_paths_test.cpp, hardening: the CLI catalogue):
# Debian's ninja 1.11 starts jobs in the order of the build file, and either one added last
# compiled alone at the end of a build (25-46 s).
foreach(dir core hardening cli analysis continuation orbits basins paper ui chainview sweep benchmarks
            sanitizers mpi)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    if(dir STREQUAL "benchmarks" AND NOT CHAINLAB_BUILD_BENCHMARKS)
      continue()
    endif()
    if((dir STREQUAL "ui" OR dir STREQUAL "chainview") AND NOT CHAINLAB_BUILD_GUI)
      continue()
    endif()
    if(dir STREQUAL "mpi" AND NOT CHAINLAB_MPI)
      continue()
    endif()
    add_subdirectory(${dir})
  endif()
endforeach()
