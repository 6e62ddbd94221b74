# Installation layout, desktop integration and the Debian package (CPack DEB). Added last by the
# top-level CMakeLists, when every target exists.
#
#   bin/chainlab, bin/chainlab-cli
#   share/chainlab/presets/*.json                 found by core/src/model/presets.cpp next to the exe
#   share/applications/io.github.chainlab.ChainLab.desktop
#   share/metainfo/io.github.chainlab.ChainLab.metainfo.xml
#   share/mime/packages/io.github.chainlab.ChainLab.xml   the .chainlab session type
#   share/icons/hicolor/scalable/apps/chainlab.svg
#   share/man/man1/chainlab-cli.1.gz
#   share/doc/chainlab/copyright                   machine-readable (DEP-5): GPL-3.0-or-later
#   share/doc/chainlab/manual.md, teaching.md,     the user manual, the teaching guide and
#                      mpi-scaling.md              the MPI scaling note
include(GNUInstallDirs)

set(CHAINLAB_APP_ID io.github.chainlab.ChainLab)

install(TARGETS chainlab-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/presets/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/chainlab/presets
        FILES_MATCHING PATTERN "*.json")
install(FILES copyright DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/chainlab)
install(FILES ${PROJECT_SOURCE_DIR}/docs/manual.md ${PROJECT_SOURCE_DIR}/docs/teaching.md
              ${PROJECT_SOURCE_DIR}/docs/mpi-scaling.md
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/chainlab)

# The desktop entry, metainfo and icon describe the GUI: without it they would point at nothing.
if(TARGET chainlab)
  install(TARGETS chainlab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${CHAINLAB_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${CHAINLAB_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
  # dpkg's shared-mime-info trigger runs update-mime-database on install.
  install(FILES ${CHAINLAB_APP_ID}.mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
          RENAME ${CHAINLAB_APP_ID}.xml)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/chainlab.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
endif()

# In the build tree, <exe>/../share/chainlab/presets is the source presets themselves (a link,
# so never stale): a build-tree program then finds them first, before any installed copy.
if(NOT EXISTS ${CMAKE_BINARY_DIR}/share/chainlab/presets)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/chainlab)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/resources/presets
       ${CMAKE_BINARY_DIR}/share/chainlab/presets SYMBOLIC RESULT link_result)
endif()

# chainlab-cli(1), generated from the program's own --help so that it cannot go stale.
find_program(HELP2MAN_EXECUTABLE help2man)
find_program(GZIP_EXECUTABLE gzip)
if(HELP2MAN_EXECUTABLE AND GZIP_EXECUTABLE AND NOT CMAKE_CROSSCOMPILING)
  set(page ${CMAKE_CURRENT_BINARY_DIR}/chainlab-cli.1)
  add_custom_command(
    OUTPUT ${page}.gz
    # Leak reports of a sanitizer build must not fail the page.
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 QT_QPA_PLATFORM=offscreen
            ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:chainlab-cli> -DHELP2MAN=${HELP2MAN_EXECUTABLE}
            -DOUTPUT=${page} -DEXTRA=${CMAKE_CURRENT_SOURCE_DIR}/chainlab-cli.h2m
            -P ${CMAKE_CURRENT_SOURCE_DIR}/manpage.cmake
    COMMAND ${GZIP_EXECUTABLE} -9nf ${page}
    DEPENDS chainlab-cli ${CMAKE_CURRENT_SOURCE_DIR}/manpage.cmake
            ${CMAKE_CURRENT_SOURCE_DIR}/chainlab-cli.h2m
    COMMENT "Generating the chainlab-cli(1) man page"
    VERBATIM)
  add_custom_target(chainlab-manpage ALL DEPENDS ${page}.gz)
  install(FILES ${page}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "help2man or gzip not found: no chainlab-cli(1) man page")
endif()

# Bash completion, made by the program from its command table, so that it cannot go stale.
if(NOT CMAKE_CROSSCOMPILING)
  set(completion ${CMAKE_CURRENT_BINARY_DIR}/chainlab-cli.bash-completion)
  add_custom_command(
    OUTPUT ${completion}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
            sh -c "\"$1\" completion bash > \"$2\"" sh $<TARGET_FILE:chainlab-cli> ${completion}
    DEPENDS chainlab-cli
    COMMENT "Generating the chainlab-cli bash completion"
    VERBATIM)
  add_custom_target(chainlab-completion ALL DEPENDS ${completion})
  install(FILES ${completion} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
          RENAME chainlab-cli)
endif()

# Debian package: `cpack -G DEB` in the build directory (configure with a RelWithDebInfo or
# Release build; the binaries are stripped in the package).
set(CPACK_PACKAGE_NAME chainlab)
set(CPACK_PACKAGE_VENDOR "The ChainLab developers")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "explorer for a driven chain of coupled Duffing oscillators")
set(CPACK_PACKAGE_DESCRIPTION
    "ChainLab integrates the equations of motion of a chain of masses coupled by nonlinear\n\
(Duffing) springs and dampers and driven harmonically at one end, and shows how the\n\
oscillators synchronise: live time series, phase portraits, cross-correlations, the\n\
moving chain, slow-flow (averaged) equations, natural modes, parameter sweeps and maps.\n\
Presets reproduce the figures of the original paper. The package also contains\n\
chainlab-cli, a command-line tool for batch runs with CSV and JSON output.")
# The address the metainfo, CITATION.cff and the copyright file give.
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE https://github.com/chainlab/chainlab)
set(CPACK_PACKAGE_CONTACT "ChainLab developers <chainlab@users.noreply.github.com>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${CPACK_PACKAGE_CONTACT}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# What the GUI loads at run time, which shlibdeps (linked libraries only) cannot see; merged
# with the shlibdeps list. On Debian 12 the xcb and offscreen platform plugins are in libqt6gui6
# (linked, so found); qt6-qpa-plugins only holds vnc and tuio, and is not needed.
#  - libqt6svg6: linked for SVG export, and also the SVG icon engine plugin (file dialogs under
#    an SVG icon theme): listed so that the plugin stays if the link ever goes;
#  - fonts-dejavu-core: DejaVu Sans, preferred for the τ, Ω, α glyphs (fontconfig, a dependency
#    of libqt6gui6, brings no font: without one Qt draws no text);
#  - libglx-mesa0, libgl1-mesa-dri: the GL driver libglvnd opens for the QOpenGLWidget chain
#    view under X11, and its DRI drivers (libGL itself is not linked; the chain view resolves GL
#    through QOpenGLContext). libosmesa6 (offscreen chain view, screenshots) is linked;
#  - libegl-mesa0: the EGL driver libglvnd's libEGL (linked) opens for the windowless chain
#    view (offscreen platform, screenshots).
if(TARGET chainlab)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS
      "libqt6svg6 (>= 6.4), fonts-dejavu-core, libglx-mesa0, libgl1-mesa-dri, libegl-mesa0")
endif()
# The Python module (dist-packages/chainlab.cpython-3XY-*.so) loads only in Python 3.Y, with
# NumPy; recommended, not required, since the CLI and the GUI need neither.
if(TARGET chainlab_python)
  math(EXPR next_minor "${Python3_VERSION_MINOR} + 1")
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS
      "python3 (>= 3.${Python3_VERSION_MINOR}~), python3 (<< 3.${next_minor}), python3-numpy")
endif()
set(CPACK_SOURCE_IGNORE_FILES "/build/" "/\\\\.git/")
include(CPack)
