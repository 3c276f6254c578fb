# Widget tests: real widgets on Qt's offscreen platform, driven with QTest mouse events and
# checked through the scene document.
add_executable(widget_tests
  widget_test_main.cpp
  document/scene_document_test.cpp
  plots/plot_panel_test.cpp
  panels/insight_test.cpp
  panels/example_browser_test.cpp
  app/main_window_test.cpp
  panels/compare_test.cpp
  canvas/moving_obstacles_test.cpp
  panels/self_motion_test.cpp
  document/files_test.cpp
  app/shortcuts_test.cpp
  canvas/canvas_handles_test.cpp
  app/quit_and_help_test.cpp
  panels/run_controls_test.cpp
  canvas/canvas_legend_test.cpp
  canvas/canvas_messages_test.cpp
  app/projector_layout_test.cpp
  app/background_planning_test.cpp
  plots/decimation_test.cpp
  app/command_line_test.cpp
  panels/arm_editor_test.cpp
  canvas/path_editing_test.cpp
  canvas/workspace_view_test.cpp
  canvas/canvas_layout_test.cpp
  canvas/canvas_gestures_test.cpp
  panels/beyond_inspector_test.cpp
  panels/solver_formula_test.cpp
  panels/compare_scenes_test.cpp
  controls/number_field_test.cpp
  controls/run_summary_text_test.cpp
  panels/lesson_panel_test.cpp
  app/plan_from_current_test.cpp
  panels/recovery_gain_field_test.cpp
  canvas/tip_press_test.cpp
  panels/arm_editor_presets_test.cpp
  panels/example_filter_test.cpp
  panels/status_soi_test.cpp
  app/path_menu_test.cpp
  app/hover_line_test.cpp
  canvas/label_clearance_test.cpp
  plots/plot_export_test.cpp
  app/replace_question_test.cpp
  document/example_copy_test.cpp
  document/file_messages_test.cpp
  app/first_start_fit_test.cpp
  app/restored_layout_test.cpp
  app/keyboard_map_test.cpp
  app/presenter_test.cpp
)
target_link_libraries(widget_tests PRIVATE redlab_app_gui redlab_widgets redlab_test_support Qt5::Test
  GTest::gtest)
# The fixtures and drag helpers beside this file, for the tests in its sub-folders.
target_include_directories(widget_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_precompile_headers(widget_tests PRIVATE ${redlab_test_pch} <QtWidgets>)
redlab_unity(widget_tests)
# A widget test that waits for a dialog nobody answers would hang CI: a minute fails it instead.
# The FirstStart tests measure a window manager's frame: they run under Xvfb and openbox
# (first_start_frame.sh, below), not offscreen.
gtest_discover_tests(widget_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-FirstStart.*"
  PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 60)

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

# The first start under a real window manager (Xvfb and openbox): the window's frame, title bar
# included, fits the screen; an offscreen window has no frame to measure. Skipped where Xvfb,
# openbox or the X11 utilities are not installed (scripts/lab test installs them).
foreach(screen 1280x800:1 1024x700:1 2560x1600:2)
  string(REPLACE ":" ";" parts ${screen})
  list(GET parts 0 size)
  list(GET parts 1 scale)
  add_test(NAME first_start_frame_fits_${size}_scale${scale}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/first_start_frame.sh $<TARGET_FILE:redundancy-lab>
            ${size} ${scale})
  set_tests_properties(first_start_frame_fits_${size}_scale${scale} PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 60)
endforeach()
add_test(NAME first_start_widget_tests_under_a_window_manager
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/first_start_frame.sh $<TARGET_FILE:redundancy-lab>
          1280x800 1 $<TARGET_FILE:widget_tests>)
set_tests_properties(first_start_widget_tests_under_a_window_manager PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 120)
