#include "redlab/motion/live_step.h"

#include <cmath>
#include <stdexcept>

#include "redlab/kinematics/kinematics.h"

namespace redlab {
namespace {

void requirePositive(double value, const char* field) {
  if (!std::isfinite(value) || value <= 0.0)
    throw std::invalid_argument(std::string("live step: ") + field +
                                " must be a finite number > 0");
}

// Scales v down so that its norm is at most limit.
template <typename Vector>
void limitNorm(Vector&& v, double limit) {
  const double norm = v.norm();
  if (norm > limit)
    v *= limit / norm;
}

constexpr int kMaxHalvings = 8;

}  // namespace

void checkLiveStepOptions(const LiveStepOptions& options) {
  requirePositive(options.timeStep, "timeStep");
  requirePositive(options.gain, "gain");
  requirePositive(options.maxSpeed, "maxSpeed");
  requirePositive(options.maxAngularSpeed, "maxAngularSpeed");
  requirePositive(options.maxJointRate, "maxJointRate");
}

void liveStep(const RedundancyProblem& problem, const Environment& environment,
              VelocityResolver& resolver, const LiveStepOptions& options,
              const Eigen::VectorXd& target, Eigen::VectorXd& q, LiveStepResult& result,
              int heldJoint) {
  const int m = taskDimension(problem.space);
  if (target.size() != m)
    throw std::invalid_argument("live step: the target needs " + std::to_string(m) +
                                " entries, it has " + std::to_string(target.size()));
  checkPosture(problem.model, q);

  forwardKinematics(problem.model, q, problem.space, result.x);
  result.error = target - result.x;
  result.plannedVelocity = options.gain * result.error;
  limitNorm(result.plannedVelocity.head<2>(), options.maxSpeed);
  if (m == 3 && std::abs(result.plannedVelocity[2]) > options.maxAngularSpeed)
    result.plannedVelocity[2] = std::copysign(options.maxAngularSpeed, result.plannedVelocity[2]);

  // wln's weights and the sns box come from the frame's start posture, as in a run.
  if (methodInfo(resolver.settings().method).usesJointLimits)
    resolver.beginStep(problem.model, q, options.timeStep);
  resolveRatesHolding(problem, environment, resolver, q, result.plannedVelocity, heldJoint,
                      result.rates);
  const Resolution& resolution = result.rates.resolution;
  result.status = resolution.status;
  result.message = resolution.message;
  result.rateScale = 1.0;
  if (!resolution.ok()) {
    result.jointRates.setZero(q.size());
    return;
  }
  if (!resolution.jointRates.allFinite()) {
    result.status = SolveStatus::InvalidInput;
    result.message = "the method returned joint rates that are not finite numbers";
    result.jointRates.setZero(q.size());
    return;
  }
  result.jointRates = resolution.jointRates;
  const double largest = result.jointRates.cwiseAbs().maxCoeff();
  if (largest <= options.maxJointRate) {
    q.noalias() += options.timeStep * result.jointRates;
    return;
  }
  // Rates this large mean J_e is close to singular, where an undamped method's answer is
  // dominated by the near-null direction: scaled to the limit it overshoots, and the next
  // frame throws the arm back (the jitter a pseudo-inverse shows in front of an unreachable
  // target). Accept the limited step only where it brings the end-effector closer, halving it
  // a few times if needed; otherwise hold the posture this frame.
  result.rateScale = options.maxJointRate / largest;
  const double errorBefore = result.error.norm();
  for (int attempt = 0; attempt < kMaxHalvings; ++attempt, result.rateScale *= 0.5) {
    result.trial = q + (options.timeStep * result.rateScale) * resolution.jointRates;
    forwardKinematics(problem.model, result.trial, problem.space, result.trialX);
    if ((target - result.trialX).norm() < errorBefore) {
      result.jointRates = result.rateScale * resolution.jointRates;
      q = result.trial;
      return;
    }
  }
  result.rateScale = 0.0;
  result.jointRates.setZero();
}

}  // namespace redlab
