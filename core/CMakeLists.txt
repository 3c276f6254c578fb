# The Qt-free core: arm model, kinematics, velocity solvers, additional tasks, costs. Static, also
# when installed for other projects (cmake/install.cmake says why).
add_library(redlab_core STATIC
  src/arm_model.cpp
  src/executable_path.cpp
  src/environment.cpp
  src/kinematics.cpp
  src/jacobian_analysis.cpp
  src/costs.cpp
  src/velocity_resolver.cpp
  src/method_description.cpp
  src/method_matrices.cpp
  src/number_format.cpp
  src/message_text.cpp
  src/manipulability.cpp
  src/integrator_names.cpp
  src/redundancy_problem.cpp
  src/trajectory.cpp
  src/trajectory_csv.cpp
  src/trajectory_path.cpp
  src/path_simplification.cpp
  src/workspace_map.cpp
  src/live_step.cpp
  src/comparison.cpp
  src/obstacle_motion.cpp
  src/self_motion.cpp
  src/scenario.cpp
  src/scenario_json.cpp
  src/scenario_reader.cpp
  src/scenario_writer.cpp
  src/collision_check.cpp
  src/session/arm_editing.cpp
  src/session/lab_defaults.cpp
  src/session/lab_session.cpp
  src/session/lab_session_compare.cpp
  src/session/lab_session_status.cpp
  src/session/live_trace.cpp
  src/session/plan_job.cpp
  src/session/scene_edit.cpp
  src/session/scene_editor.cpp
  src/solvers/solver_support.cpp
  src/solvers/pseudo_inverse.cpp
  src/solvers/row_rank_pseudo_inverse.cpp
  src/solvers/null_space_projection.cpp
  src/solvers/augmented_jacobian.cpp
  src/solvers/damped_least_squares.cpp
  src/solvers/configuration_control.cpp
  src/solvers/svd_inverse.cpp
  src/solvers/task_priority.cpp
  src/solvers/singularity_robust_priority.cpp
  src/solvers/weighted_least_norm.cpp
  src/solvers/selectively_damped.cpp
  src/solvers/saturation_in_null_space.cpp
  src/tasks/task_block.cpp
  src/tasks/additional_task.cpp
  src/tasks/joint_limit_task.cpp
  src/tasks/obstacle_task.cpp
)
add_library(redlab::core ALIAS redlab_core)
target_include_directories(redlab_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Box2D and the JSON parser stay behind the core's headers (collision_check.h, scenario.h). A
# static library hands its private libraries on to whoever links it; the JSON parser is only
# headers, so the installed core does not ask a consumer for it.
target_link_libraries(redlab_core
  PUBLIC Eigen3::Eigen
  PRIVATE box2d::box2d $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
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
