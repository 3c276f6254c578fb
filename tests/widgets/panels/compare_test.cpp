// Compare mode in the app: the panel's table and its add button. The ghosts and their figures
// are the session's, tested without Qt in tests/core/session/compare_test.cpp.
#include <gtest/gtest.h>

#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>

#include "document/scenario_library.h"
#include "document/scene_document.h"
#include "panels/compare_panel.h"
#include "redlab/kinematics/kinematics.h"

namespace redlab::gui {
namespace {

TEST(CompareMode, PanelShowsOneRowPerArmAndAddsTheCurrentMethod) {
  SceneDocument document;
  ComparePanel panel(document);
  QObject::connect(&panel, &ComparePanel::addVariantRequested, &document,
                   [&document](const QString& label) { document.addVariant(label); });
  EXPECT_EQ(panel.table()->rowCount(), 0) << "compare mode starts off";
  QTest::mouseClick(panel.addButton(), Qt::LeftButton);
  ASSERT_EQ(document.ghosts().size(), 1u);
  panel.refresh();
  EXPECT_EQ(panel.table()->rowCount(), 2);
  EXPECT_TRUE(panel.table()->item(1, 0)->text().contains("config"));
  // Undo-able and savable: the variant is part of the scenario.
  const Scenario saved = parseScenario(toJson(document.currentScenario()), "<saved>");
  EXPECT_EQ(saved.variants.size(), 1u);
  ASSERT_TRUE(document.removeVariant(0).isEmpty());
  EXPECT_TRUE(document.ghosts().empty());
}

}  // namespace
}  // namespace redlab::gui
