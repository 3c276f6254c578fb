// Building an arm: the presets a new scene starts from, a scene adapted to an arm with more or
// fewer joints, and the arm edit through the session (one edit, validated, undone by snapshot).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "redlab/motion/trajectory.h"
#include "redlab/session/arm_editing.h"
#include "redlab/session/lab_defaults.h"
#include "session_helpers.h"

namespace redlab {
namespace {

using testing::runFrames;
using testing::shippedScenario;

bool insideEveryLimitAndOutsideTheBuffers(const ArmModel& arm, const Eigen::VectorXd& q) {
  for (int i = 0; i < arm.dof(); ++i) {
    const std::optional<JointLimits>& limits = arm.joints[i].limits;
    if (limits && (q[i] < limits->lower + limits->buffer || q[i] > limits->upper - limits->buffer))
      return false;
  }
  return true;
}

TEST(ArmPresets, EachIsAValidArmWithLimitsAndAReachableTarget) {
  const std::vector<ArmPreset>& presets = armPresets();
  ASSERT_EQ(presets.size(), 5u);
  const std::vector<std::string> keys = {"PRR", "RRP", "3R", "4R", "7R"};
  const std::vector<int> joints = {3, 3, 3, 4, 7};
  for (std::size_t i = 0; i < presets.size(); ++i) {
    const ArmPreset& preset = presets[i];
    SCOPED_TRACE(preset.key);
    EXPECT_EQ(preset.key, keys[i]);
    EXPECT_EQ(preset.arm.dof(), joints[i]);
    EXPECT_EQ(validateArmModel(preset.arm), "");
    for (const Joint& joint : preset.arm.joints) {
      ASSERT_TRUE(joint.limits.has_value());
      EXPECT_TRUE(joint.limits->twoSided());
      EXPECT_GT(joint.limits->buffer, 0.0);
    }
    EXPECT_TRUE(insideEveryLimitAndOutsideTheBuffers(preset.arm, preset.posture));
    // The new scene's own run (DLS, the book's plan) gets there.
    const Scenario scenario = newScenario(preset);
    EXPECT_TRUE(scenario.obstacles.empty());
    EXPECT_TRUE(scenario.tasks.empty());
    const TrajectoryResult run = runTrajectory(scenario);
    EXPECT_TRUE(run.reachedTarget) << run.message;
    // It saves to the scenario format and reads back the same.
    const Scenario reread = parseScenario(toJson(scenario), "<new>");
    EXPECT_TRUE(sameScenario(reread, scenario));
  }
  // The snake's links are equal.
  for (const Joint& joint : presets[4].arm.joints)
    EXPECT_DOUBLE_EQ(joint.length, presets[4].arm.joints[0].length);
}

TEST(ArmEditing, APostureKeepsItsJointsFillsNewOnesAndStaysInsideTheLimits) {
  ArmModel arm = armPresets()[2].arm;  // 3R, limits +-pi, +-2.6, +-2.6
  arm.joints.push_back(Joint{JointType::Prismatic, 0.2, JointLimits{0.1, 0.3, 0.01}});
  arm.joints.push_back(Joint{JointType::Revolute, 0.2, std::nullopt});
  const Eigen::VectorXd q = postureForArm(Eigen::Vector3d(0.5, 3.0, -0.2), arm);
  ASSERT_EQ(q.size(), 5);
  EXPECT_DOUBLE_EQ(q[0], 0.5);
  EXPECT_DOUBLE_EQ(q[1], 2.6) << "clamped to the upper limit";
  EXPECT_DOUBLE_EQ(q[2], -0.2);
  EXPECT_DOUBLE_EQ(q[3], 0.2) << "0 is outside [0.1, 0.3]: the centre";
  EXPECT_DOUBLE_EQ(q[4], 0.0);
  const Eigen::VectorXd shorter = postureForArm(q, armPresets()[0].arm);
  EXPECT_EQ(shorter.size(), 3);
}

TEST(ArmEditing, EverythingSizedByTheJointsFollowsTheNewCount) {
  // The app's start-up scene: configuration control (W_v per joint), joint limits and an
  // obstacle; a cost derived from the limits.
  Scenario scene = defaultLabScenario();
  scene.cost = costFromLimits(scene.problem.model, 6.0, 1.0);
  scene.obstacles[0].links = {2};
  ScenarioVariant variant;
  variant.label = "cc";
  variant.settings = scene.problem.settings;
  variant.settings.rateBounds = Eigen::Vector3d(0.4, 0.5, 0.6);  // sns's, one per joint
  scene.variants.push_back(variant);
  rebuildScenarioProblem(scene);

  ArmModel longer = scene.problem.model;
  longer.joints.push_back(Joint{JointType::Revolute, 0.3, JointLimits{-2.0, 2.0, 0.2}});
  const Scenario adapted = scenarioWithArm(scene, longer);
  EXPECT_EQ(adapted.problem.model.dof(), 4);
  EXPECT_EQ(adapted.plan.initialPosture.size(), 4);
  EXPECT_EQ(adapted.problem.settings.dampingWeights.size(), 4);
  EXPECT_DOUBLE_EQ(adapted.problem.settings.dampingWeights[3], kDefaultDampingWeight);
  EXPECT_EQ(adapted.variants[0].settings.dampingWeights.size(), 4);
  EXPECT_EQ(adapted.variants[0].settings.rateBounds.size(), 4);
  EXPECT_DOUBLE_EQ(adapted.variants[0].settings.rateBounds[3], kDefaultRateBound);
  ASSERT_TRUE(adapted.cost.has_value());
  EXPECT_TRUE(costFollowsLimits(*adapted.cost, longer)) << "a derived cost is derived again";
  EXPECT_EQ(adapted.obstacles[0].links, std::vector<int>{2});
  EXPECT_NO_THROW(checkPlan(adapted.problem, adapted.plan));
  EXPECT_FALSE(runTrajectory(adapted).failed);

  ArmModel shorter = scene.problem.model;
  shorter.joints.pop_back();
  const Scenario cut = scenarioWithArm(scene, shorter);
  EXPECT_EQ(cut.problem.settings.dampingWeights.size(), 2);
  EXPECT_EQ(cut.obstacles[0].links, std::vector<int>{1}) << "link 3 is gone: the last link";

  ArmModel broken = scene.problem.model;
  broken.joints[1].length = -0.5;
  try {
    scenarioWithArm(scene, broken);
    ADD_FAILURE() << "a negative length was accepted";
  } catch (const std::invalid_argument& problem) {
    EXPECT_NE(std::string(problem.what()).find("joint 2"), std::string::npos) << problem.what();
  }
}

TEST(ArmEditing, ACostWithItsOwnNumbersKeepsThemForTheJointsThatRemain) {
  Scenario scene = shippedScenario("example-2.8");
  ASSERT_TRUE(scene.cost.has_value());
  const Eigen::VectorXd centre = scene.cost->centre;
  ArmModel longer = scene.problem.model;
  longer.joints.push_back(Joint{JointType::Revolute, 0.2, std::nullopt});
  const Scenario adapted = scenarioWithArm(scene, longer);
  ASSERT_EQ(adapted.cost->centre.size(), centre.size() + 1);
  EXPECT_EQ(adapted.cost->centre.head(centre.size()), centre);
  EXPECT_GT(adapted.cost->range[centre.size()], 0.0);
  EXPECT_FALSE(runTrajectory(adapted).failed);
}

TEST(ArmEditing, TheSessionTakesAnArmAsOneEditAndRefusesABrokenOne) {
  LabSession session;
  const SceneSnapshot before = session.snapshot();
  ArmModel arm = session.model();
  arm.joints.push_back(Joint{JointType::Revolute, 0.25, JointLimits{-2.0, 2.0, 0.2}});
  const EditOutcome added = session.apply(edit::SetArm{arm});
  ASSERT_TRUE(added.ok()) << added.error;
  EXPECT_EQ(added.undoText, "Edit arm");
  EXPECT_EQ(session.model().dof(), 4);
  EXPECT_EQ(session.posture().size(), 4);
  EXPECT_DOUBLE_EQ(session.posture()[0], before.posture[0]) << "the live posture is kept";
  runFrames(session, 30);
  EXPECT_TRUE(session.posture().allFinite());
  EXPECT_FALSE(session.statusIsError()) << session.status();

  ArmModel broken = session.model();
  broken.joints[3].limits = JointLimits{1.0, -1.0, 0.1};
  const EditOutcome refused = session.apply(edit::SetArm{broken});
  EXPECT_FALSE(refused.ok());
  EXPECT_NE(refused.error.find("joint 4"), std::string::npos) << refused.error;
  EXPECT_EQ(session.model().dof(), 4) << "the scene is untouched";
  EXPECT_EQ(session.model().joints[3].limits->lower, -2.0);

  EXPECT_EQ(session.restore(before), "");
  EXPECT_EQ(session.model().dof(), 3);
  EXPECT_EQ(session.posture().size(), 3);
}

// The cyclic-repeatability scene holds one chosen joint with a joint-position task: a shorter
// arm keeps the joints that remain, a longer one leaves the list alone.
TEST(ArmEditing, AJointPositionTaskOnChosenJointsKeepsThoseThatRemain) {
  Scenario scene = shippedScenario("cyclic-repeatability");
  ScenarioTask hold;
  hold.type = ScenarioTask::Type::JointPositions;
  hold.joints = {0, 2};
  hold.rates = Eigen::Vector2d(0.0, 0.1);
  hold.weights = Eigen::Vector2d(1.0, 2.0);
  scene.tasks = {hold};
  rebuildScenarioProblem(scene);
  ArmModel shorter = scene.problem.model;
  shorter.joints.pop_back();
  const Scenario cut = scenarioWithArm(scene, shorter);
  ASSERT_EQ(cut.tasks.size(), 1u);
  EXPECT_EQ(cut.tasks[0].joints, std::vector<int>{0});
  EXPECT_EQ(cut.tasks[0].rates, Eigen::VectorXd::Zero(1));
  EXPECT_EQ(cut.tasks[0].weights, Eigen::VectorXd::Ones(1));
  ArmModel longer = scene.problem.model;
  longer.joints.push_back(Joint{JointType::Revolute, 0.1, std::nullopt});
  EXPECT_EQ(scenarioWithArm(scene, longer).tasks[0].joints, (std::vector<int>{0, 2}));
}

// A planned circle shows its path, x_d at the cursor and the posture at each cycle's end; the
// status reports the drift per cycle, which grows for the pseudo-inverse (Klein and Huang).
TEST(SessionPaths, ACircleRunShowsItsPathMarkerAndCycleDrift) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{shippedScenario("cyclic-repeatability")}).ok());
  ASSERT_EQ(session.planTrajectory(), "");
  ASSERT_TRUE(session.trajectory().has_value());
  const TrajectoryPlan& plan = session.scenario().plan;
  ASSERT_EQ(plan.path.type, PathType::Circle);
  const std::vector<Eigen::Vector2d>& drawn = session.plannedPath();
  ASSERT_EQ(drawn.size(), 361u);
  const double radius = (drawn.front() - plan.path.centre).norm();
  for (const Eigen::Vector2d& point : drawn)
    EXPECT_NEAR((point - plan.path.centre).norm(), radius, 1e-12);
  EXPECT_LT((drawn.front() - drawn.back()).norm(), 1e-12) << "one closed loop";
  session.setCursor(0);
  ASSERT_TRUE(session.desiredPositionAtCursor().has_value());
  EXPECT_LT((*session.desiredPositionAtCursor() - drawn.front()).norm(), 1e-12);
  const std::vector<Eigen::VectorXd> ends = session.cyclePostures();
  ASSERT_EQ(static_cast<int>(ends.size()), plan.path.cycles);
  const Eigen::VectorXd q1 = session.trajectory()->history.q().col(0);
  double previous = 0.0;
  for (const Eigen::VectorXd& q : ends) {
    const double drift = (q - q1).norm();
    EXPECT_GT(drift, previous) << "the pseudo-inverse's drift grows cycle after cycle";
    previous = drift;
  }
  const RunMessage* drift = testing::said(session, RunMessageId::CycleDrift);
  ASSERT_NE(drift, nullptr);
  ASSERT_EQ(drift->args.size(), ends.size());
  for (std::size_t c = 0; c < ends.size(); ++c)
    EXPECT_DOUBLE_EQ(drift->number(c), (ends[c] - q1).norm());
  // Back on a line scene, nothing of the path is left.
  ASSERT_TRUE(session.apply(edit::LoadScene{shippedScenario("example-2.6")}).ok());
  ASSERT_EQ(session.planTrajectory(), "");
  EXPECT_TRUE(session.plannedPath().empty());
  EXPECT_FALSE(session.desiredPositionAtCursor().has_value());
  EXPECT_TRUE(session.cyclePostures().empty());
}

}  // namespace
}  // namespace redlab
