cmake_minimum_required(VERSION 3.25)
project(ChainLab VERSION 0.1.0
        DESCRIPTION "Explorer for a periodically driven chain of coupled Duffing oscillators"
        LANGUAGES C CXX)

# C++17, not 20: odeint's rosenbrock4 (uBLAS) does not compile as C++20.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # odeint at -O0 is tens of times slower: default to an optimised build.
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(CHAINLAB_BUILD_GUI "Build the Qt GUI (ui/ and the chainlab app)" ON)
option(CHAINLAB_BUILD_TESTS "Build the tests" ON)
option(CHAINLAB_BUILD_BENCHMARKS "Build the Google Benchmark suite" ON)
option(CHAINLAB_FAST "Fastest safe build: -O3 and link-time optimisation" OFF)
option(CHAINLAB_NATIVE "Tune for this CPU (-march=native); not portable" OFF)
option(CHAINLAB_WERROR "Treat warnings as errors" OFF)
option(CHAINLAB_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
# The sanitizer build turns the clones off: the same source, a third of the compile time.
option(CHAINLAB_LANE_CLONES "Compile the SIMD-lane stepper for AVX-512, AVX2 and x86-64 (chosen at run time)" ON)
include(python/detect.cmake)
option(CHAINLAB_PYTHON "Build the Python module chainlab (python/, pybind11)" ${CHAINLAB_PYTHON_DEFAULT})
# chainlab-cli under mpirun: a plugin, loaded only by processes an MPI launcher started.
find_package(MPI QUIET COMPONENTS C)
option(CHAINLAB_MPI "Build the CLI's MPI plugin (sweeps and maps over mpirun ranks)" ${MPI_C_FOUND})
if(CHAINLAB_MPI AND NOT MPI_C_FOUND)
  message(FATAL_ERROR "CHAINLAB_MPI=ON needs an MPI implementation (Debian: libopenmpi-dev)")
endif()

set(CHAINLAB_WARNINGS -Wall -Wextra -Wpedantic)

# The core library, the test executables and the Python module are many files that each spend
# most of their compile time on the same headers (Eigen, nlohmann/json, odeint, GoogleTest,
# pybind11): a unity build parses them once per batch of files. Their files keep file-local
# names apart for this. Off (-DCHAINLAB_UNITY=OFF) an edit recompiles one file, not its batch.
option(CHAINLAB_UNITY "Compile the core, multi-file test targets and the Python module as unity builds" ON)
function(chainlab_unity_build target)
  if(CHAINLAB_UNITY)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 4)
  endif()
endfunction()
if(CHAINLAB_WERROR)
  list(APPEND CHAINLAB_WARNINGS -Werror)
endif()

if(CHAINLAB_FAST)
  add_compile_options(-O3)
  include(CheckIPOSupported)
  check_ipo_supported(RESULT chainlab_ipo OUTPUT chainlab_ipo_msg)
  if(chainlab_ipo)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
  endif()
endif()
if(CHAINLAB_NATIVE)
  add_compile_options(-march=native)
endif()

include(GNUInstallDirs)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)

add_subdirectory(core)
if(CHAINLAB_BUILD_GUI)
  # PrintSupport must be found before QCustomPlotQt6.
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets PrintSupport Svg OpenGL OpenGLWidgets Test)
  find_package(QCustomPlotQt6 REQUIRED)
  find_package(PkgConfig REQUIRED)
  # The chain view's windowless GL: EGL always; OSMesa beside it where it still exists (Mesa
  # removed it in 25.1). -DCHAINLAB_WITH_OSMESA=OFF builds the EGL host alone.
  pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
  option(CHAINLAB_WITH_OSMESA "Build the chain view's OSMesa host when libOSMesa is found" ON)
  if(CHAINLAB_WITH_OSMESA)
    pkg_check_modules(OSMesa IMPORTED_TARGET osmesa)
  endif()
  add_subdirectory(ui)
endif()
add_subdirectory(app)

if(CHAINLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# After the tests: its pytest run is added to the same ctest.
if(CHAINLAB_PYTHON)
  add_subdirectory(python)
endif()
if(CHAINLAB_FUZZ)
  add_subdirectory(fuzz)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/packaging/CMakeLists.txt)
  add_subdirectory(packaging)
endif()
