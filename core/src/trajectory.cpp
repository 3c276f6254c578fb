#include "redlab/trajectory.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace redlab {

namespace {

// Distance of point p from the segment a -> b (the planned straight-line path).
double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double lengthSquared = ab.squaredNorm();
  const double t =
      lengthSquared > 0.0 ? std::clamp((p - a).dot(ab) / lengthSquared, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

void requireFinite(bool ok, const char* field) {
  if (!ok)
    throw std::invalid_argument(std::string(field) + " must be finite numbers");
}

}  // namespace

void checkPlan(const RedundancyProblem& problem, const TrajectoryPlan& plan) {
  const int n = problem.model.dof();
  const int m = taskDimension(problem.space);
  if (plan.initialPosture.size() != n)
    throw std::invalid_argument("initial posture needs " + std::to_string(n) + " values, got " +
                                std::to_string(plan.initialPosture.size()));
  if (plan.target.size() != m)
    throw std::invalid_argument("target needs " + std::to_string(m) + " values, got " +
                                std::to_string(plan.target.size()));
  requireFinite(plan.initialPosture.allFinite(), "initial posture");
  requireFinite(plan.target.allFinite(), "target");
  if (!std::isfinite(plan.period) || plan.period <= 0.0)
    throw std::invalid_argument("period T must be a number > 0");
  if (plan.intervals <= 0)
    throw std::invalid_argument("intervals N must be > 0");
  if (!std::isfinite(plan.deceleration) || plan.deceleration <= 0.0)
    throw std::invalid_argument("deceleration alpha must be a number > 0");
  if (!std::isfinite(plan.reachTolerance) || plan.reachTolerance < 0.0)
    throw std::invalid_argument("reach tolerance must be a number >= 0");
}

TrajectoryResult runTrajectory(const RedundancyProblem& problem, const TrajectoryPlan& plan) {
  checkPlan(problem, plan);
  const std::string modelProblem = validateArmModel(problem.model);
  if (!modelProblem.empty())
    throw std::invalid_argument(modelProblem);

  ResolverSettings settings = problem.settings;
  settings.computeSingularValues = true;  // the history records sigma_i at every step
  VelocityResolver resolver(settings);
  RateStep step;
  RateStep stage;  // workspace of the intermediate RK4 evaluations

  const int n = problem.model.dof();
  const int N = plan.intervals;
  const double dt = plan.period / N;
  Eigen::VectorXd q = plan.initialPosture;
  const Eigen::Vector2d start = forwardKinematics(problem.model, q, problem.space).head<2>();
  const Eigen::Vector2d goal = plan.target.head<2>();

  TrajectoryResult result;
  result.samples.reserve(static_cast<std::size_t>(N) + 1);
  for (int k = 1; k <= N; ++k) {
    TrajectorySample sample;
    sample.time = (k - 1) * dt;
    sample.q = q;
    sample.x = forwardKinematics(problem.model, q, problem.space);
    sample.pathDeviation = distanceToSegment(sample.x.head<2>(), start, goal);
    // Step 3, Eq. 2.69.
    sample.plannedVelocity = plan.deceleration * (plan.target - sample.x) / ((N + 1 - k) * dt);
    // Step 4.
    resolveRates(problem, resolver, q, sample.plannedVelocity, step);
    const Resolution& r = step.resolution;
    sample.status = r.status;
    sample.singularValues = r.singularValues;
    sample.activeTasks = activeTaskNames(step);
    sample.taskWeights = step.extra.weights;
    if (!r.ok()) {
      sample.jointRates = Eigen::VectorXd::Zero(n);
      sample.achievedVelocity = Eigen::VectorXd::Zero(sample.x.size());
      result.samples.push_back(std::move(sample));
      result.failed = true;
      std::ostringstream message;
      message << "step " << k << " (t = " << (k - 1) * dt << " s): " << r.message;
      result.message = message.str();
      break;
    }
    sample.jointRates = r.jointRates;
    sample.achievedVelocity = step.jacobian * r.jointRates;
    // Step 5.
    if (plan.integrator == Integrator::Euler) {
      q += r.jointRates * dt;  // Eq. 2.71
    } else {
      // RK4 of q-dot = g(q) with the planned x-dot_k fixed over the interval. A failure in an
      // intermediate stage falls back to the Euler step, which is already known to be good.
      auto rate = [&](const Eigen::VectorXd& at, Eigen::VectorXd& out) {
        resolveRates(problem, resolver, at, sample.plannedVelocity, stage);
        if (!stage.resolution.ok())
          return false;
        out = stage.resolution.jointRates;
        return true;
      };
      const Eigen::VectorXd k1 = r.jointRates;
      Eigen::VectorXd k2, k3, k4;
      if (rate(q + 0.5 * dt * k1, k2) && rate(q + 0.5 * dt * k2, k3) && rate(q + dt * k3, k4))
        q += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      else
        q += dt * k1;
    }
    result.samples.push_back(std::move(sample));
  }

  if (!result.failed) {
    // Step 6 for k = N: the posture q_{N+1} the run ends in.
    TrajectorySample final;
    final.time = plan.period;
    final.q = q;
    final.x = forwardKinematics(problem.model, q, problem.space);
    final.pathDeviation = distanceToSegment(final.x.head<2>(), start, goal);
    final.jointRates = Eigen::VectorXd::Zero(n);
    final.plannedVelocity = Eigen::VectorXd::Zero(final.x.size());
    final.achievedVelocity = Eigen::VectorXd::Zero(final.x.size());
    endEffectorJacobian(problem.model, q, problem.space, step.jacobian);
    final.singularValues = step.jacobian.jacobiSvd().singularValues();
    result.samples.push_back(std::move(final));
  }
  result.residual = (result.last().x.head<2>() - goal).norm();
  result.reachedTarget = !result.failed && result.residual <= plan.reachTolerance;
  if (!result.failed && !result.reachedTarget) {
    std::ostringstream message;
    message << "the end-effector did not reach the target: residual " << result.residual
            << " m after " << N << " steps";
    result.message = message.str();
  }
  return result;
}

}  // namespace redlab
