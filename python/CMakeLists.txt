# The Python module `chainlab` (pybind11) on the same core as the CLI and the GUI.
if(NOT (Python3_FOUND AND pybind11_FOUND))
  message(FATAL_ERROR "CHAINLAB_PYTHON needs Python 3 with its headers and NumPy, and pybind11 "
                      "(packaging/setup-debian.sh installs them)")
endif()
# NO_EXTRAS: no link-time optimisation of the bindings unless the whole build has it
# (CHAINLAB_FAST): pybind11 adds it to optimised builds, yet the calls spend their time in the core.
pybind11_add_module(chainlab_python MODULE NO_EXTRAS
  src/module.cpp
  src/json_bridge.cpp
  src/scenario_source.cpp
  src/scenario_bindings.cpp
  src/run_bindings.cpp
  src/linear_bindings.cpp
  src/sweep_bindings.cpp
  src/section_bindings.cpp
  src/lyapunov_bindings.cpp
  src/spectrum_bindings.cpp
  src/bifurcation_bindings.cpp
  src/steady_state_bindings.cpp
  src/continuation_bindings.cpp
  src/floquet_bindings.cpp
  src/basin_bindings.cpp
  src/spacetime_bindings.cpp
)
set_target_properties(chainlab_python PROPERTIES OUTPUT_NAME chainlab)
target_link_libraries(chainlab_python PRIVATE chainlab::core nlohmann_json::nlohmann_json)
chainlab_unity_build(chainlab_python)
target_compile_options(chainlab_python PRIVATE ${CHAINLAB_WARNINGS})
target_compile_definitions(chainlab_python PRIVATE CHAINLAB_VERSION="${PROJECT_VERSION}")

# Debian's convention for compiled modules: /usr/lib/python3/dist-packages under the /usr prefix
# of the package, on the path of every Debian python3 version.
set(CHAINLAB_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where the Python module is installed, relative to the install prefix")
install(TARGETS chainlab_python LIBRARY DESTINATION ${CHAINLAB_PYTHON_INSTALL_DIR})

if(CHAINLAB_BUILD_TESTS)
  # pytest in the build tree: the module from here, the CLI to compare with, the examples.
  # -p no:cacheprovider: nothing written into the source tree. A run that collects no test
  # exits 5, which ctest counts as a failure.
  add_test(NAME python_tests
           COMMAND ${CMAKE_COMMAND} -E env
                   PYTHONPATH=$<TARGET_FILE_DIR:chainlab_python>
                   CHAINLAB_CLI=$<TARGET_FILE:chainlab-cli>
                   CHAINLAB_EXAMPLES=${PROJECT_SOURCE_DIR}/examples
                   ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  # COST: started first under a parallel ctest, not left to run alone at the end.
  set_tests_properties(python_tests PROPERTIES LABELS python TIMEOUT 300 COST 15)
endif()
