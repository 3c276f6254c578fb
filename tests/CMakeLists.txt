include(GoogleTest)

# Shared sample arms and helpers for every test program.
add_library(redlab_test_support INTERFACE)
target_include_directories(redlab_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(redlab_test_support INTERFACE redlab::core GTest::gtest)

add_executable(core_tests
  core/book_examples_test.cpp
  core/position_examples_test.cpp
  core/kinematics_test.cpp
  core/jacobian_analysis_test.cpp
  core/solvers/pseudo_inverse_test.cpp
  core/solvers/row_rank_pseudo_inverse_test.cpp
  core/solvers/null_space_projection_test.cpp
  core/solvers/augmented_jacobian_test.cpp
  core/solvers/damped_least_squares_test.cpp
  core/solvers/configuration_control_test.cpp
  core/solvers/velocity_resolver_test.cpp
  core/solvers/task_priority_test.cpp
  core/solvers/singularity_robust_priority_test.cpp
  core/solvers/weighted_least_norm_test.cpp
  core/solvers/selectively_damped_test.cpp
  core/solvers/saturation_in_null_space_test.cpp
  core/solvers/beyond_resolver_test.cpp
  core/solvers/beyond_two_row_path_test.cpp
  core/tasks/joint_limit_weight_test.cpp
  core/tasks/task_block_test.cpp
  core/tasks/orientation_task_test.cpp
  core/tasks/joint_position_task_test.cpp
  core/tasks/obstacle_task_test.cpp
  core/tasks/joint_limit_recovery_test.cpp
  core/costs_test.cpp
  core/scenario_test.cpp
  core/collision_check_test.cpp
  core/live_step_test.cpp
  core/comparison_test.cpp
  core/obstacle_motion_test.cpp
  core/self_motion_test.cpp
  core/method_description_test.cpp
  core/method_matrices_test.cpp
  core/sdls_direction_damping_test.cpp
  core/number_format_test.cpp
  core/manipulability_test.cpp
  core/integrator_names_test.cpp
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
  core/session/path_editing_test.cpp
  core/session/run_summary_scale_test.cpp
  core/trajectory_recording_test.cpp
  core/trajectory_saturation_test.cpp
  core/trajectory_path_test.cpp
  core/scenario_path_test.cpp
  core/workspace_map_test.cpp
)
target_link_libraries(core_tests PRIVATE redlab_test_support GTest::gtest_main)
# Every test file parses GoogleTest and Eigen; parsing them once per program instead of once
# per file takes minutes off a clean build (CI builds the tests twice: gcc, then clang + ASan).
set(redlab_test_pch <gtest/gtest.h> <Eigen/Core> <Eigen/Dense> <string> <vector>)
target_precompile_headers(core_tests PRIVATE ${redlab_test_pch})
redlab_unity(core_tests)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)

# Replaces the global operator new to count allocations, so it is a program of its own.
add_executable(no_allocation_test core/no_allocation_test.cpp)
target_link_libraries(no_allocation_test PRIVATE redlab_test_support GTest::gtest_main)
gtest_discover_tests(no_allocation_test DISCOVERY_TIMEOUT 60)

add_subdirectory(cli)

if(REDLAB_BUILD_GUI)
  add_subdirectory(widgets)
endif()

if(REDLAB_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
