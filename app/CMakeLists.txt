add_executable(chainlab-cli
  cli/main.cpp
  cli/cli_common.cpp
  cli/run_commands.cpp
)
target_link_libraries(chainlab-cli PRIVATE chainlab::core)
target_compile_options(chainlab-cli PRIVATE ${CHAINLAB_WARNINGS})
target_compile_definitions(chainlab-cli PRIVATE CHAINLAB_VERSION="${PROJECT_VERSION}")
