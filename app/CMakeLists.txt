# Command-line front end: a library with the commands (tested directly) and a thin main.
add_library(redlab_cli STATIC
  cli/argument_check.cpp
  cli/check_command.cpp
  cli/cli_app.cpp
  cli/examples_command.cpp
  cli/exercises_command.cpp
  cli/extra_task_option.cpp
  cli/fd_output_buffer.cpp
  cli/json_numbers.cpp
  cli/json_text.cpp
  cli/json_report.cpp
  cli/lesson_command.cpp
  cli/list_parsing.cpp
  cli/message_text.cpp
  cli/method_matrices.cpp
  cli/methods_command.cpp
  cli/number_parsing.cpp
  cli/output_file.cpp
  cli/parameter_flags.cpp
  cli/printable_output.cpp
  cli/rate_units.cpp
  cli/rates_command.cpp
  cli/rates_outcome.cpp
  cli/rates_request.cpp
  cli/run_command.cpp
  cli/run_context.cpp
  cli/run_csv_output.cpp
  cli/run_json_report.cpp
  cli/run_outcome.cpp
  cli/run_progress.cpp
  cli/run_text_report.cpp
  cli/scenario_argument.cpp
  cli/stop_signals.cpp
  cli/text_report.cpp
)
target_include_directories(redlab_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(redlab_cli PUBLIC redlab::core PRIVATE nlohmann_json::nlohmann_json CLI11::CLI11)
redlab_unity(redlab_cli)
redlab_fuzz_coverage(redlab_cli)

add_executable(redundancy-cli cli_main.cpp)
target_link_libraries(redundancy-cli PRIVATE redlab_cli)

if(REDLAB_BUILD_GUI)
  # The desktop app: the main window in a library (the widget tests open it too) and main().
  set(CMAKE_AUTOMOC ON)
  add_library(redlab_app_gui STATIC
    gui/field_focus.cpp
    gui/file_actions.cpp
    gui/help_texts.cpp
    gui/hover_line.cpp
    gui/keyboard_map.cpp
    gui/main_menus.cpp
    gui/main_menus_path.cpp
    gui/main_window.cpp
    gui/main_window_lesson.cpp
    gui/presentation_mode.cpp
    gui/screen_fit.cpp
    gui/window_messages.cpp
    gui/window_settings.cpp
  )
  target_include_directories(redlab_app_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/gui)
  # Help > About shows the project's version.
  target_compile_definitions(redlab_app_gui PRIVATE REDLAB_VERSION="${PROJECT_VERSION}")
  target_link_libraries(redlab_app_gui PUBLIC redlab_widgets)

  add_executable(redundancy-lab gui/main.cpp)
  target_link_libraries(redundancy-lab PRIVATE redlab_app_gui)
endif()
