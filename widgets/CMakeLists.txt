# The Qt widgets of the desktop app: the scene document (the one owner of the scene), the arm
# canvas, the panels, the plots and the example browser. app/ composes them into a window.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)

add_library(redlab_widgets STATIC
  document/scenario_library.cpp
  document/scene_document.cpp
  plots/plot_series.cpp
  plots/plot_panel.cpp
  plots/plot_export.cpp
  plots/plot_style.cpp
  panels/example_browser.cpp
  canvas/arm_canvas.cpp
  canvas/arm_canvas_banner.cpp
  canvas/arm_canvas_gestures.cpp
  canvas/arm_canvas_menus.cpp
  canvas/canvas_gestures.cpp
  canvas/canvas_handles.cpp
  canvas/path_handles.cpp
  canvas/canvas_painter.cpp
  canvas/canvas_arm_painting.cpp
  canvas/canvas_layout.cpp
  canvas/canvas_legend.cpp
  canvas/canvas_rate_painting.cpp
  canvas/canvas_highlight_painting.cpp
  canvas/canvas_scene_painting.cpp
  canvas/canvas_path_painting.cpp
  canvas/canvas_path_cache.cpp
  canvas/label_placement.cpp
  canvas/joint_size.cpp
  controls/joint_gauge.cpp
  controls/number_list.cpp
  controls/number_field.cpp
  panels/svd_panel.cpp
  panels/matrix_inspector.cpp
  panels/matrix_text_view.cpp
  panels/lesson_panel.cpp
  panels/exercise_box.cpp
  panels/solver_panel.cpp
  panels/run_controls.cpp
  panels/status_readout.cpp
  controls/status_label.cpp
  controls/run_summary_text.cpp
  panels/compare_panel.cpp
  panels/self_motion_panel.cpp
  panels/arm_editor_panel.cpp
  canvas/workspace_overlay.cpp
  document/scene_undo.cpp
  document/scene_files.cpp
  document/recent_files.cpp
  ${PROJECT_SOURCE_DIR}/resources/scenarios.qrc
)
redlab_unity(redlab_widgets)
target_include_directories(redlab_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(redlab_widgets PUBLIC redlab::core Qt5::Widgets Qt5::PrintSupport
  QCustomPlot::QCustomPlot)
