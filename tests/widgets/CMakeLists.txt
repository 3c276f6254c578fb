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
)
target_link_libraries(widget_tests PRIVATE redlab_app_gui redlab_widgets Qt5::Test GTest::gtest)
target_precompile_headers(widget_tests PRIVATE ${redlab_test_pch} <QtWidgets>)
gtest_discover_tests(widget_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
