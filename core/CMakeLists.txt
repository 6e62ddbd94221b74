add_library(chainlab_core
  src/model/model.cpp
  src/model/dynamics.cpp
  src/integrate/simulate.cpp
  src/batch/analysed_run.cpp
  src/batch/batch.cpp
  src/model/averaging.cpp
  src/model/modes.cpp
  src/model/predictions.cpp
  src/analyse/correlation.cpp
  src/analyse/analysis.cpp
  src/files/scenario_json.cpp
  src/files/atomic_file.cpp
  src/files/trace_csv.cpp
  src/files/run_summary_json.cpp
  src/model/scenario_overrides.cpp
  src/files/command_lines.cpp
  src/model/presets.cpp
  src/batch/sweep_definition.cpp
  src/batch/sweep.cpp
  src/files/sweep_files.cpp
  src/batch/sweep_shards.cpp
  src/integrate/dop853_lanes.cpp
  src/analyse/response.cpp
  src/analyse/section.cpp
  src/batch/bifurcation.cpp
  src/analyse/lyapunov.cpp
  src/analyse/lyapunov_continuation.cpp
  src/analyse/spectrum.cpp
  src/nonlinear/continuation.cpp
  src/nonlinear/steady_states.cpp
  src/nonlinear/continuation_parameter.cpp
  src/nonlinear/steady_state_continuation.cpp
  src/integrate/flow_map.cpp
  src/nonlinear/periodic_orbit.cpp
  src/nonlinear/shooting_segments.cpp
  src/nonlinear/orbit_continuation.cpp
  src/analyse/attractor.cpp
  src/nonlinear/attractor_orbits.cpp
  src/batch/basins.cpp
  src/batch/basin_cells.cpp
  src/batch/multistability.cpp
  src/analyse/transmission.cpp
  src/analyse/spacetime.cpp
  src/analyse/spacetime_run.cpp
  src/integrate/process_heap.cpp
  src/integrate/window_memory.cpp
)
add_library(chainlab::core ALIAS chainlab_core)
target_include_directories(chainlab_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# The private headers (engine, steppers, planners) are included from the src/ root by group.
target_include_directories(chainlab_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)  # the correlation's transforms
target_link_libraries(chainlab_core PUBLIC Eigen3::Eigen Boost::headers nlohmann_json::nlohmann_json
                                      PRIVATE OpenMP::OpenMP_CXX PkgConfig::FFTW3)
target_compile_options(chainlab_core PRIVATE ${CHAINLAB_WARNINGS})
target_compile_definitions(chainlab_core PRIVATE
  CHAINLAB_SOURCE_PRESET_DIR="${PROJECT_SOURCE_DIR}/resources/presets"
  CHAINLAB_INSTALL_PRESET_DIR="${CMAKE_INSTALL_FULL_DATADIR}/chainlab/presets")
set_target_properties(chainlab_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(NOT CHAINLAB_LANE_CLONES)
  target_compile_definitions(chainlab_core PRIVATE CHAINLAB_NO_LANE_CLONES)
endif()
# Most of the core's files spend their compile time parsing Eigen, nlohmann-json and odeint: the
# unity build parses them once per batch. The two files of the SIMD-lane steppers stay alone:
# their time is code generation, which batching does not share, and together they would make
# one long pole of the parallel build. correlation.cpp too: its correlators' private workspaces
# derive from file-local types, which GCC accepts only in a file compiled alone
# (-Wsubobject-linkage).
chainlab_unity_build(chainlab_core)
set_source_files_properties(src/integrate/simulate.cpp src/integrate/dop853_lanes.cpp
                            src/analyse/correlation.cpp
                            TARGET_DIRECTORY chainlab_core PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# The lanes' error norm takes a square root per lane: without errno to set, sqrt is one vector
# instruction and the norm's loop vectorises (GCC's pragma optimize does not reach that check).
# -O3 in the optimised builds with the lane clones (as CHAINLAB_O3 for simulate.cpp's stepper):
# it unrolls the stages' loops over the components, whose values then stay in registers.
set_property(SOURCE src/integrate/dop853_lanes.cpp TARGET_DIRECTORY chainlab_core APPEND
             PROPERTY COMPILE_OPTIONS -fno-math-errno)
if(CHAINLAB_LANE_CLONES)
  set_property(SOURCE src/integrate/dop853_lanes.cpp TARGET_DIRECTORY chainlab_core APPEND
               PROPERTY COMPILE_OPTIONS $<$<NOT:$<CONFIG:Debug>>:-O3>)
endif()

# HDF5 output (hdf5_output.hpp) in a library of its own, outside chainlab_core: libhdf5 pulls in
# some thirty libraries (curl, krb5, gnutls, ...) whose loading would dominate a short CLI run's
# start, so the CLI reaches it through a plugin loaded on --h5 (app/cli/hdf5_writers.hpp).
# Debian's serial libhdf5 (hdf5.pc may point at the MPI build), on when found; without it the
# writers report kNoHdf5Message.
pkg_check_modules(CHAINLAB_HDF5_LIB QUIET IMPORTED_TARGET GLOBAL hdf5-serial)
if(NOT CHAINLAB_HDF5_LIB_FOUND)
  pkg_check_modules(CHAINLAB_HDF5_LIB QUIET IMPORTED_TARGET GLOBAL hdf5)
endif()
option(CHAINLAB_HDF5 "HDF5 output of traces and sweeps (--h5, libhdf5)" ${CHAINLAB_HDF5_LIB_FOUND})
add_library(chainlab_hdf5 STATIC src/files/hdf5_output.cpp)
add_library(chainlab::hdf5 ALIAS chainlab_hdf5)
target_link_libraries(chainlab_hdf5 PUBLIC chainlab_core)
target_compile_options(chainlab_hdf5 PRIVATE ${CHAINLAB_WARNINGS})
set_target_properties(chainlab_hdf5 PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(CHAINLAB_HDF5)
  if(NOT CHAINLAB_HDF5_LIB_FOUND)
    message(FATAL_ERROR "CHAINLAB_HDF5=ON needs libhdf5-dev (packaging/setup-debian.sh installs it)")
  endif()
  target_link_libraries(chainlab_hdf5 PRIVATE PkgConfig::CHAINLAB_HDF5_LIB)
  target_compile_definitions(chainlab_hdf5 PRIVATE CHAINLAB_HAVE_HDF5=1)
endif()
