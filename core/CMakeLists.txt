# The Qt-free core: arm model, kinematics, velocity solvers, additional tasks, costs. Static, also
# when installed for other projects (cmake/install.cmake says why).
add_library(redlab_core STATIC
  src/kinematics/arm_model.cpp
  src/kinematics/arm_reach.cpp
  src/kinematics/jacobian_analysis.cpp
  src/kinematics/kinematics.cpp
  src/kinematics/manipulability.cpp
  src/kinematics/self_motion.cpp
  src/kinematics/workspace_map.cpp
  src/lesson/answer_expressions.cpp
  src/lesson/exercise_catalogue.cpp
  src/lesson/exercise_check.cpp
  src/methods/costs.cpp
  src/methods/jacobian_insight.cpp
  src/methods/method_description.cpp
  src/methods/task_description.cpp
  src/methods/method_matrices.cpp
  src/methods/redundancy_problem.cpp
  src/methods/velocity_resolver.cpp
  src/methods/solvers/augmented_jacobian.cpp
  src/methods/solvers/configuration_control.cpp
  src/methods/solvers/damped_least_squares.cpp
  src/methods/solvers/null_space_projection.cpp
  src/methods/solvers/pseudo_inverse.cpp
  src/methods/solvers/row_rank_pseudo_inverse.cpp
  src/methods/solvers/saturation_in_null_space.cpp
  src/methods/solvers/selectively_damped.cpp
  src/methods/solvers/singularity_robust_priority.cpp
  src/methods/solvers/solver_support.cpp
  src/methods/solvers/svd_inverse.cpp
  src/methods/solvers/task_priority.cpp
  src/methods/solvers/weighted_least_norm.cpp
  src/methods/tasks/additional_task.cpp
  src/methods/tasks/joint_limit_task.cpp
  src/methods/tasks/obstacle_task.cpp
  src/methods/tasks/task_block.cpp
  src/environment/broad_phase.cpp
  src/environment/collision_check.cpp
  src/environment/environment.cpp
  src/environment/obstacle_motion.cpp
  src/motion/comparison.cpp
  src/motion/integrator_names.cpp
  src/motion/live_step.cpp
  src/motion/path_gain_stability.cpp
  src/motion/path_simplification.cpp
  src/motion/run_report.cpp
  src/motion/run_summary.cpp
  src/motion/series_decimation.cpp
  src/motion/trajectory.cpp
  src/motion/trajectory_csv.cpp
  src/motion/trajectory_path.cpp
  src/scenario/executable_path.cpp
  src/scenario/scenario.cpp
  src/scenario/scenario_copy.cpp
  src/scenario/scenario_json.cpp
  src/scenario/scenario_read_arm.cpp
  src/scenario/scenario_read_checks.cpp
  src/scenario/scenario_read_method.cpp
  src/scenario/scenario_read_path.cpp
  src/scenario/scenario_read_tasks.cpp
  src/scenario/scenario_read_lesson.cpp
  src/scenario/scenario_read_live.cpp
  src/scenario/lesson.cpp
  src/scenario/scenario_reader.cpp
  src/scenario/scenario_group.cpp
  src/lesson/lesson_figures.cpp
  src/scenario/scenario_writer.cpp
  src/text/matrix_text.cpp
  src/text/message_text.cpp
  src/text/number_format.cpp
  src/text/number_parsing.cpp
  src/text/printable_text.cpp
  src/session/arm_editing.cpp
  src/session/lab_defaults.cpp
  src/session/lab_session.cpp
  src/session/lab_session_clock.cpp
  src/session/lab_session_planning.cpp
  src/session/lab_session_rates.cpp
  src/session/compare_arms.cpp
  src/session/lab_session_status.cpp
  src/session/lesson_state.cpp
  src/session/live_trace.cpp
  src/session/plan_job.cpp
  src/session/planned_run.cpp
  src/session/scene_edit.cpp
  src/session/scene_editor.cpp
  src/session/stuck_watch.cpp
)
add_library(redlab::core ALIAS redlab_core)
target_include_directories(redlab_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Box2D, muparser and the JSON parser stay behind the core's headers (collision_check.h,
# exercise_check.h, scenario.h). A static library hands its private libraries on to whoever links
# it; the JSON parser is only headers, so the installed core does not ask a consumer for it.
target_link_libraries(redlab_core
  PUBLIC Eigen3::Eigen
  PRIVATE box2d::box2d muparser::muparser $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
# Installed as libredlab-core.a and imported as RedundancyLab::core.
set_target_properties(redlab_core PROPERTIES POSITION_INDEPENDENT_CODE ON
                                             OUTPUT_NAME redlab-core EXPORT_NAME core)
# Scenario files are found by name: an installed program looks in the data directory beside its
# bin/ (relative, so that a moved prefix still works), a program in the build tree in the
# source tree's resources/; REDLAB_SCENARIOS adds directories (scenario.h).
file(RELATIVE_PATH redlab_installed_scenarios "${CMAKE_INSTALL_FULL_BINDIR}"
     "${CMAKE_INSTALL_FULL_DATADIR}/redundancy-lab/scenarios")
target_compile_definitions(redlab_core PRIVATE
  REDLAB_INSTALLED_SCENARIO_DIR="${redlab_installed_scenarios}"
  REDLAB_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/resources/scenarios"
  REDLAB_BUILD_DIR="${PROJECT_BINARY_DIR}")
redlab_unity(redlab_core)
redlab_fuzz_coverage(redlab_core)
