# Installs the build into a staging prefix and runs the installed chainlab-cli from another
# directory, with CHAINLAB_PRESET_DIR unset: the presets it lists and loads must be the
# installed copies (not the source tree the binary was built from). The staged tree is then
# moved elsewhere and must still work (the presets are found relative to the executable).
# With HDF5=ON the installed CLI must also find its HDF5 plugin (lib/chainlab/).
# Usage: cmake -DBUILD_DIR=<build> -DSTAGE=<scratch dir> -DSOURCE_DIR=<source> [-DGUI=ON]
#              [-DHDF5=ON] [-DAPPSTREAMCLI=<appstreamcli>] -P install_test.cmake
cmake_minimum_required(VERSION 3.25)

file(REMOVE_RECURSE ${STAGE})
set(prefix ${STAGE}/prefix)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix}
                RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed:\n${log}")
endif()

set(expected bin/chainlab-cli share/chainlab/presets/fig6b.json)
if(GUI)
  list(APPEND expected bin/chainlab share/applications/io.github.chainlab.ChainLab.desktop
       share/metainfo/io.github.chainlab.ChainLab.metainfo.xml
       share/icons/hicolor/scalable/apps/chainlab.svg)
endif()
if(MANPAGE)
  list(APPEND expected share/man/man1/chainlab-cli.1.gz)
endif()
foreach(f IN LISTS expected)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()

# Runs the installed CLI in a directory of its own, without the variable that would redirect
# the preset search; fails unless it exits with 0.
function(run_installed root out)
  set(work ${STAGE}/work)
  file(MAKE_DIRECTORY ${work})
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env --unset=CHAINLAB_PRESET_DIR ${root}/bin/chainlab-cli ${ARGN}
    WORKING_DIRECTORY ${work} RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "chainlab-cli ${ARGN}: exit ${rc}\n${stdout}\n${stderr}")
  endif()
  set(${out} "${stdout}" PARENT_SCOPE)
endfunction()

# Every preset listed must be the installed copy under `root`.
function(check_presets root)
  run_installed(${root} listing presets --paths)
  string(REGEX MATCHALL "[^ \n]+\\.json" paths "${listing}")
  list(LENGTH paths count)
  if(count LESS 5)
    message(FATAL_ERROR "presets --paths lists ${count} presets:\n${listing}")
  endif()
  foreach(p IN LISTS paths)
    if(NOT p MATCHES "^${root}/share/chainlab/presets/")
      message(FATAL_ERROR "preset ${p} is not the installed copy under ${root}")
    endif()
  endforeach()
  run_installed(${root} ignored simulate --preset fig6b --quiet --json summary.json)
  file(READ ${STAGE}/work/summary.json summary)
  string(JSON status GET "${summary}" status)
  string(JSON regime GET "${summary}" regime)
  if(NOT status STREQUAL "finished")
    message(FATAL_ERROR "installed simulate --preset fig6b: status ${status}")
  endif()
  message(STATUS "${root}: fig6b ${status}, chain regime ${regime}")
  if(HDF5)
    run_installed(${root} ignored simulate --preset fig6b --set run.tau_end=5 --quiet --h5 t.h5)
    message(STATUS "${root}: simulate --h5 wrote an HDF5 file")
    file(READ ${STAGE}/work/t.h5 signature LIMIT 4 HEX)
    if(NOT signature STREQUAL "89484446")
      message(FATAL_ERROR "installed simulate --h5 wrote no HDF5 file (starts ${signature})")
    endif()
  endif()
  file(REMOVE_RECURSE ${STAGE}/work)
endfunction()

check_presets(${prefix})
run_installed(${prefix} version --version)
if(NOT version MATCHES "^chainlab-cli [0-9]+\\.[0-9]+\\.[0-9]+\n$")
  message(FATAL_ERROR "--version: ${version}")
endif()

# Relocated: the same tree, elsewhere.
file(RENAME ${prefix} ${STAGE}/moved)
check_presets(${STAGE}/moved)

# The installed desktop integration is consistent as a whole (launchable, icon, metainfo).
if(GUI AND APPSTREAMCLI)
  execute_process(COMMAND ${APPSTREAMCLI} validate-tree --no-net ${STAGE}/moved
                  RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "appstreamcli validate-tree:\n${log}")
  endif()
endif()
file(REMOVE_RECURSE ${STAGE})
