# Benchmarks: never timed in ctest (only a smoke run of the suite on one tiny case).
find_package(benchmark REQUIRED)

add_executable(chainlab-bench chainlab_bench.cpp)
target_link_libraries(chainlab-bench PRIVATE chainlab::core)
target_compile_options(chainlab-bench PRIVATE ${CHAINLAB_WARNINGS})

add_executable(core_benchmarks core_benchmarks.cpp)
# The kernel and steppers are internal headers of core/src.
target_include_directories(core_benchmarks PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_link_libraries(core_benchmarks PRIVATE chainlab::core benchmark::benchmark)
target_compile_options(core_benchmarks PRIVATE ${CHAINLAB_WARNINGS})

add_test(NAME benchmarks_smoke
         COMMAND core_benchmarks --benchmark_filter=BM_RhsKernel<3> --benchmark_min_time=0.01)
set_tests_properties(benchmarks_smoke PROPERTIES LABELS benchmark TIMEOUT 60)

# W5 through DOP853 in SIMD lanes against the scalar path (lanes_benchmarks.cpp).
add_executable(lanes-bench lanes_benchmarks.cpp)
target_include_directories(lanes-bench PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_link_libraries(lanes-bench PRIVATE chainlab::core OpenMP::OpenMP_CXX)
target_compile_options(lanes-bench PRIVATE ${CHAINLAB_WARNINGS})

# A 400-value bifurcation diagram of n = 3, both directions (bifurcation_benchmarks.cpp).
add_executable(bifurcation_benchmarks bifurcation_benchmarks.cpp)
target_link_libraries(bifurcation_benchmarks PRIVATE chainlab::core benchmark::benchmark)
target_compile_options(bifurcation_benchmarks PRIVATE ${CHAINLAB_WARNINGS})

# Slow-flow steady states and their continuation, n = 10 over Omega in [0.1, 3]
# (continuation_benchmarks.cpp).
add_executable(continuation_benchmarks continuation_benchmarks.cpp)
target_link_libraries(continuation_benchmarks PRIVATE chainlab::core benchmark::benchmark)
target_compile_options(continuation_benchmarks PRIVATE ${CHAINLAB_WARNINGS})
# Basin maps of n = 3 and the probe's cost (basin_benchmarks.cpp; basin_vs_gsl.sh beside GSL).
add_executable(basin_benchmarks basin_benchmarks.cpp)
target_link_libraries(basin_benchmarks PRIVATE chainlab::core benchmark::benchmark)
target_compile_options(basin_benchmarks PRIVATE ${CHAINLAB_WARNINGS})

# Orbit continuation of n = 10 over Ω (orbit_benchmarks.cpp).
add_executable(orbit_benchmarks orbit_benchmarks.cpp)
target_link_libraries(orbit_benchmarks PRIVATE chainlab::core benchmark::benchmark)
target_compile_options(orbit_benchmarks PRIVATE ${CHAINLAB_WARNINGS})
# Long chains (n = 1e5 against W4, friction at n = 1e3 and 1e4): long_chain_bench.cpp.
add_executable(long-chain-bench long_chain_bench.cpp)
target_link_libraries(long-chain-bench PRIVATE chainlab::core)
target_compile_options(long-chain-bench PRIVATE ${CHAINLAB_WARNINGS})
