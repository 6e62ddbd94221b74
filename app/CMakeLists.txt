add_executable(chainlab-cli
  cli/main.cpp
  cli/cli_common.cpp
  cli/provenance.cpp
  cli/command_spec.cpp
  cli/command_table.cpp
  cli/completion_command.cpp
  cli/run_commands.cpp
  cli/sweep_commands.cpp
  cli/reproduce_commands.cpp
  cli/section_commands.cpp
  cli/analysis_commands.cpp
  cli/floquet_commands.cpp
  cli/continuation_commands.cpp
  cli/spacetime_commands.cpp
  cli/figure_output.cpp
  cli/plugin_loader.cpp
  cli/hdf5_writers.cpp
  cli/mpi_jobs.cpp
  cli/distributed_jobs.cpp
  cli/merge_command.cpp
  cli/basin_commands.cpp
)
find_package(CLI11 CONFIG REQUIRED)  # Debian libcli11-dev (header-only)
target_link_libraries(chainlab-cli PRIVATE chainlab::core CLI11::CLI11 ${CMAKE_DL_LIBS})
target_compile_options(chainlab-cli PRIVATE ${CHAINLAB_WARNINGS})
target_compile_definitions(chainlab-cli PRIVATE CHAINLAB_VERSION="${PROJECT_VERSION}")
# Scripts start the CLI once per job, and on a short job its start is a large share of the
# whole: page faults in the dynamic loader's relocation of libstdc++, libgomp and libfftw3 are
# most of it. Their archives linked in leave the loader libc and libm alone. The plugins load
# the shared C++ runtime beside it, as they pass only plain types and standard containers. Not
# under the sanitizers, which must intercept the C++ runtime's allocation functions.
option(CHAINLAB_CLI_STATIC_RUNTIME "Link the CLI's C++, OpenMP and FFTW runtimes statically" ON)
if(CHAINLAB_CLI_STATIC_RUNTIME AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libgomp.a
                  OUTPUT_VARIABLE chainlab_gomp_archive OUTPUT_STRIP_TRAILING_WHITESPACE)
  find_library(CHAINLAB_FFTW3_ARCHIVE NAMES libfftw3.a HINTS ${FFTW3_LIBRARY_DIRS})
  if(IS_ABSOLUTE "${chainlab_gomp_archive}" AND CHAINLAB_FFTW3_ARCHIVE)
    # Listed before the core's own shared copies, which --as-needed then leaves out.
    target_link_libraries(chainlab-cli PRIVATE ${CHAINLAB_FFTW3_ARCHIVE} ${chainlab_gomp_archive})
    target_link_options(chainlab-cli PRIVATE -static-libstdc++ -static-libgcc LINKER:--as-needed)
  else()
    message(STATUS "chainlab-cli: libgomp.a or libfftw3.a not found, runtimes linked shared")
  endif()
endif()
# A plugin of the CLI (cli/plugin_loader.hpp): the module `target` built from `source` as
# chainlab-NAME, next to the CLI in the build tree and in lib/chainlab/ once installed. The CLI
# learns both places as CHAINLAB_<MACRO>_PLUGIN_NAME and _INSTALLED; building it builds the plugin.
function(chainlab_cli_plugin target name macro source)
  add_library(${target} MODULE ${source})
  target_compile_options(${target} PRIVATE ${CHAINLAB_WARNINGS})
  set_target_properties(${target} PROPERTIES
    PREFIX "" OUTPUT_NAME chainlab-${name} CXX_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set(file chainlab-${name}${CMAKE_SHARED_MODULE_SUFFIX})
  file(RELATIVE_PATH installed ${CMAKE_INSTALL_FULL_BINDIR}
       ${CMAKE_INSTALL_FULL_LIBDIR}/chainlab/${file})
  target_compile_definitions(chainlab-cli PRIVATE CHAINLAB_${macro}_PLUGIN_NAME="${file}"
    CHAINLAB_${macro}_PLUGIN_INSTALLED="${installed}")
  add_dependencies(chainlab-cli ${target})
  install(TARGETS ${target} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/chainlab)
endfunction()

# PNG output (sweep, map, reproduce, section, bifurcation, spectrum) through the GUI's plot
# classes, in a plugin that the CLI loads only when a figure is asked for (figure_writers.hpp):
# the CLI itself links no Qt.
if(TARGET chainlab_sweepui)
  chainlab_cli_plugin(chainlab_figures figures FIGURES cli/figure_plugin.cpp)
  target_link_libraries(chainlab_figures PRIVATE chainlab_sweepui chainlab_bifurcationui
                                                  chainlab_basinsui chainlab_spacetimeui)
  target_sources(chainlab-cli PRIVATE cli/figure_writers.cpp)
  target_include_directories(chainlab-cli PRIVATE ${PROJECT_SOURCE_DIR}/ui/sweep
                                                 ${PROJECT_SOURCE_DIR}/ui/bifurcation
                                                 ${PROJECT_SOURCE_DIR}/ui/basins
                                                 ${PROJECT_SOURCE_DIR}/ui/spacetime)
  target_compile_definitions(chainlab-cli PRIVATE CHAINLAB_CLI_PLOTS=1)
endif()
# HDF5 output (--h5) in a plugin loaded on first use (hdf5_writers.hpp): libhdf5's dependencies
# stay out of every other run's start.
if(CHAINLAB_HDF5)
  chainlab_cli_plugin(chainlab_hdf5_plugin hdf5 HDF5 cli/hdf5_plugin.cpp)
  target_link_libraries(chainlab_hdf5_plugin PRIVATE chainlab::hdf5)
endif()
if(CHAINLAB_MPI)
  chainlab_cli_plugin(chainlab_mpi mpi MPI cli/mpi_plugin.cpp)
  target_link_libraries(chainlab_mpi PRIVATE MPI::MPI_C)
  # The C API only: Open MPI's deprecated C++ bindings need a library this plugin does not link.
  target_compile_definitions(chainlab_mpi PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
endif()
if(CHAINLAB_BUILD_GUI)
  add_subdirectory(gui)
endif()
