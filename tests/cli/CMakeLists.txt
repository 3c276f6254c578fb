# Tests of redundancy-cli: the commands through runCli(), and a few runs of the real binary.
add_executable(cli_tests
  bad_input_corpus_test.cpp
  check_command_test.cpp
  cli_commands_test.cpp
  examples_command_test.cpp
  parsing_rules_test.cpp
  rates_bad_input_test.cpp
  rates_book_examples_test.cpp
  run_bad_input_test.cpp
  run_command_test.cpp
  run_path_test.cpp
  run_closed_path_test.cpp
  run_report_agreement_test.cpp
  scenario_reader_limits_test.cpp
  beyond_methods_test.cpp
  run_saturation_report_test.cpp
  rates_flag_rule_test.cpp
  parameter_flags_test.cpp
  lesson_command_test.cpp
  golden_output_test.cpp
  session_agreement_test.cpp
  output_file_test.cpp
  long_run_test.cpp
  edge_output_test.cpp
  run_cycles_message_test.cpp
  run_live_section_test.cpp
)
target_link_libraries(cli_tests PRIVATE redlab_cli redlab_test_support nlohmann_json::nlohmann_json
  GTest::gtest_main)
target_precompile_headers(cli_tests PRIVATE ${redlab_test_pch})
redlab_unity(cli_tests)
# The golden test finds its command list and records in the source tree, and writes the
# checkout's path as <root>; its helpers are file-local, so it stays out of the unity batches.
set_source_files_properties(golden_output_test.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON
  COMPILE_DEFINITIONS "REDLAB_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60)
# Signals, kill -9 and two runs at once need the real binary (cli_process.h); the tests that
# start it are told its path, and stay out of the unity batches for that definition.
add_dependencies(cli_tests redundancy-cli)
set_source_files_properties(output_file_test.cpp long_run_test.cpp PROPERTIES
  SKIP_UNITY_BUILD_INCLUSION ON
  COMPILE_DEFINITIONS "REDLAB_CLI_BINARY=\"$<TARGET_FILE:redundancy-cli>\"")

function(add_cli_binary_test name expected_exit expected_output arguments)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} "-DCLI=$<TARGET_FILE:redundancy-cli>" "-DARGS=${arguments}"
            "-DEXPECTED_EXIT=${expected_exit}" "-DEXPECTED_OUTPUT=${expected_output}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_code.cmake)
endfunction()

add_cli_binary_test(cli_binary.example_2_2_pinv 0 "q1-dot =  0\\.4466 m/s"
  "rates --arm PRR --q 0.25,0.2618,1.0472 --xdot 0.5,0 --method pinv")
add_cli_binary_test(cli_binary.bad_input_exits_2 2 "--q: expected 3 values"
  "rates --arm PRR --q 0.25,0.2 --xdot 0.5,0")
add_cli_binary_test(cli_binary.rowrank_at_singular_posture_exits_3 3 "rowrank failed at this posture"
  "rates --q 0.25,pi/2,0 --xdot 0.5,0 --method rowrank")
add_cli_binary_test(cli_binary.run_example_2_6 0 "q1 = 0\\.2830 m, q2 = 0\\.2040 rad, q3 = 0\\.0979 rad"
  "run example-2.6")
add_cli_binary_test(cli_binary.run_unknown_scenario_exits_2 2 "no such scenario; looked in"
  "run no-such-scenario")
