# The public headers that moved into sub-folders in 0.2.0, old path then new path (under
# include/). The install writes a forwarding header at each old path, so that a program written
# for 0.1 keeps compiling, with a warning that names the new path (cmake/install.cmake).
set(REDLAB_MOVED_HEADERS
  redlab/arm_model.h redlab/kinematics/arm_model.h
  redlab/collision_check.h redlab/environment/collision_check.h
  redlab/comparison.h redlab/motion/comparison.h
  redlab/costs.h redlab/methods/costs.h
  redlab/environment.h redlab/environment/environment.h
  redlab/integrator_names.h redlab/motion/integrator_names.h
  redlab/jacobian_analysis.h redlab/kinematics/jacobian_analysis.h
  redlab/kinematics.h redlab/kinematics/kinematics.h
  redlab/live_step.h redlab/motion/live_step.h
  redlab/manipulability.h redlab/kinematics/manipulability.h
  redlab/message_text.h redlab/text/message_text.h
  redlab/method_description.h redlab/methods/method_description.h
  redlab/method_matrices.h redlab/methods/method_matrices.h
  redlab/number_format.h redlab/text/number_format.h
  redlab/obstacle_motion.h redlab/environment/obstacle_motion.h
  redlab/path_simplification.h redlab/motion/path_simplification.h
  redlab/redundancy_problem.h redlab/methods/redundancy_problem.h
  redlab/scenario.h redlab/scenario/scenario.h
  redlab/self_motion.h redlab/kinematics/self_motion.h
  redlab/solvers/augmented_jacobian.h redlab/methods/solvers/augmented_jacobian.h
  redlab/solvers/configuration_control.h redlab/methods/solvers/configuration_control.h
  redlab/solvers/damped_least_squares.h redlab/methods/solvers/damped_least_squares.h
  redlab/solvers/null_space_projection.h redlab/methods/solvers/null_space_projection.h
  redlab/solvers/pseudo_inverse.h redlab/methods/solvers/pseudo_inverse.h
  redlab/solvers/row_rank_pseudo_inverse.h redlab/methods/solvers/row_rank_pseudo_inverse.h
  redlab/solvers/saturation_in_null_space.h redlab/methods/solvers/saturation_in_null_space.h
  redlab/solvers/selectively_damped.h redlab/methods/solvers/selectively_damped.h
  redlab/solvers/singularity_robust_priority.h redlab/methods/solvers/singularity_robust_priority.h
  redlab/solvers/svd_inverse.h redlab/methods/solvers/svd_inverse.h
  redlab/solvers/task_priority.h redlab/methods/solvers/task_priority.h
  redlab/solvers/velocity_solution.h redlab/methods/solvers/velocity_solution.h
  redlab/solvers/weighted_least_norm.h redlab/methods/solvers/weighted_least_norm.h
  redlab/tasks/additional_task.h redlab/methods/tasks/additional_task.h
  redlab/tasks/joint_limit_task.h redlab/methods/tasks/joint_limit_task.h
  redlab/tasks/obstacle_task.h redlab/methods/tasks/obstacle_task.h
  redlab/tasks/task_block.h redlab/methods/tasks/task_block.h
  redlab/trajectory.h redlab/motion/trajectory.h
  redlab/trajectory_csv.h redlab/motion/trajectory_csv.h
  redlab/trajectory_history.h redlab/motion/trajectory_history.h
  redlab/trajectory_path.h redlab/motion/trajectory_path.h
  redlab/velocity_resolver.h redlab/methods/velocity_resolver.h
  redlab/workspace_map.h redlab/kinematics/workspace_map.h
)
