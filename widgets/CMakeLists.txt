# The Qt widgets of the desktop app: the scene document (the one owner of the scene), the arm
# canvas, the panels, the plots and the example browser. app/ composes them into a window.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)

add_library(redlab_widgets STATIC
  scenario_library.cpp
  scene_document.cpp
  plot_series.cpp
  plot_panel.cpp
  plot_style.cpp
  series_decimation.cpp
  example_browser.cpp
  arm_canvas.cpp
  canvas_handles.cpp
  path_handles.cpp
  canvas_painter.cpp
  canvas_path_painting.cpp
  canvas_path_cache.cpp
  label_placement.cpp
  joint_gauge.cpp
  number_list.cpp
  number_field.cpp
  jacobian_insight.cpp
  matrix_text.cpp
  svd_panel.cpp
  matrix_inspector.cpp
  solver_panel.cpp
  run_controls.cpp
  status_readout.cpp
  status_label.cpp
  compare_panel.cpp
  self_motion_panel.cpp
  arm_editor_panel.cpp
  workspace_overlay.cpp
  scene_undo.cpp
  scene_files.cpp
  recent_files.cpp
  ${PROJECT_SOURCE_DIR}/resources/scenarios.qrc
)
redlab_unity(redlab_widgets)
target_include_directories(redlab_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(redlab_widgets PUBLIC redlab::core Qt5::Widgets Qt5::PrintSupport
  QCustomPlot::QCustomPlot)
