#include "redlab/methods/velocity_resolver.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "methods/solvers/solver_support.h"

namespace redlab {

VelocityResolver::VelocityResolver(ResolverSettings settings) {
  setSettings(settings);
}

void VelocityResolver::setSettings(const ResolverSettings& settings) {
  DampedLeastSquaresOptions dls;
  dls.lambda = settings.lambda;
  dls.computeSingularValues = settings.computeSingularValues;
  dls.keepMatrices = settings.keepMatrices;
  NullSpaceProjectionOptions nullSpace;
  nullSpace.lambda = settings.nullSpaceLambda;
  nullSpace.rankTolerance = settings.rankTolerance;
  nullSpace.keepMatrices = settings.keepMatrices;
  ConfigurationControlOptions config;
  config.mainWeights = settings.mainWeights;
  config.dampingWeights = settings.dampingWeights;
  config.computeSingularValues = settings.computeSingularValues;
  config.keepMatrices = settings.keepMatrices;
  PseudoInverseOptions pinv;
  pinv.rankTolerance = settings.rankTolerance;
  pinv.keepMatrices = settings.keepMatrices;
  RowRankOptions rowRank;
  rowRank.computeSingularValues = settings.computeSingularValues;
  rowRank.keepMatrices = settings.keepMatrices;
  AugmentedJacobianOptions augmented;
  augmented.computeSingularValues = settings.computeSingularValues;
  augmented.keepMatrices = settings.keepMatrices;
  TaskPriorityOptions priority;
  priority.lambda = settings.priorityLambda;
  priority.rankTolerance = settings.rankTolerance;
  priority.keepMatrices = settings.keepMatrices;
  SingularityRobustPriorityOptions srPriority;
  srPriority.lambda = settings.priorityLambda;
  srPriority.rankTolerance = settings.rankTolerance;
  srPriority.keepMatrices = settings.keepMatrices;
  WeightedLeastNormOptions wln;
  wln.rankTolerance = settings.rankTolerance;
  wln.keepMatrices = settings.keepMatrices;
  SelectivelyDampedOptions sdls;
  sdls.gammaMax = settings.gammaMax;
  sdls.rankTolerance = settings.rankTolerance;
  SaturationInNullSpaceOptions sns;
  sns.rankTolerance = settings.rankTolerance;
  sns.keepMatrices = settings.keepMatrices;
  if (settings.rateBounds.size() > 0 &&
      (!settings.rateBounds.allFinite() || (settings.rateBounds.array() <= 0.0).any()))
    throw std::invalid_argument("qdot_max of sns must hold finite numbers > 0");

  // Validate everything before changing anything, so a bad value leaves the old settings:
  // the constructors throw exactly where setOptions() would.
  DampedLeastSquaresSolver{dls};
  NullSpaceProjectionSolver{nullSpace};
  ConfigurationControlSolver{config};
  TaskPrioritySolver{priority};
  SingularityRobustPrioritySolver{srPriority};
  SelectivelyDampedSolver{sdls};
  dls_.setOptions(dls);
  nullSpace_.setOptions(nullSpace);
  config_.setOptions(config);
  pinv_.setOptions(pinv);
  rowRank_.setOptions(rowRank);
  augmented_.setOptions(augmented);
  priority_.setOptions(priority);
  srPriority_.setOptions(srPriority);
  wln_.setOptions(wln);
  sdls_.setOptions(sdls);
  sns_.setOptions(sns);
  // Another method's step state (wln's weights, the sns box) means nothing to the new one.
  if (settings.method != settings_.method)
    restartSteps();
  settings_ = settings;
}

void VelocityResolver::beginStep(const ArmModel& model, const Eigen::VectorXd& q, double timeStep) {
  const int n = model.dof();
  if (q.size() != n)
    throw std::invalid_argument("the posture has " + std::to_string(q.size()) +
                                " entries, the arm has " + std::to_string(n) + " joints");
  if (settings_.method == Method::WeightedLeastNorm) {
    computeJointLimitWeights(model, q, hasPrevious_ ? &previousMagnitude_ : nullptr, limitWeights_);
    if (limitWeights_.ok()) {
      previousMagnitude_ = limitWeights_.gradient.cwiseAbs();
      hasPrevious_ = true;
    }
  } else if (settings_.method == Method::SaturationInNullSpace) {
    if (settings_.rateBounds.size() != 0 && settings_.rateBounds.size() != n)
      throw std::invalid_argument("qdot_max has " + std::to_string(settings_.rateBounds.size()) +
                                  " entries; sns needs one per joint (" + std::to_string(n) + ")");
    // The bounds are referred to, not copied, so that a step allocates nothing once warm.
    if (settings_.rateBounds.size() != n)
      defaultRateBounds_.setConstant(n, kDefaultRateBound);
    const Eigen::VectorXd& bounds =
        settings_.rateBounds.size() == n ? settings_.rateBounds : defaultRateBounds_;
    computeRateBox(model, q, bounds, timeStep, rateLower_, rateUpper_);
  }
  hasPosture_ = true;
}

void VelocityResolver::beginStepWithWeights(const Eigen::VectorXd& weights,
                                            const Eigen::VectorXd& gradient) {
  if (weights.size() != gradient.size())
    throw std::invalid_argument("wln's weights have " + std::to_string(weights.size()) +
                                " entries, its gradient " + std::to_string(gradient.size()));
  limitWeights_ = JointLimitWeights{};
  limitWeights_.weights = weights;
  limitWeights_.gradient = gradient;
  previousMagnitude_ = gradient.cwiseAbs();
  hasPrevious_ = true;
  hasPosture_ = true;
}

void VelocityResolver::restartSteps() {
  hasPosture_ = false;
  hasPrevious_ = false;
  previousMagnitude_.resize(0);
  limitWeights_ = JointLimitWeights{};
}

namespace {

// Takes over a vector of the solver's result. Once both have the size, swapping exchanges the
// buffers instead of copying the values: the solver's result is only a workspace that its next
// solve overwrites. The first solve copies, so that the solver keeps its sized buffers and a
// single warm-up solve still leaves nothing to allocate.
void takeVector(Eigen::VectorXd& from, Eigen::VectorXd& to) {
  if (from.size() == to.size())
    to.swap(from);
  else
    to = from;
}

// Every field of VelocitySolution, named one by one so that the vectors can be swapped; a
// field added there must be handed over here too.
void takeCommon(VelocitySolution& from, Resolution& to) {
  takeVector(from.jointRates, to.jointRates);
  takeVector(from.taskError, to.taskError);
  takeVector(from.singularValues, to.singularValues);
  // Empty on success (and then not copied: a run hands over a result at every step);
  // swapping would hand over unreserved storage.
  if (!from.message.empty() || !to.message.empty())
    to.message = from.message;
  to.rank = from.rank;
  to.metSingularity = from.metSingularity;
  to.status = from.status;
}

}  // namespace

void VelocityResolver::resolve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                               const TaskBlock& extra, const Eigen::VectorXd& secondary,
                               Resolution& out) {
  out.method = settings_.method;
  out.determinant = 0.0;
  out.activeTaskRows = 0;
  out.secondaryRank = -1;
  out.secondaryRows = 0;
  out.taskScale = 1.0;
  out.saturatedJoints.clear();
  // The split of q-dot is only the null-space method's; other methods clear it (a no-op once
  // it is empty, so warmed-up solves do not allocate).
  if (settings_.method != Method::NullSpace) {
    out.particularRate.resize(0);
    out.homogeneousRate.resize(0);
  }
  switch (settings_.method) {
    case Method::PseudoInverse:
      pinv_.solve(jacobian, taskRate, pinvResult_);
      takeCommon(pinvResult_, out);
      if (settings_.keepMatrices) {
        out.inverse = pinvResult_.pseudoInverse;
        out.u = pinvResult_.u;
        out.v = pinvResult_.v;
      }
      break;
    case Method::RowRank:
      rowRank_.solve(jacobian, taskRate, rowRankResult_);
      takeCommon(rowRankResult_, out);
      if (settings_.keepMatrices)
        out.inverse = rowRankResult_.pseudoInverse;
      break;
    case Method::NullSpace: {
      const Eigen::VectorXd* v = &secondary;
      if (secondary.size() == 0) {
        zeroSecondary_.setZero(jacobian.cols());
        v = &zeroSecondary_;
      }
      nullSpace_.solve(jacobian, taskRate, *v, nullSpaceResult_);
      takeCommon(nullSpaceResult_, out);
      out.particularRate = nullSpaceResult_.particularRate;
      out.homogeneousRate = nullSpaceResult_.homogeneousRate;
      if (settings_.keepMatrices) {
        out.inverse = nullSpaceResult_.pseudoInverse;
        out.projector = nullSpaceResult_.projector;
      }
      break;
    }
    case Method::Augmented:
      augmented_.solve(jacobian, taskRate, extra, augmentedResult_);
      takeCommon(augmentedResult_, out);
      out.determinant = augmentedResult_.determinant;
      if (settings_.keepMatrices) {
        out.inverse = augmentedResult_.inverse;
        out.augmented = augmentedResult_.augmentedJacobian;
      }
      break;
    case Method::DampedLeastSquares:
      dls_.solve(jacobian, taskRate, dlsResult_);
      takeCommon(dlsResult_, out);
      if (settings_.keepMatrices)
        out.inverse = dlsResult_.dampedInverse;
      break;
    case Method::ConfigurationControl:
      config_.solve(jacobian, taskRate, extra, configResult_);
      takeCommon(configResult_, out);
      out.activeTaskRows = configResult_.activeTaskRows;
      if (settings_.keepMatrices) {
        out.normalMatrix = configResult_.normalMatrix;
        out.inverse = configResult_.normalInverse;
      }
      break;
    case Method::TaskPriority:
      priority_.solve(jacobian, taskRate, extra, priorityResult_);
      takeCommon(priorityResult_, out);
      out.secondaryRank = priorityResult_.secondaryRank;
      out.secondaryRows = priorityResult_.secondaryRows;
      if (settings_.keepMatrices) {
        out.inverse = priorityResult_.pseudoInverse;
        out.projector = priorityResult_.projector;
        out.projectedTask = priorityResult_.projectedTask;
        out.projectedInverse = priorityResult_.projectedInverse;
      }
      break;
    case Method::SingularityRobustPriority:
      srPriority_.solve(jacobian, taskRate, extra, srPriorityResult_);
      takeCommon(srPriorityResult_, out);
      out.secondaryRank = srPriorityResult_.secondaryRank;
      out.secondaryRows = srPriorityResult_.secondaryRows;
      if (settings_.keepMatrices) {
        out.inverse = srPriorityResult_.dampedInverse;
        out.projector = srPriorityResult_.projector;
        out.projectedInverse = srPriorityResult_.secondaryInverse;
      }
      break;
    case Method::WeightedLeastNorm:
      resolveWeightedLeastNorm(jacobian, taskRate, out);
      break;
    case Method::SelectivelyDamped:
      sdls_.solve(jacobian, taskRate, sdlsResult_);
      takeCommon(sdlsResult_, out);
      out.directionBounds = sdlsResult_.directionBounds;
      break;
    case Method::SaturationInNullSpace:
      resolveSaturation(jacobian, taskRate, out);
      break;
  }
  // Every method is judged on the additional task too, so methods can be compared.
  if (extra.rows() > 0) {
    // The methods that resolve the tasks have checked the block already.
    if (!methodInfo(settings_.method).usesTasks)
      checkTaskBlock(extra, static_cast<int>(jacobian.cols()));
    // The solvers' fixed-size product: a run evaluates this at every step, and for one to
    // three task rows Eigen's general kernel costs more than the product.
    detail::computeExtraError(extra, out.jointRates, out.extraError);
  } else {
    out.extraError.resize(0);
  }
}

