#include "redlab/motion/trajectory.h"
#include "redlab/methods/method_description.h"
#include "redlab/motion/path_gain_stability.h"
#include "redlab/text/number_format.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "kinematics/kinematics_detail.h"
#include "kinematics/segment_distance.h"
#include "methods/redundancy_problem_detail.h"

namespace redlab {

namespace {

void requireFinite(bool ok, const char* field) {
  if (!ok)
    throw std::invalid_argument(std::string(field) + " must be finite numbers");
}

// J_e q-dot into a history column, as plain loops over the column-major entries: for two or
// three rows and a few joints even Eigen's fixed-row product into a Ref costs several times
// the arithmetic, and a run forms it at every step.
void achievedVelocity(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& jointRates,
                      Eigen::Ref<Eigen::VectorXd> column) {
  const Eigen::Index m = jacobian.rows();
  const double* entries = jacobian.data();
  for (Eigen::Index r = 0; r < m; ++r) {
    double sum = 0.0;
    for (Eigen::Index j = 0; j < jacobian.cols(); ++j)
      sum += entries[j * m + r] * jointRates[j];
    column[r] = sum;
  }
}

// Column c of a history record := values (one entry per row). A plain copy: Eigen's
// dynamic-size column assignment costs more than the two or three doubles it moves, and the
// loop stores five such columns per step.
void storeColumn(TrajectoryHistory::Rows record, int c, const Eigen::VectorXd& values) {
  std::copy_n(values.data(), record.rows(), &record.coeffRef(0, c));
}

// sns's saturated joints as bits of the history (the arm has at most kMaxArmJoints = 32).
std::uint32_t saturatedJointBits(const Resolution& resolution) {
  std::uint32_t bits = 0;
  for (int joint : resolution.saturatedJoints)
    if (joint >= 0 && joint < 32)
      bits |= 1u << joint;
  return bits;
}

std::uint32_t activeTaskBits(const RateStep& step) {
  std::uint32_t bits = 0;
  for (std::size_t i = 0; i < step.blocks.size() && i < 32; ++i)
    if (step.blocks[i].activeRows() > 0)
      bits |= 1u << i;
  return bits;
}

// A path other than a line as step 3 sees it: v = x-dot_d(t) + K_p (x_d(t) - f(q)).
struct PathTracking {
  const PathReference& reference;
  double gain;
  // x_d(t), x-dot_d(t) and the planned rate for the position x at time t.
  void plan(double t, const Eigen::Ref<const Eigen::Vector2d>& x, Eigen::Vector2d& desired,
            Eigen::VectorXd& planned) const {
    Eigen::Vector2d velocity;
    reference.evaluate(t, desired, velocity);
    planned = velocity + gain * (desired - x);
  }
};

// One classical RK4 step of q-dot = g(t, q); g is the problem's method. Along a line the
// planned x-dot_k is held over the interval (Eq. 2.69 has no time of its own); along another
// path each stage plans from its own time t_k + h and its own posture. A failure in an
// intermediate stage falls back to the Euler step, which is already known to be good.
void integrateRungeKutta4(const RedundancyProblem& problem, const Environment& environment,
                          VelocityResolver& resolver, RateStep& stage,
                          const Eigen::VectorXd& planned, const PathTracking* path, double t,
                          double dt, const Eigen::VectorXd& k1, Eigen::VectorXd& q) {
  Eigen::VectorXd stagePlanned = planned;
  Eigen::VectorXd stageX;
  Eigen::Vector2d desired;
  auto rate = [&](double h, const Eigen::VectorXd& at, Eigen::VectorXd& out) {
    if (!at.allFinite())
      return false;
    if (path) {
      forwardKinematics(problem.model, at, problem.space, stageX);
      path->plan(t + h, stageX.head<2>(), desired, stagePlanned);
    }
    resolveRates(problem, environment, resolver, at, stagePlanned, stage);
    if (!stage.resolution.ok())
      return false;
    out = stage.resolution.jointRates;
    return true;
  };
  Eigen::VectorXd k2, k3, k4;
  const bool good = rate(0.5 * dt, q + 0.5 * dt * k1, k2) &&
                    rate(0.5 * dt, q + 0.5 * dt * k2, k3) && rate(dt, q + dt * k3, k4);
  if (good)
    q += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  else
    q += dt * k1;
}

// Why the posture q_{k+1} ends the run (empty while it is finite and within
// kDivergedJointMagnitude): the path's unstable gain when that is the cause, else the first
// joint at fault.
std::string divergence(const ArmModel& model, const TrajectoryPlan& plan,
                       const Eigen::VectorXd& q) {
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const bool finite = std::isfinite(q[i]);
    if (finite && std::abs(q[i]) <= kDivergedJointMagnitude)
      continue;
    if (std::string gain = pathGainProblem(plan); !gain.empty())
      return gain;
    const std::string joint = "q" + std::to_string(i + 1);
    if (!finite)
      return joint + " is not a finite number";
    const bool revolute = model.joints[static_cast<std::size_t>(i)].type == JointType::Revolute;
    return "|" + joint + "| = " + formatNumber(std::abs(q[i])) + (revolute ? " rad" : " m") +
           " passed the bound " + formatNumber(kDivergedJointMagnitude);
  }
  return {};
}

}  // namespace

