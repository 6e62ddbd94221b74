add_library(chainlab_core
  src/model.cpp
  src/dynamics.cpp
  src/simulate.cpp
  src/analysed_run.cpp
  src/batch.cpp
  src/averaging.cpp
  src/modes.cpp
  src/predictions.cpp
  src/correlation.cpp
  src/analysis.cpp
  src/io.cpp
  src/scenario_overrides.cpp
  src/command_lines.cpp
  src/presets.cpp
  src/sweep.cpp
  src/sweep_shards.cpp
  src/dop853_lanes.cpp
  src/response.cpp
  src/section.cpp
  src/bifurcation.cpp
  src/lyapunov.cpp
  src/lyapunov_continuation.cpp
  src/spectrum.cpp
  src/continuation.cpp
  src/steady_states.cpp
  src/continuation_parameter.cpp
  src/steady_state_continuation.cpp
  src/flow_map.cpp
  src/periodic_orbit.cpp
  src/shooting_segments.cpp
  src/orbit_continuation.cpp
  src/attractor.cpp
  src/attractor_orbits.cpp
  src/basins.cpp
  src/basin_cells.cpp
  src/multistability.cpp
  src/transmission.cpp
  src/hdf5_output.cpp
  src/spacetime.cpp
  src/spacetime_run.cpp
  src/window_memory.cpp
)
add_library(chainlab::core ALIAS chainlab_core)
target_include_directories(chainlab_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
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

# HDF5 output (hdf5_output.hpp): Debian's serial libhdf5 (hdf5.pc may point at the MPI build),
# on when found; without it the writers report kNoHdf5Message.
pkg_check_modules(CHAINLAB_HDF5_LIB QUIET IMPORTED_TARGET GLOBAL hdf5-serial)
if(NOT CHAINLAB_HDF5_LIB_FOUND)
  pkg_check_modules(CHAINLAB_HDF5_LIB QUIET IMPORTED_TARGET GLOBAL hdf5)
endif()
option(CHAINLAB_HDF5 "HDF5 output of traces and sweeps (--h5, libhdf5)" ${CHAINLAB_HDF5_LIB_FOUND})
if(CHAINLAB_HDF5)
  if(NOT CHAINLAB_HDF5_LIB_FOUND)
    message(FATAL_ERROR "CHAINLAB_HDF5=ON needs libhdf5-dev (packaging/setup-debian.sh installs it)")
  endif()
  target_link_libraries(chainlab_core PRIVATE PkgConfig::CHAINLAB_HDF5_LIB)
  target_compile_definitions(chainlab_core PRIVATE CHAINLAB_HAVE_HDF5=1)
endif()
