// The compare scenes of the methods beyond chapter 2 in the app: each loads, plans its own run
// and a run per ghost with no error, and the compare table has a row per arm with finite
// figures; on the cyclic scene it lists each arm's drift after the last cycle.
#include <gtest/gtest.h>

#include <QTableWidget>
#include <QTest>

#include <cmath>
#include <string>
#include <vector>

#include "document/scene_document.h"
#include "panels/compare_panel.h"

namespace redlab::gui {
namespace {

constexpr int kCompareTimeoutMs = 120000;

const char* const kBeyondCompareScenes[] = {"compare-task-priority", "compare-priority-obstacle",
                                            "compare-sns-dls", "compare-wln-joint-limits",
                                            "compare-sdls-dls"};

bool finiteCell(const QTableWidgetItem* item) {
  bool number = false;
  const double value = item ? item->text().toDouble(&number) : 0.0;
  return number && std::isfinite(value);
}

TEST(CompareScenes, EachBeyondChapterSceneRunsItsGhostsAndFillsTheTable) {
  for (const char* name : kBeyondCompareScenes) {
    SCOPED_TRACE(name);
    SceneDocument document;
    const QString problem =
        document.loadScenarioFile(QString(":/scenarios/%1.json").arg(QString(name)));
    ASSERT_TRUE(problem.isEmpty()) << problem.toStdString();
    const std::size_t variants = document.scenario().variants.size();
    ASSERT_GE(variants, 2u);
    ASSERT_EQ(document.ghosts().size(), variants);
    const QString refused = document.planTrajectory();
    ASSERT_TRUE(refused.isEmpty()) << refused.toStdString();
    ASSERT_TRUE(QTest::qWaitFor([&] { return !document.planning(); }, kCompareTimeoutMs));
    ASSERT_TRUE(document.trajectory().has_value()) << document.statusMessage().toStdString();
    const int samples = document.scenario().plan.intervals + 1;
    EXPECT_EQ(document.trajectory()->size(), samples);
    EXPECT_FALSE(document.trajectory()->failed) << document.trajectory()->message;

    for (const GhostArm& ghost : document.ghosts()) {
      SCOPED_TRACE(ghost.label);
      ASSERT_TRUE(ghost.run.has_value()) << "the ghost has no run";
      EXPECT_GT(ghost.run->size(), 1);
      EXPECT_TRUE(ghost.run->history.q().allFinite());
      EXPECT_TRUE(ghost.run->history.jointRates().allFinite());
      EXPECT_FALSE(ghost.run->failed) << ghost.run->message;
      EXPECT_FALSE(ghost.figures.failed) << ghost.figures.message;
    }

    ComparePanel panel(document);
    panel.refresh();
    const QTableWidget& table = *panel.table();
    ASSERT_EQ(table.rowCount(), static_cast<int>(variants) + 1);
    const bool obstacles = !document.scenario().obstacles.empty();
    const bool circle = document.scenario().plan.path.type == PathType::Circle;
    for (int row = 0; row < table.rowCount(); ++row) {
      SCOPED_TRACE("row " + std::to_string(row));
      EXPECT_FALSE(table.item(row, ComparePanel::kArmColumn)->text().isEmpty());
      // Error, path deviation, largest rate, limit violations, contacts, solve time.
      for (int column :
           {ComparePanel::kErrorColumn, ComparePanel::kDeviationColumn, ComparePanel::kRateColumn,
            ComparePanel::kLimitColumn, ComparePanel::kContactColumn, ComparePanel::kSolveColumn})
        EXPECT_TRUE(finiteCell(table.item(row, column)))
            << "column " << column << ": " << table.item(row, column)->text().toStdString();
      // The clearance is a number when there is an obstacle to be clear of.
      if (obstacles) {
        const QTableWidgetItem* clearance = table.item(row, ComparePanel::kClearanceColumn);
        EXPECT_TRUE(finiteCell(clearance)) << clearance->text().toStdString();
      }
      // The drift after the last cycle, from the run's report, on a circle's runs only.
      const QTableWidgetItem* drift = table.item(row, ComparePanel::kDriftColumn);
      EXPECT_EQ(finiteCell(drift), circle) << drift->text().toStdString();
    }
  }
}

TEST(CompareScenes, TheCyclicSceneListsEachArmsDriftAfterTheLastCycle) {
  SceneDocument document;
  const QString problem = document.loadScenarioFile(":/scenarios/cyclic-repeatability.json");
  ASSERT_TRUE(problem.isEmpty()) << problem.toStdString();
  ASSERT_TRUE(document.planTrajectory().isEmpty());
  ASSERT_TRUE(QTest::qWaitFor([&] { return !document.planning(); }, kCompareTimeoutMs));
  ASSERT_TRUE(document.trajectory().has_value()) << document.statusMessage().toStdString();
  ComparePanel panel(document);
  panel.refresh();
  const QTableWidget& table = *panel.table();
  const std::vector<ComparisonFigures> rows = document.comparison();
  ASSERT_EQ(table.rowCount(), static_cast<int>(rows.size()));
  for (int row = 0; row < table.rowCount(); ++row) {
    SCOPED_TRACE("row " + std::to_string(row));
    ASSERT_TRUE(rows[static_cast<std::size_t>(row)].cycleDrift.has_value());
    const QTableWidgetItem* drift = table.item(row, ComparePanel::kDriftColumn);
    EXPECT_TRUE(finiteCell(drift)) << drift->text().toStdString();
    EXPECT_NEAR(drift->text().toDouble(), *rows[static_cast<std::size_t>(row)].cycleDrift,
                1e-3 * *rows[static_cast<std::size_t>(row)].cycleDrift);
  }
}

}  // namespace
}  // namespace redlab::gui
