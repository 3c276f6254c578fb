# Runs the real redundancy-cli binary and checks its exit code and output, because CTest's
# PASS_REGULAR_EXPRESSION alone would ignore the exit code.
#   cmake -DCLI=<binary> -DARGS="<arguments>" -DEXPECTED_EXIT=<code> -DEXPECTED_OUTPUT=<regex>
#         -P expect_exit_code.cmake
separate_arguments(cli_args UNIX_COMMAND "${ARGS}")
execute_process(COMMAND "${CLI}" ${cli_args}
  RESULT_VARIABLE exit_code OUTPUT_VARIABLE output ERROR_VARIABLE error_output)
if(NOT exit_code STREQUAL EXPECTED_EXIT)
  message(FATAL_ERROR "exit code ${exit_code}, expected ${EXPECTED_EXIT}\n${output}${error_output}")
endif()
if(NOT "${output}${error_output}" MATCHES "${EXPECTED_OUTPUT}")
  message(FATAL_ERROR "output does not match '${EXPECTED_OUTPUT}':\n${output}${error_output}")
endif()
