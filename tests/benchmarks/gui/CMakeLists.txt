# Frame timings of the desktop app on Qt's offscreen platform (software raster, as under Xvfb):
# the document's live step with the Box2D check, the canvas paint, the plot refresh and the
# whole frame, for a worst case, a 20-link arm with 10 obstacles; and a frame of playback of
# Example 2.9 planned with N = 10^6 intervals (the decimated plots and canvas path).
add_executable(frame_benchmarks frame_benchmarks.cpp)
target_link_libraries(frame_benchmarks PRIVATE redlab_widgets benchmark::benchmark)
target_include_directories(frame_benchmarks PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)

add_test(NAME frame_benchmarks_smoke COMMAND frame_benchmarks --benchmark_min_time=0.001)
set_tests_properties(frame_benchmarks_smoke PROPERTIES LABELS benchmark TIMEOUT 120
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
