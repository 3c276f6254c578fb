#include "redlab/velocity_resolver.h"

#include <cmath>
#include <stdexcept>

#include "solvers/solver_support.h"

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

  // Validate everything before changing anything, so a bad value leaves the old settings:
  // the constructors throw exactly where setOptions() would.
  DampedLeastSquaresSolver{dls};
  NullSpaceProjectionSolver{nullSpace};
  ConfigurationControlSolver{config};
  dls_.setOptions(dls);
  nullSpace_.setOptions(nullSpace);
  config_.setOptions(config);
  pinv_.setOptions(pinv);
  rowRank_.setOptions(rowRank);
  augmented_.setOptions(augmented);
  settings_ = settings;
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

Resolution VelocityResolver::resolve(const Eigen::MatrixXd& jacobian,
                                     const Eigen::VectorXd& taskRate, const TaskBlock& extra,
                                     const Eigen::VectorXd& secondary) {
  Resolution out;
  resolve(jacobian, taskRate, extra, secondary, out);
  return out;
}

}  // namespace redlab
