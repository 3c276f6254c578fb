# Widget tests: real widgets on Qt's offscreen platform, driven with QTest mouse events and
# checked through the scene document.
add_executable(widget_tests
  widget_test_main.cpp
  scene_document_test.cpp
  plot_panel_test.cpp
  insight_test.cpp
  example_browser_test.cpp
  main_window_test.cpp
  compare_test.cpp
  moving_obstacles_test.cpp
  self_motion_test.cpp
  files_test.cpp
  shortcuts_test.cpp
  canvas_handles_test.cpp
  quit_and_help_test.cpp
  run_controls_test.cpp
  canvas_legend_test.cpp
  canvas_messages_test.cpp
  projector_layout_test.cpp
  background_planning_test.cpp
  decimation_test.cpp
  command_line_test.cpp
  arm_editor_test.cpp
  path_editing_test.cpp
  workspace_view_test.cpp
  beyond_inspector_test.cpp
  solver_formula_test.cpp
  compare_scenes_test.cpp
)
target_link_libraries(widget_tests PRIVATE redlab_app_gui redlab_widgets Qt5::Test GTest::gtest)
target_precompile_headers(widget_tests PRIVATE ${redlab_test_pch} <QtWidgets>)
redlab_unity(widget_tests)
gtest_discover_tests(widget_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# redundancy-lab answers --help and a mistyped option in a terminal without a display (where
# QApplication would abort) and opens no window for them.
add_test(NAME redundancy_lab_help_without_display
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:redundancy-lab> -DARGS=--help
          -DEXPECTED_EXIT=0 "-DEXPECTED_OUTPUT=Usage: [^\n]*redundancy-lab \\[options\\] scenario"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_without_display.cmake)
add_test(NAME redundancy_lab_bad_option_without_display
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:redundancy-lab> -DARGS=--no-such-option
          -DEXPECTED_EXIT=2 "-DEXPECTED_OUTPUT=^redundancy-lab: [^\n]*no-such-option[^\n]*\n$"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_without_display.cmake)
