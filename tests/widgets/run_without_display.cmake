# Runs PROGRAM with ARGS as from a terminal without a display (DISPLAY, WAYLAND_DISPLAY and
# QT_QPA_PLATFORM unset) and checks its exit code against EXPECTED_EXIT and its output (stdout
# and stderr together) against the regular expression EXPECTED_OUTPUT.
separate_arguments(arguments UNIX_COMMAND "${ARGS}")
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY --unset=QT_QPA_PLATFORM
          ${PROGRAM} ${arguments}
  RESULT_VARIABLE exit_code
  OUTPUT_VARIABLE output
  ERROR_VARIABLE output
  TIMEOUT 30)
if(NOT exit_code STREQUAL "${EXPECTED_EXIT}")
  message(FATAL_ERROR "${PROGRAM} ${ARGS}: exit ${exit_code}, expected ${EXPECTED_EXIT}\n${output}")
endif()
if(NOT output MATCHES "${EXPECTED_OUTPUT}")
  message(FATAL_ERROR "${PROGRAM} ${ARGS}: output does not match \"${EXPECTED_OUTPUT}\":\n${output}")
endif()
