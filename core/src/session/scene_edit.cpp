#include "redlab/session/scene_edit.h"

namespace redlab {
namespace {

// The undo menu's name of each kind of edit.
struct EditNamer {
  std::string operator()(const edit::LoadScene&) const { return "Open scene"; }
  std::string operator()(const edit::MoveTarget&) const { return "Move target"; }
  std::string operator()(const edit::TurnTarget&) const { return "Turn target"; }
  std::string operator()(const edit::SetTaskRate&) const { return "Change x-dot"; }
  std::string operator()(const edit::SetPosture&) const { return "Set posture"; }
  std::string operator()(const edit::SetJointValue&) const { return "Set posture"; }
  std::string operator()(const edit::MoveObstacle&) const { return "Move obstacle"; }
  std::string operator()(const edit::ResizeObstacle&) const { return "Resize obstacle"; }
  std::string operator()(const edit::SetObstacleVelocity&) const {
    return "Change obstacle velocity";
  }
  std::string operator()(const edit::AddObstacle&) const { return "Add obstacle"; }
  std::string operator()(const edit::RemoveObstacle&) const { return "Remove obstacle"; }
  std::string operator()(const edit::SetJointLimits&) const { return "Change joint limits"; }
  std::string operator()(const edit::SetArm&) const { return "Edit arm"; }
  std::string operator()(const edit::SetMethod&) const { return "Change method"; }
  std::string operator()(const edit::SetSettings&) const { return "Change method parameters"; }
  std::string operator()(const edit::SetTaskEnabled&) const { return "Switch task"; }
  std::string operator()(const edit::SetTaskWeight&) const { return "Change task parameters"; }
  std::string operator()(const edit::SetCriticalPointRule&) const {
    return "Change task parameters";
  }
  std::string operator()(const edit::SetRecoveryGain&) const { return "Change task parameters"; }
  std::string operator()(const edit::SetCostParameters&) const { return "Change cost"; }
  std::string operator()(const edit::SetPlan&) const { return "Change plan"; }
  std::string operator()(const edit::SetPath&) const { return "Change path"; }
  std::string operator()(const edit::AddVariant&) const { return "Add compared method"; }
  std::string operator()(const edit::RemoveVariant&) const { return "Remove compared method"; }
  std::string operator()(const edit::SetLiveLoop&) const { return "Change live loop"; }
  std::string operator()(const edit::ResetScene&) const { return "Reset scene"; }
  std::string operator()(const edit::StartFromLivePosture&) const {
    return "Plan from the current posture";
  }
};

bool sameVector(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  // Eigen's operator== asserts on different sizes; snapshots of two arms can differ in size.
  return a.size() == b.size() && (a.size() == 0 || a == b);
}

}  // namespace

std::string editName(const SceneEdit& edit) {
  return std::visit(EditNamer{}, edit);
}

bool sameSnapshot(const SceneSnapshot& a, const SceneSnapshot& b) {
  return a.mode == b.mode && a.compareShown == b.compareShown && sameVector(a.posture, b.posture) &&
         sameVector(a.target, b.target) && sameVector(a.taskRate, b.taskRate) &&
         sameScenario(a.scenario, b.scenario);
}

}  // namespace redlab
