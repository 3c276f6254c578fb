include(GoogleTest)

# Shared sample arms and helpers for every test program.
add_library(redlab_test_support INTERFACE)
target_include_directories(redlab_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(redlab_test_support INTERFACE redlab::core GTest::gtest)

add_executable(core_tests
  core/methods/book_examples_test.cpp
  core/motion/position_examples_test.cpp
  core/kinematics/presets_test.cpp
  core/kinematics/arm_model_test.cpp
  core/kinematics/forward_kinematics_test.cpp
  core/kinematics/end_effector_jacobian_test.cpp
  core/kinematics/point_jacobian_test.cpp
  core/kinematics/jacobian_analysis_test.cpp
  core/methods/solvers/pseudo_inverse_test.cpp
  core/methods/solvers/row_rank_pseudo_inverse_test.cpp
  core/methods/solvers/null_space_projection_test.cpp
  core/methods/solvers/augmented_jacobian_test.cpp
  core/methods/solvers/damped_least_squares_test.cpp
  core/methods/solvers/configuration_control_test.cpp
  core/methods/solvers/velocity_resolver_test.cpp
  core/methods/solvers/task_priority_test.cpp
  core/methods/solvers/singularity_robust_priority_test.cpp
  core/methods/solvers/weighted_least_norm_test.cpp
  core/methods/solvers/selectively_damped_test.cpp
  core/methods/solvers/saturation_in_null_space_test.cpp
  core/methods/solvers/beyond_resolver_test.cpp
  core/methods/solvers/beyond_two_row_path_test.cpp
  core/methods/tasks/joint_limit_weight_test.cpp
  core/methods/tasks/task_block_test.cpp
  core/methods/tasks/orientation_task_test.cpp
  core/methods/tasks/joint_position_task_test.cpp
  core/methods/tasks/obstacle_task_test.cpp
  core/methods/tasks/joint_limit_recovery_test.cpp
  core/methods/costs_test.cpp
  core/scenario/scenario_examples_test.cpp
  core/scenario/scenario_problems_test.cpp
  core/scenario/scenario_files_test.cpp
  core/scenario/scenario_round_trip_test.cpp
  core/scenario/scenario_warnings_test.cpp
  core/scenario/scenario_compare_test.cpp
  core/scenario/scenario_errors_test.cpp
  core/scenario/scenario_lesson_test.cpp
  core/lesson/lesson_figures_test.cpp
  core/scenario/shipped_lessons_test.cpp
  core/scenario/scenario_live_test.cpp
  core/scenario/scenario_file_kind_test.cpp
  core/scenario/scenario_copy_test.cpp
  core/session/live_loop_edit_test.cpp
  core/environment/collision_check_test.cpp
  core/motion/live_step_test.cpp
  core/motion/comparison_test.cpp
  core/environment/obstacle_motion_test.cpp
  core/environment/broad_phase_test.cpp
  core/environment/broad_phase_scenes_test.cpp
  core/methods/tasks/task_block_rows_test.cpp
  core/kinematics/self_motion_test.cpp
  core/methods/method_description_test.cpp
  core/methods/method_docs_test.cpp
  core/methods/task_description_test.cpp
  core/methods/task_docs_test.cpp
  core/methods/method_matrices_test.cpp
  core/methods/sdls_direction_damping_test.cpp
  core/text/number_format_test.cpp
  core/text/number_parsing_test.cpp
  core/text/matrix_text_test.cpp
  core/kinematics/manipulability_test.cpp
  core/motion/integrator_names_test.cpp
  core/session/live_test.cpp
  core/session/trajectory_playback_test.cpp
  core/session/rates_test.cpp
  core/session/compare_test.cpp
  core/session/moving_obstacles_test.cpp
  core/session/edits_test.cpp
  core/session/pose_drag_test.cpp
  core/session/live_trap_test.cpp
  core/session/plan_job_test.cpp
  core/session/arm_editing_test.cpp
  core/session/lesson_state_test.cpp
  core/session/path_editing_test.cpp
  core/session/run_summary_scale_test.cpp
  core/session/planned_run_test.cpp
  core/session/start_posture_test.cpp
  core/session/recovery_gain_test.cpp
  core/session/joint_type_change_test.cpp
  core/scenario/scenario_group_test.cpp
  core/session/cycles_and_status_test.cpp
  core/motion/cycle_rounding_test.cpp
  core/motion/circle_fit_test.cpp
  core/motion/trajectory_recording_test.cpp
  core/motion/run_report_test.cpp
  core/text/printable_text_test.cpp
  core/motion/path_gain_stability_test.cpp
  core/session/plan_gain_edits_test.cpp
  core/kinematics/limit_buffer_test.cpp
  core/scenario/scenario_buffer_test.cpp
  core/motion/trajectory_saturation_test.cpp
  core/motion/trajectory_path_test.cpp
  core/scenario/scenario_path_test.cpp
  core/scenario/scenario_locale_test.cpp
  core/kinematics/workspace_map_test.cpp
)
target_link_libraries(core_tests PRIVATE redlab_test_support GTest::gtest_main)
# method_docs_test.cpp compares docs/methods.md with the method catalogue, task_docs_test.cpp
# docs/scenario-format.md with the task catalogue.
target_compile_definitions(core_tests PRIVATE REDLAB_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
# Every test file parses GoogleTest and Eigen; parsing them once per program instead of once
# per file takes minutes off a clean build (CI builds the tests twice: gcc, then clang + ASan).
set(redlab_test_pch <gtest/gtest.h> <Eigen/Core> <Eigen/Dense> <string> <vector>)
target_precompile_headers(core_tests PRIVATE ${redlab_test_pch})
redlab_unity(core_tests)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)

# The exercise checker (core/src/lesson): answers computed from scenes and typed answers judged.
add_executable(lesson_tests
  core/lesson/jacobian_answer_test.cpp
  core/lesson/number_answer_test.cpp
  core/lesson/problem_scenes_test.cpp
  core/lesson/shipped_exercises_test.cpp
)
target_link_libraries(lesson_tests PRIVATE redlab_test_support GTest::gtest_main)
gtest_discover_tests(lesson_tests DISCOVERY_TIMEOUT 60)

# Replaces the global operator new to count allocations, so it is a program of its own.
add_executable(no_allocation_test
  core/allocation/allocation_counter.cpp
  core/allocation/warm_solve_test.cpp
  core/allocation/warm_resolve_test.cpp
  core/allocation/warm_failure_test.cpp
  core/allocation/session_frame_allocation_test.cpp
  core/allocation/broad_phase_allocation_test.cpp
)
target_link_libraries(no_allocation_test PRIVATE redlab_test_support GTest::gtest_main)
gtest_discover_tests(no_allocation_test DISCOVERY_TIMEOUT 60)

# The layers of the core as each subsystem's README states them (core/src/*/README.md).
add_test(NAME architecture.include_layers
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers.cmake)

add_subdirectory(cli)

if(REDLAB_BUILD_GUI)
  add_subdirectory(widgets)
endif()

if(REDLAB_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