void VelocityResolver::resolveWeightedLeastNorm(const Eigen::MatrixXd& jacobian,
                                                const Eigen::VectorXd& taskRate, Resolution& out) {
  const int n = static_cast<int>(jacobian.cols());
  if (hasPosture_ && !limitWeights_.ok()) {
    detail::checkMainTask(jacobian, taskRate);
    detail::beginSolve(wlnResult_, false);
    detail::markFailed(wlnResult_, SolveStatus::InvalidInput, limitWeights_.message.c_str(), n,
                       static_cast<int>(jacobian.rows()));
    takeCommon(wlnResult_, out);
    out.jointWeights.resize(0);
    out.limitGradient.resize(0);
    return;
  }
  static const Eigen::VectorXd kUnitWeights;
  const bool weighted = hasPosture_ && limitWeights_.weights.size() == n;
  wln_.solve(jacobian, taskRate, weighted ? limitWeights_.weights : kUnitWeights, wlnResult_);
  takeCommon(wlnResult_, out);
  out.jointWeights = wlnResult_.weights;
  if (weighted)
    out.limitGradient = limitWeights_.gradient;
  else
    out.limitGradient.setZero(n);
  if (settings_.keepMatrices)
    out.inverse = wlnResult_.weightedInverse;
}

void VelocityResolver::resolveSaturation(const Eigen::MatrixXd& jacobian,
                                         const Eigen::VectorXd& taskRate, Resolution& out) {
  const int n = static_cast<int>(jacobian.cols());
  if (!hasPosture_ || rateLower_.size() != n) {
    // No posture yet: the rate bounds alone, as `rates` uses them.
    if (settings_.rateBounds.size() == n)
      rateUpper_ = settings_.rateBounds;
    else
      rateUpper_.setConstant(n, kDefaultRateBound);
    rateLower_ = -rateUpper_;
  }
  sns_.solve(jacobian, taskRate, rateLower_, rateUpper_, snsResult_);
  takeCommon(snsResult_, out);
  out.taskScale = snsResult_.taskScale;
  out.saturatedJoints = snsResult_.saturatedJoints;
  out.rateLower = snsResult_.lower;
  out.rateUpper = snsResult_.upper;
  if (settings_.keepMatrices) {
    out.inverse = snsResult_.weightedInverse;
    out.selection = snsResult_.selection;
  }
}

Resolution VelocityResolver::resolve(const Eigen::MatrixXd& jacobian,
                                     const Eigen::VectorXd& taskRate, const TaskBlock& extra,
                                     const Eigen::VectorXd& secondary) {
  Resolution out;
  resolve(jacobian, taskRate, extra, secondary, out);
  return out;
}

}  // namespace redlab
