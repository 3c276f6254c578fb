#pragma once
/// \file
/// Obstacle avoidance for the links of a planar arm (Sec. 2.4.2, Eq. 2.99-2.110).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "redlab/environment/environment.h"
#include "redlab/kinematics/arm_model.h"
#include "redlab/methods/tasks/additional_task.h"

namespace redlab {

/// The critical point of one link with respect to one obstacle (Eq. 2.99-2.104).
struct CriticalPoint {
  int link{0};
  double projection{0.0};  ///< alpha_i of Eq. 2.100 before clamping.
  double alongLink{0.0};   ///< The alpha_i used: clamped to the link, or as is (the rule).
  Eigen::Vector2d point{Eigen::Vector2d::Zero()};       ///< x_ci (Eq. 2.101)
  double distance{0.0};                                 ///< d_ci (Eq. 2.102)
  Eigen::Vector2d direction{Eigen::Vector2d::UnitX()};  ///< u_i = (x_ci - x_o)/d_ci (Eq. 2.103)
  bool active{false};                                   ///< d_ci < r_o: the task row is on.
};

/// Where the critical point may lie when the projection alpha_i of Eq. 2.100 falls outside
/// the link (before its start or past its end).
enum class CriticalPointRule {
  /// Clamp alpha_i to [0, link length]: d_ci is the true distance from the obstacle centre to
  /// the link segment. The default, and what a physical link needs.
  ClampToLink,
  /// Use alpha_i as it is, i.e. treat the link as an infinite line, as Eq. 2.100-2.101 are
  /// written. Example 2.9's printed posture comes from this rule (docs/errata.md).
  InfiniteLine,
};

/// Finds the critical point of `link` (0-based) for `obstacle` at posture q. When the centre
/// lies exactly on the link the direction is the link's left normal, so the task still pushes
/// the link off the obstacle.
CriticalPoint criticalPoint(const ArmModel& model, const Eigen::VectorXd& q, int link,
                            const Obstacle& obstacle,
                            CriticalPointRule rule = CriticalPointRule::ClampToLink);

/// Smallest distance from any link segment to any obstacle's surface of influence, d - r_o (m),
/// over the critical points of every link (ClampToLink); +infinity without obstacles.
double obstacleClearance(const ArmModel& model, const Eigen::VectorXd& q,
                         const std::vector<Obstacle>& obstacles);

/// The obstacle avoidance task: one row per (obstacle, link) pair of the environment's
/// obstacles, in obstacle-major order,
/// with J_ci = -u_i^T J_xci (Eq. 2.109-2.110), z-dot^d = -u_i^T x-dot_o so that
/// z-dot = -u^T (J_xc q-dot - x-dot_o) = 0 (Eq. 2.106-2.108), and weight `weight` while the
/// pair is active (d_ci < r_o), 0 otherwise. For Example 2.9 (one obstacle, only link 2
/// guarded) the rows of links 1 and 3 stay zero, as in Eq. 2.119. The block lists its active
/// rows (TaskBlock::listsRows); under ClampToLink, an environment that brings a broad phase
/// (broad_phase.h) has only the pairs it names measured, which leaves the same rows.
class ObstacleAvoidanceTask final : public AdditionalTask {
 public:
  /// `recoveryGain` k_r >= 0 (1/s) adds k_r (r_o - d_i) to the desired rate of separation of
  /// each active pair, so a link that is already inside the surface of influence (an obstacle
  /// dropped onto it) is pushed back out instead of only held where it is. 0, the default, is
  /// the book's task (Eq. 2.106-2.108), which only stops the approach.
  /// The obstacles themselves are not parameters: evaluate() reads them from its Environment,
  /// so one task object serves while they move. Throws std::invalid_argument for a weight that
  /// is not > 0 or a gain that is negative.
  explicit ObstacleAvoidanceTask(double weight,
                                 CriticalPointRule rule = CriticalPointRule::ClampToLink,
                                 double recoveryGain = 0.0);
  std::string name() const override { return "obstacles"; }
  int rowCount(const ArmModel& model, const Environment& environment) const override;
  /// Throws std::invalid_argument (checkObstacles) for an obstacle that is not finite.
  void evaluate(const ArmModel& model, const Eigen::VectorXd& q, const Environment& environment,
                TaskBlock& block) const override;

  double weight() const { return weight_; }
  CriticalPointRule rule() const { return rule_; }
  double recoveryGain() const { return recoveryGain_; }
  /// Critical points of every guarded (obstacle, link) pair at q, in row order.
  std::vector<CriticalPoint> criticalPoints(const ArmModel& model, const Eigen::VectorXd& q,
                                            const Environment& environment) const;

 private:
  double weight_;
  CriticalPointRule rule_;
  double recoveryGain_;
};

}  // namespace redlab
