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
target_link_libraries(chainlab-cli PRIVATE chainlab::core CLI11::CLI11)
target_compile_options(chainlab-cli PRIVATE ${CHAINLAB_WARNINGS})
target_compile_definitions(chainlab-cli PRIVATE CHAINLAB_VERSION="${PROJECT_VERSION}")
# PNG output (sweep, map, reproduce, section, bifurcation, spectrum) through the GUI's plot
# classes, in a plugin that the CLI loads only when a figure is asked for (figure_writers.hpp):
# the CLI itself links no Qt.
if(TARGET chainlab_sweepui)
  add_library(chainlab_figures MODULE cli/figure_plugin.cpp)
  target_link_libraries(chainlab_figures PRIVATE chainlab_sweepui chainlab_bifurcationui
                                                  chainlab_basinsui chainlab_spacetimeui)
  target_compile_options(chainlab_figures PRIVATE ${CHAINLAB_WARNINGS})
  set_target_properties(chainlab_figures PROPERTIES
    PREFIX "" OUTPUT_NAME chainlab-figures CXX_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set(figures_file chainlab-figures${CMAKE_SHARED_MODULE_SUFFIX})
  file(RELATIVE_PATH figures_installed ${CMAKE_INSTALL_FULL_BINDIR}
       ${CMAKE_INSTALL_FULL_LIBDIR}/chainlab/${figures_file})
  target_sources(chainlab-cli PRIVATE cli/figure_writers.cpp)
  target_include_directories(chainlab-cli PRIVATE ${PROJECT_SOURCE_DIR}/ui/sweep
                                                 ${PROJECT_SOURCE_DIR}/ui/bifurcation
                                                 ${PROJECT_SOURCE_DIR}/ui/basins
                                                 ${PROJECT_SOURCE_DIR}/ui/spacetime)
  target_compile_definitions(chainlab-cli PRIVATE CHAINLAB_CLI_PLOTS=1
    CHAINLAB_FIGURES_PLUGIN_NAME="${figures_file}"
    CHAINLAB_FIGURES_PLUGIN_INSTALLED="${figures_installed}")
  target_link_libraries(chainlab-cli PRIVATE ${CMAKE_DL_LIBS})
  add_dependencies(chainlab-cli chainlab_figures)  # building the CLI builds its figures
  install(TARGETS chainlab_figures LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/chainlab)
endif()
# HDF5 output (--h5) in a plugin loaded on first use (hdf5_writers.hpp): libhdf5's dependencies
# stay out of every other run's start.
if(CHAINLAB_HDF5)
  add_library(chainlab_hdf5_plugin MODULE cli/hdf5_plugin.cpp)
  target_link_libraries(chainlab_hdf5_plugin PRIVATE chainlab::hdf5)
  target_compile_options(chainlab_hdf5_plugin PRIVATE ${CHAINLAB_WARNINGS})
  set_target_properties(chainlab_hdf5_plugin PROPERTIES
    PREFIX "" OUTPUT_NAME chainlab-hdf5 CXX_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set(hdf5_file chainlab-hdf5${CMAKE_SHARED_MODULE_SUFFIX})
  file(RELATIVE_PATH hdf5_installed ${CMAKE_INSTALL_FULL_BINDIR}
       ${CMAKE_INSTALL_FULL_LIBDIR}/chainlab/${hdf5_file})
  target_compile_definitions(chainlab-cli PRIVATE CHAINLAB_HDF5_PLUGIN_NAME="${hdf5_file}"
    CHAINLAB_HDF5_PLUGIN_INSTALLED="${hdf5_installed}")
  add_dependencies(chainlab-cli chainlab_hdf5_plugin)
  install(TARGETS chainlab_hdf5_plugin LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/chainlab)
endif()
if(CHAINLAB_MPI)
  add_library(chainlab_mpi MODULE cli/mpi_plugin.cpp)
  target_link_libraries(chainlab_mpi PRIVATE MPI::MPI_C)
  # The C API only: Open MPI's deprecated C++ bindings need a library this plugin does not link.
  target_compile_definitions(chainlab_mpi PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  target_compile_options(chainlab_mpi PRIVATE ${CHAINLAB_WARNINGS})
  set_target_properties(chainlab_mpi PROPERTIES
    PREFIX "" OUTPUT_NAME chainlab-mpi CXX_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set(mpi_file chainlab-mpi${CMAKE_SHARED_MODULE_SUFFIX})
  file(RELATIVE_PATH mpi_installed ${CMAKE_INSTALL_FULL_BINDIR}
       ${CMAKE_INSTALL_FULL_LIBDIR}/chainlab/${mpi_file})
  target_compile_definitions(chainlab-cli PRIVATE CHAINLAB_MPI_PLUGIN_NAME="${mpi_file}"
    CHAINLAB_MPI_PLUGIN_INSTALLED="${mpi_installed}")
  add_dependencies(chainlab-cli chainlab_mpi)
  install(TARGETS chainlab_mpi LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/chainlab)
endif()
if(CHAINLAB_BUILD_GUI)
  add_subdirectory(gui)
endif()