TrajectoryHistory::TrajectoryHistory(int n, int m, int steps, bool recordsSaturation)
    : n_(n),
      m_(m),
      recordsSaturation_(recordsSaturation),
      block_(valuesPerStep(n, m, recordsSaturation), steps) {}

std::vector<std::string> TrajectoryHistory::activeTaskNames(int k) const {
  if (k < 0 || k >= steps())
    throw std::out_of_range("trajectory step " + std::to_string(k) + " is outside 0.." +
                            std::to_string(steps() - 1));
  std::vector<std::string> names;
  const std::uint32_t bits = activeTaskBits(k);
  for (std::size_t i = 0; i < taskNames.size() && i < 32; ++i)
    if (bits & (1u << i))
      names.push_back(taskNames[i]);
  return names;
}

void SaturationTally::add(const TrajectoryHistory& history, int k) {
  if (!history.recordsSaturation())
    return;
  saturatedSteps.resize(static_cast<std::size_t>(history.dof()), 0);
  const double scale = history.taskScale(k);
  minTaskScale = std::min(minTaskScale, scale);
  scaledSteps += scale < 1.0 ? 1 : 0;
  const std::uint32_t bits = history.saturatedJointBits(k);
  for (std::size_t i = 0; i < saturatedSteps.size() && i < 32; ++i)
    saturatedSteps[i] += (bits & (1u << i)) != 0 ? 1 : 0;
}

SaturationTally tallySaturation(const TrajectoryHistory& history) {
  SaturationTally tally;
  for (int k = 0; k < history.steps(); ++k)
    tally.add(history, k);
  return tally;
}

TrajectorySample TrajectoryResult::sample(int k) const {
  if (k < 0 || k >= size())
    throw std::out_of_range("trajectory sample " + std::to_string(k) + " is outside 0.." +
                            std::to_string(size() - 1));
  const TrajectoryHistory& h = history;
  TrajectorySample s;
  s.time = h.time(k);
  s.q = h.q().col(k);
  s.jointRates = h.jointRates().col(k);
  s.x = h.x().col(k);
  s.plannedVelocity = h.plannedVelocity().col(k);
  s.achievedVelocity = h.achievedVelocity().col(k);
  s.pathDeviation = h.pathDeviation(k);
  s.activeTasks = h.activeTaskNames(k);
  s.singularValues = h.singularValues().col(k);
  s.status = h.status(k);
  s.taskScale = h.taskScale(k);
  const std::uint32_t saturated = h.saturatedJointBits(k);
  for (int i = 0; i < h.dof() && i < 32; ++i)
    if (saturated & (1u << i))
      s.saturatedJoints.push_back(i);
  return s;
}

