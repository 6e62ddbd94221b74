# Sweeps and maps: core (always), the CLI commands, and the GUI dock/plots when they are built.
add_executable(sweep_tests sweep_test.cpp shards_test.cpp)
target_link_libraries(sweep_tests PRIVATE chainlab::core GTest::gtest_main)
chainlab_unity_build(sweep_tests)
target_compile_options(sweep_tests PRIVATE ${CHAINLAB_WARNINGS})
gtest_discover_tests(sweep_tests PROPERTIES LABELS sweep DISCOVERY_TIMEOUT 60)

if(TARGET chainlab-cli)
  # The CLI end to end: a small sweep and a map written as CSV/JSON (and PNG with the GUI).
  set(cli_dir ${CMAKE_CURRENT_BINARY_DIR}/cli_out)
  file(MAKE_DIRECTORY ${cli_dir})
  add_test(NAME sweep_cli_sweep_csv
           COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen
                   $<TARGET_FILE:chainlab-cli> sweep --param a0 --values 0.3,0.5 --omega-from prediction
                   --oscillators 1,last --set run.tau_end=500 --threads 2
                   --csv ${cli_dir}/sweep.csv --json ${cli_dir}/sweep.json)
  add_test(NAME sweep_cli_bad_parameter_names_the_field
           COMMAND $<TARGET_FILE:chainlab-cli> sweep --param kappa --from 0 --to 1 --step 0.5
                   --csv ${cli_dir}/bad.csv)
  set_tests_properties(sweep_cli_bad_parameter_names_the_field PROPERTIES
                       PASS_REGULAR_EXPRESSION "--param: unknown sweep parameter")
  set_tests_properties(sweep_cli_sweep_csv PROPERTIES LABELS sweep)
  if(TARGET chainlab_sweepui)
    add_test(NAME sweep_cli_map_png
             COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen
                     $<TARGET_FILE:chainlab-cli> map --x alpha=0.5,1 --y Omega=0.3,2.07
                     --oscillators 3 --set run.tau_end=400 --csv ${cli_dir}/map.csv
                     --png ${cli_dir}/map.png)
    set_tests_properties(sweep_cli_map_png PROPERTIES LABELS sweep)
  endif()
endif()

if(TARGET chainlab_sweepui)
  add_executable(sweep_ui_tests sweep_ui_test.cpp)
  target_link_libraries(sweep_ui_tests PRIVATE chainlab_sweepui Qt6::Test)
  target_compile_options(sweep_ui_tests PRIVATE ${CHAINLAB_WARNINGS})
  chainlab_use_qt_pch(sweep_ui_tests)
  set_target_properties(sweep_ui_tests PROPERTIES AUTOMOC ON)
  add_test(NAME sweep_ui_tests COMMAND sweep_ui_tests)
  set_tests_properties(sweep_ui_tests PROPERTIES LABELS "sweep;ui"
                       ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endif()
