#pragma once
/// \file
/// Every change a user can make to a scene, as a value. A front end builds one and hands it to
/// LabSession::apply(), the one entry point that validates it and applies it whole or not at
/// all. Each edit names itself (editName) for the undo menu, so nothing has to guess what
/// changed by comparing two scenes.

#include <optional>
#include <string>
#include <variant>

#include <Eigen/Core>

#include "redlab/kinematics/arm_model.h"
#include "redlab/scenario/scenario.h"
#include "redlab/session/session_types.h"

namespace redlab {

namespace edit {

/// Replaces the scene (a file or an example).
struct LoadScene {
  Scenario scenario{};
};
/// Moves the target's position part; an orientation entry, if any, is kept. In trajectory
/// mode it is the scene's planned x^d (the scenario's target, which a saved file keeps); in
/// live and rates modes the live target only, which the sandbox follows.
struct MoveTarget {
  Eigen::Vector2d position{Eigen::Vector2d::Zero()};
};
/// Turns the target's orientation entry; the target of the mode, as MoveTarget.
struct TurnTarget {
  double phi{0.0};
};
/// Rates mode: the desired end-effector velocity (position part; m/s).
struct SetTaskRate {
  Eigen::Vector2d velocity{Eigen::Vector2d::Zero()};
};
/// Sets the live posture (typed values, the self-motion slider); drops a planned trajectory.
/// The scene's start posture stays: only StartFromLivePosture moves it.
struct SetPosture {
  Eigen::VectorXd q{};
};
/// A pose drag: sets one joint (0-based) of the live posture, clamped to its limits so that a
/// drag stops at them; drops a planned trajectory, as SetPosture does.
struct SetJointValue {
  int joint{0};
  double value{0.0};
};
struct MoveObstacle {
  int index{0};
  Eigen::Vector2d centre{Eigen::Vector2d::Zero()};
};
struct ResizeObstacle {
  int index{0};
  double radius{0.1};
};
struct SetObstacleVelocity {
  int index{0};
  Eigen::Vector2d velocity{Eigen::Vector2d::Zero()};
};
/// Adds an obstacle guarding every link.
struct AddObstacle {
  Eigen::Vector2d centre{Eigen::Vector2d::Zero()};
  double radius{0.1};
};
struct RemoveObstacle {
  int index{0};
};
/// Sets (or with std::nullopt removes) the limits of one joint (0-based).
struct SetJointLimits {
  int joint{0};
  std::optional<JointLimits> limits{};
};
/// Replaces the arm (the arm editor: joint types, lengths, limits, buffers, joints added or
/// removed). Everything sized by the joint count follows (scenarioWithArm(), arm_editing.h);
/// the start posture and the live posture keep the joints that remain (postureForArm()).
struct SetArm {
  ArmModel arm{};
};
/// A new method; joint-limit avoidance changes form with it (Sec. 2.4.1).
struct SetMethod {
  Method method{Method::DampedLeastSquares};
};
/// Every method parameter at once (lambda, weights, tolerances).
struct SetSettings {
  ResolverSettings settings{};
};
struct SetTaskEnabled {
  SessionTask task{SessionTask::Orientation};
  bool enabled{false};
};
/// W_c of the orientation or obstacle task, W_0 of the joint-limit task.
struct SetTaskWeight {
  SessionTask task{SessionTask::Orientation};
  double weight{1.0};
};
struct SetCriticalPointRule {
  CriticalPointRule rule{CriticalPointRule::ClampToLink};
};
/// The recovery gain of a task that has one: k_q of the joint-limit task (joint_limit_task.h),
/// k_r of the obstacle task (obstacle_task.h).
struct SetRecoveryGain {
  SessionTask task{SessionTask::Obstacles};
  double gain{0.0};
};
/// The p of the p-norm joint-range cost (Eq. 2.88) and the step gain k of v = -k grad Phi.
struct SetCostParameters {
  double p{6.0};
  double stepGain{1.0};
};
/// T, N, alpha and the integrator of Sec. 2.3. Along a circle an N that its K does not divide
/// is rounded up to the next multiple of K, as SetPath does.
struct SetPlan {
  double period{10.0};
  int intervals{1000};
  double deceleration{2.0};
  Integrator integrator{Integrator::Euler};
};
/// The path of the planned run: the straight line, a polyline (drawn, or a vertex dragged) or
/// a circle (its centre dragged). Checked as a file's path would be (findScenarioPathIssue()),
/// from the start posture, where a run starts; a shown run is run again along it.
/// For a circle whose K does not divide N, N is rounded up to the next multiple of K (said in
/// EditEffects::note), where a file would be refused.
struct SetPath {
  TrajectoryPath path{};
  /// A circle that leaves the arm's reach is first shrunk to the largest that fits, its centre
  /// moved toward x_1 (fitCircleToReach()), and the note says so; else it is refused.
  bool fitToReach{false};
};
/// Compare mode: the scene's current method and parameters as one more variant.
struct AddVariant {
  std::string label{};  ///< Empty: the method's key.
};
struct RemoveVariant {
  int index{0};
};
/// The live loop's gain K and speed limit: the scenario's live section, which a saved file
/// keeps. Nothing planned depends on them, so a run on screen or on its way stays.
struct SetLiveLoop {
  ScenarioLive live{};
};
/// Back to the scenario's initial posture and target (live and rates modes).
struct ResetScene {};
/// Run > Plan from the current posture: the scene's start posture (the scenario's
/// initial_posture, where every planned run begins) becomes the live posture. A path other
/// than a line is checked and placed from it, as SetPath does.
struct StartFromLivePosture {};

}  // namespace edit

using SceneEdit = std::variant<
    edit::LoadScene, edit::MoveTarget, edit::TurnTarget, edit::SetTaskRate, edit::SetPosture,
    edit::SetJointValue, edit::MoveObstacle, edit::ResizeObstacle, edit::SetObstacleVelocity,
    edit::AddObstacle, edit::RemoveObstacle, edit::SetJointLimits, edit::SetArm, edit::SetMethod,
    edit::SetSettings, edit::SetTaskEnabled, edit::SetTaskWeight, edit::SetCriticalPointRule,
    edit::SetRecoveryGain, edit::SetCostParameters, edit::SetPlan, edit::SetPath, edit::AddVariant,
    edit::RemoveVariant, edit::SetLiveLoop, edit::ResetScene, edit::StartFromLivePosture>;

/// The name of the edit for the undo menu ("Move obstacle", "Change method").
std::string editName(const SceneEdit& edit);

/// What LabSession::apply() says of an edit: empty `error` when it was applied, else why not
/// (naming the field), with the scene untouched; `undoText` is editName() of the edit.
struct EditOutcome {
  std::string error{};
  std::string undoText{};
  bool ok() const { return error.empty(); }
};

}  // namespace redlab