namespace {

// The path-specific half of checkPlan(), once the sizes are known to fit.
void checkPathPlan(const RedundancyProblem& problem, const TrajectoryPlan& plan) {
  if (problem.space != TaskSpace::Position)
    throw std::invalid_argument(
        "path: a polyline or circle needs the position task (m = 2); a pose task has no path "
        "for its orientation");
  if (!std::isfinite(plan.pathGain) || plan.pathGain <= 0.0 || plan.pathGain > kMaxPathGain)
    throw std::invalid_argument("trajectory.path_gain must be a number > 0 and at most 1e6 (1/s)");
  const std::string modelProblem = validateArmModel(problem.model);
  if (!modelProblem.empty())
    throw std::invalid_argument(modelProblem);
  const Eigen::Vector2d start =
      forwardKinematics(problem.model, plan.initialPosture, TaskSpace::Position).head<2>();
  if (const auto issue = findPathIssue(plan.path, start, plan.intervals))
    throw std::invalid_argument(issue->field + ": " + issue->problem);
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
  const bool line = plan.path.type == PathType::Line;
  if (!std::isfinite(plan.deceleration) || plan.deceleration <= 0.0 ||
      (line && plan.deceleration > plan.intervals))
    throw std::invalid_argument("deceleration alpha must be a number > 0 and at most N = " +
                                std::to_string(plan.intervals) +
                                " (a larger alpha overshoots the target and diverges)");
  if (!line)
    checkPathPlan(problem, plan);
  if (!std::isfinite(plan.reachTolerance) || plan.reachTolerance < 0.0)
    throw std::invalid_argument("reach tolerance must be a number >= 0");
}

namespace {

std::string gigabytes(std::size_t bytes) {
  std::ostringstream text;
  text.precision(3);
  text << static_cast<double>(bytes) / static_cast<double>(std::size_t{1} << 30) << " GiB";
  return text.str();
}

}  // namespace

void beginRecordedStep(VelocityResolver& resolver, const ArmModel& model,
                       const TrajectoryHistory& history, int k) {
  if (k < 0 || k >= history.steps())
    throw std::out_of_range("trajectory step " + std::to_string(k) + " is outside 0.." +
                            std::to_string(history.steps() - 1));
  if (!methodInfo(resolver.settings().method).usesJointLimits)
    return;
  // The run's own dt; a history of one instant has none, as in `rates`.
  const double dt = history.steps() > 1 ? history.time(1) - history.time(0) : 0.0;
  resolver.restartSteps();
  if (k > 0)
    resolver.beginStep(model, history.q().col(k - 1), dt);
  resolver.beginStep(model, history.q().col(k), dt);
}

bool recordsSaturation(const RedundancyProblem& problem) {
  return methodInfo(problem.settings.method).reports(MethodDiagnostic::Saturation);
}

void checkHistoryBudget(const RedundancyProblem& problem, const TrajectoryPlan& plan,
                        const Environment& environment, std::size_t budgetBytes) {
  const int n = problem.model.dof();
  const int m = taskDimension(problem.space);
  const long long steps = static_cast<long long>(plan.intervals) + 1;
  const std::size_t bytes = TrajectoryHistory::bytesFor(n, m, steps, recordsSaturation(problem));
  if (budgetBytes == 0 || bytes <= budgetBytes)
    return;
  std::ostringstream message;
  message << "a run of N = " << plan.intervals << " intervals with n = " << n << " joints and "
          << environment.obstacles().size() << " obstacles would keep " << gigabytes(bytes)
          << " of history, over the budget of " << gigabytes(budgetBytes)
          << ": lower trajectory.intervals";
  throw std::invalid_argument(message.str());
}

TrajectoryResult runTrajectory(const RedundancyProblem& problem, const TrajectoryPlan& plan,
                               const Environment& environment,
                               const TrajectoryRecording& recording) {
  checkPlan(problem, plan);
  const std::string modelProblem = validateArmModel(problem.model);
  if (!modelProblem.empty())
    throw std::invalid_argument(modelProblem);
  if (recording.keepEveryStep)
    checkHistoryBudget(problem, plan, environment, recording.historyBudgetBytes);

  ResolverSettings settings = problem.settings;
  settings.computeSingularValues = true;  // the history records sigma_i at every step
  VelocityResolver resolver(settings);
  RateStep step;
  RateStep stage;  // workspace of the intermediate RK4 evaluations

  const ArmModel& model = problem.model;
  const int n = model.dof();
  const int m = taskDimension(problem.space);
  const int N = plan.intervals;
  const double dt = plan.period / N;
  const bool keep = recording.keepEveryStep;

  TrajectoryResult result;
  result.history = TrajectoryHistory(n, m, keep ? N + 1 : 1, recordsSaturation(problem));
  TrajectoryHistory& h = result.history;
  for (const auto& task : problem.tasks)
    h.taskNames.push_back(task->name());
  // Hands the finished column to the observer; false when it cancels the run.
  const auto recorded = [&](int c, int index) {
    result.recordedSteps = index + 1;
    return !recording.onStep || recording.onStep(h, c, index);
  };

  Eigen::VectorXd q = plan.initialPosture;
  Eigen::VectorXd x(m);
  Eigen::VectorXd planned(m);
  forwardKinematics(model, q, problem.space, x);
  const Eigen::Vector2d start = x.head<2>();
  // A path other than a line plans from x_d(t) (trajectory_path.h); a line keeps Eq. 2.69.
  std::optional<PathReference> reference;
  if (plan.path.type != PathType::Line)
    reference.emplace(plan.path, start, plan.period);
  std::optional<PathTracking> tracking;
  if (reference)
    tracking.emplace(PathTracking{*reference, plan.pathGain});
  const Eigen::Vector2d goal =
      reference ? reference->end() : Eigen::Vector2d(plan.target.head<2>());
  result.goal = goal;
  Eigen::Vector2d desired;

  int c = 0;  // the column being written: k - 1, or 0 when streaming
  bool stopped = false;
  for (int k = 1; k <= N; ++k) {
    c = keep ? k - 1 : 0;
    const double t = (k - 1) * dt;
    // Step 6 of the previous interval, and J_e for step 4 from the same walk along the chain.
    detail::endEffectorJacobianAndPose(model, q, problem.space, step.jacobian, x);
    if (tracking)
      tracking->plan(t, x.head<2>(), desired, planned);  // step 3 along a path
    else
      planned = plan.deceleration * (plan.target - x) / ((N + 1 - k) * dt);  // step 3, Eq. 2.69
    resolver.beginStep(model, q, dt);  // wln's weights and the sns box, once per step
    detail::resolveRatesWithJacobian(problem, environment, resolver, q, planned, step);  // step 4
    const Resolution& r = step.resolution;
    h.setTime(c, t);
    storeColumn(h.q(), c, q);
    storeColumn(h.x(), c, x);
    storeColumn(h.plannedVelocity(), c, planned);
    h.setPathDeviation(c, tracking ? (x.head<2>() - desired).norm()
                                   : detail::distanceToSegment(x.head<2>(), start, goal));
    // A solver that rejected its input reports no singular values; the column gets zeros.
    if (r.singularValues.size() == h.singularValues().rows())
      storeColumn(h.singularValues(), c, r.singularValues);
    else
      h.singularValues().col(c).setZero();
    h.setActiveTaskBits(c, activeTaskBits(step));
    h.setStatus(c, r.status);
    // With RK4 the step's record is its first stage, the one the Euler fallback uses too.
    h.setSaturation(c, r.taskScale, saturatedJointBits(r));
    if (!r.ok()) {
      // The failed step has no rates; its column records where and why the run stopped.
      h.jointRates().col(c).setZero();
      h.achievedVelocity().col(c).setZero();
      recorded(c, k - 1);
      result.failed = true;
      std::ostringstream message;
      message << "step " << k << " (t = " << t << " s): " << r.message;
      result.message = message.str();
      stopped = true;
      break;
    }
    storeColumn(h.jointRates(), c, r.jointRates);
    achievedVelocity(step.jacobian, r.jointRates, h.achievedVelocity().col(c));
    if (!recorded(c, k - 1)) {
      result.cancelled = true;
      result.message = "cancelled at step " + std::to_string(k) + " of " + std::to_string(N + 1);
      stopped = true;
      break;
    }
    // Step 5.
    if (plan.integrator == Integrator::Euler) {
      q += r.jointRates * dt;  // Eq. 2.71
    } else {
      integrateRungeKutta4(problem, environment, resolver, stage, planned,
                           tracking ? &*tracking : nullptr, t, dt, r.jointRates, q);
    }
    if (const std::string cause = divergence(model, plan, q); !cause.empty()) {
      // Legal but extreme parameters (an unstable K_p dt, a singular posture under pinv) can
      // make the rates blow up; stop with the history up to the last good posture instead of
      // integrating on into numbers no report can print.
      result.failed = true;
      result.diverged = true;
      result.message = "diverged at step " + std::to_string(k) + ": " + cause;
      stopped = true;
      break;
    }
  }

  if (!stopped) {
    // Step 6 for k = N: the posture q_{N+1} the run ends in.
    c = keep ? N : 0;
    forwardKinematics(model, q, problem.space, x);
    h.setTime(c, plan.period);
    h.q().col(c) = q;
    h.x().col(c) = x;
    h.setPathDeviation(c, reference ? (x.head<2>() - reference->position(plan.period)).norm()
                                    : detail::distanceToSegment(x.head<2>(), start, goal));
    // Nothing is planned or resolved at the last instant.
    h.jointRates().col(c).setZero();
    h.plannedVelocity().col(c).setZero();
    h.achievedVelocity().col(c).setZero();
    h.setActiveTaskBits(c, 0u);
    h.setStatus(c, SolveStatus::Ok);
    h.setSaturation(c, 1.0, 0u);
    endEffectorJacobian(model, q, problem.space, step.jacobian);
    h.singularValues().col(c) = step.jacobian.jacobiSvd().singularValues();
    recorded(c, N);  // the run is over; a cancel here changes nothing
  }
  if (keep)
    h.truncate(result.recordedSteps);
  result.residual = (h.x().col(h.steps() - 1).head<2>() - goal).norm();
  const bool complete = !result.failed && !result.cancelled;
  result.reachedTarget = complete && result.residual <= plan.reachTolerance;
  if (complete && !result.reachedTarget) {
    std::ostringstream message;
    message << "the end-effector did not reach the target: residual " << result.residual
            << " m after " << N << " steps";
    result.message = message.str();
  }
  return result;
}

}  // namespace redlab
