#pragma once
/// \file
/// Cost functions Phi(q) for gradient projection in the null space (Eq. 2.21, 2.85-2.89).

#include <functional>
#include <string>

#include <Eigen/Core>

namespace redlab {

/// A differentiable scalar cost of the posture.
class CostFunction {
 public:
  virtual ~CostFunction() = default;
  virtual std::string name() const = 0;
  virtual double value(const Eigen::VectorXd& q) const = 0;
  /// Writes grad Phi(q) (n entries) into `gradient`.
  virtual void gradient(const Eigen::VectorXd& q, Eigen::VectorXd& gradient) const = 0;
};

/// v = -gain * grad Phi(q) (Eq. 2.21), written into `secondary`.
void gradientProjectionVector(const CostFunction& cost, const Eigen::VectorXd& q, double gain,
                              Eigen::VectorXd& secondary);

/// The joint-range description the joint-limit costs share: centres q_c, ranges Delta q and the
/// diagonal of K (Eq. 2.89). A joint with K_ii = 0 does not take part.
struct JointRangeWeights {
  Eigen::VectorXd centre{};  ///< q_c
  Eigen::VectorXd range{};   ///< Delta q, every entry > 0
  Eigen::VectorXd gain{};    ///< diag(K); empty means all ones (Eq. 2.85 and 2.88)
};

/// Phi = sum_i [K_ii (q_i - q_ci) / Delta q_i]^2 (Eq. 2.85, weighted as in Eq. 2.89).
class QuadraticJointRangeCost final : public CostFunction {
 public:
  explicit QuadraticJointRangeCost(JointRangeWeights weights);
  std::string name() const override { return "quadratic joint range"; }
  double value(const Eigen::VectorXd& q) const override;
  void gradient(const Eigen::VectorXd& q, Eigen::VectorXd& gradient) const override;

 private:
  JointRangeWeights weights_;
};

/// Phi = || K (q - q_c) / Delta q ||_p (Eq. 2.88-2.89), p >= 1; p = 6 approximates the
/// infinity norm of Eq. 2.86. Its gradient is (y_i / Phi)^(p-1) sgn(y_i) K_ii / Delta q_i with
/// y = K (q - q_c) / Delta q. Where |y_i| is not differentiable (y_i = 0 while Phi = 0, or
/// p = 1) the one-sided derivative |K_ii| / Delta q_i of the branch q_i >= q_ci is used, as
/// Eq. 2.93 does. For p = 2 and one active joint this is Example 2.8 (Eq. 2.91-2.93).
class PNormJointRangeCost final : public CostFunction {
 public:
  PNormJointRangeCost(JointRangeWeights weights, double p = 6.0);
  std::string name() const override { return "p-norm joint range"; }
  double value(const Eigen::VectorXd& q) const override;
  void gradient(const Eigen::VectorXd& q, Eigen::VectorXd& gradient) const override;
  double p() const { return p_; }

 private:
  JointRangeWeights weights_;
  double p_;
};

/// Wraps any callable pair as a CostFunction, for costs a user writes in a few lines.
class LambdaCost final : public CostFunction {
 public:
  using Value = std::function<double(const Eigen::VectorXd&)>;
  using Gradient = std::function<void(const Eigen::VectorXd&, Eigen::VectorXd&)>;
  LambdaCost(std::string name, Value value, Gradient gradient);
  std::string name() const override { return name_; }
  double value(const Eigen::VectorXd& q) const override { return value_(q); }
  void gradient(const Eigen::VectorXd& q, Eigen::VectorXd& g) const override { gradient_(q, g); }

 private:
  std::string name_;
  Value value_;
  Gradient gradient_;
};

}  // namespace redlab
