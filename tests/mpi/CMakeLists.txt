# chainlab-cli under mpirun (2 ranks, oversubscribed: CI has 2 cores) against the same command
# in one process, and shards merged against the whole; the outputs compared byte for byte.
add_executable(mpi_cli_tests mpi_cli_test.cpp)
target_link_libraries(mpi_cli_tests PRIVATE chainlab::core GTest::gtest_main
                                            nlohmann_json::nlohmann_json)
target_include_directories(mpi_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_options(mpi_cli_tests PRIVATE ${CHAINLAB_WARNINGS})
target_compile_definitions(mpi_cli_tests PRIVATE CHAINLAB_CLI="$<TARGET_FILE:chainlab-cli>"
  CHAINLAB_MPIEXEC="${MPIEXEC_EXECUTABLE}")
chainlab_needs_program(mpi_cli_tests chainlab-cli)
gtest_discover_tests(mpi_cli_tests PROPERTIES LABELS "cli;mpi" DISCOVERY_TIMEOUT 60)
