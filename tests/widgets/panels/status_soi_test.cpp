// The status readout gives a planned run's steps with a body contact and with a link inside a
// surface of influence r_o, the two counts `redundancy-cli run` prints as "Body contacts" and
// "Inside the SOI", from the session's run report; live, where no run counts them, it does not.
#include <gtest/gtest.h>

#include "canvas/arm_canvas.h"
#include "document/scene_document.h"
#include "panels/status_readout.h"
#include "redlab/motion/run_report.h"

namespace redlab::gui {
namespace {

TEST(StatusSoi, APlannedRunShowsItsContactAndSurfaceOfInfluenceSteps) {
  SceneDocument document;
  ASSERT_TRUE(document.loadScenarioFile(":/scenarios/example-2.9.json").isEmpty());
  ASSERT_EQ(document.mode(), RunMode::Trajectory);
  ASSERT_TRUE(document.trajectory().has_value());
  const TrajectoryResult& run = *document.trajectory();
  // Counted again here the long way, over the kept history, as a check of the report's.
  const int inside = stepsInsideSurfaceOfInfluence(document.model(), run, document.obstacles());
  const int contacts = checkTrajectory(document.model(), run, document.obstacles()).collidingSteps;
  ASSERT_GT(inside, 0) << "Example 2.9's link 3 passes inside r_o";
  ArmCanvas canvas(document);
  StatusReadout readout(document, canvas);
  readout.refresh();
  const QString expected = QString("run: contacts %1, inside SOI %2 of %3 steps")
                               .arg(contacts)
                               .arg(inside)
                               .arg(run.recordedSteps);
  EXPECT_TRUE(readout.text().contains(expected)) << readout.text().toStdString();
  EXPECT_EQ(run.recordedSteps, document.scenario().plan.intervals + 1);

  ASSERT_TRUE(document.setMode(RunMode::Live).isEmpty());
  readout.refresh();
  EXPECT_FALSE(readout.text().contains("inside SOI")) << readout.text().toStdString();
}

TEST(StatusSoi, ARunWithoutObstaclesSaysNothingOfThem) {
  SceneDocument document;
  ASSERT_TRUE(document.loadScenarioFile(":/scenarios/example-2.6.json").isEmpty());
  ASSERT_TRUE(document.trajectory().has_value());
  ArmCanvas canvas(document);
  StatusReadout readout(document, canvas);
  readout.refresh();
  EXPECT_FALSE(readout.text().contains("inside SOI")) << readout.text().toStdString();
}

}  // namespace
}  // namespace redlab::gui
