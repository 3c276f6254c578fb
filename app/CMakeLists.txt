# Command-line front end: a library with the commands (tested directly) and a thin main.
add_library(redlab_cli STATIC
  cli/cli_app.cpp
  cli/extra_task_option.cpp
  cli/json_report.cpp
  cli/list_parsing.cpp
  cli/matrix_format.cpp
  cli/method_matrices.cpp
  cli/methods_command.cpp
  cli/number_parsing.cpp
  cli/rate_units.cpp
  cli/rates_command.cpp
  cli/rates_outcome.cpp
  cli/rates_request.cpp
  cli/text_report.cpp
)
target_include_directories(redlab_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(redlab_cli PUBLIC redlab::core PRIVATE nlohmann_json::nlohmann_json CLI11::CLI11)

add_executable(redundancy-cli cli_main.cpp)
target_link_libraries(redundancy-cli PRIVATE redlab_cli)
