// An exported plot says what it shows: a title line over the plot (scene, method, t), in PNG
// and PDF, and no playhead over the value axis while the cursor is at t = 0.
#include <gtest/gtest.h>

#include <QFileInfo>
#include <QImage>
#include <QTemporaryDir>
#include <QTest>

#include <qcustomplot.h>

#include "document/scene_document.h"
#include "plots/plot_panel.h"
#include "redlab/methods/method_description.h"

namespace redlab::gui {
namespace {

constexpr int kExportPlanTimeoutMs = 20000;

// Dark pixels in rows [top, bottom) of `image`.
int inkedPixels(const QImage& image, int top, int bottom) {
  int inked = 0;
  for (int y = top; y < bottom; ++y)
    for (int x = 0; x < image.width(); ++x)
      if (qGray(image.pixel(x, y)) < 128)
        ++inked;
  return inked;
}

class PlotExportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    document_.setRunning(false);
    panel_.resize(1200, 300);
    panel_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel_));
    ASSERT_TRUE(document_.loadScenarioFile(":/scenarios/example-2.6.json").isEmpty());
    ASSERT_TRUE(QTest::qWaitFor([&] { return !document_.planning(); }, kExportPlanTimeoutMs));
    ASSERT_TRUE(document_.trajectory().has_value());
    ASSERT_EQ(document_.cursor(), 0);
    panel_.refreshNow();
    ASSERT_TRUE(directory_.isValid());
  }

  SceneDocument document_;
  PlotPanel panel_{document_};
  QTemporaryDir directory_;
};

TEST_F(PlotExportTest, TheTitleNamesTheSceneTheMethodAndTheTime) {
  const QString title = panel_.exportTitle();
  EXPECT_TRUE(title.contains(QString::fromStdString(document_.scenario().title)))
      << title.toStdString();
  EXPECT_TRUE(title.contains(methodInfo(document_.scenario().problem.settings.method).key))
      << title.toStdString();
  EXPECT_TRUE(title.contains("t = 0.00 s")) << title.toStdString();
  document_.setCursor(document_.trajectory()->size() - 1);
  EXPECT_FALSE(panel_.exportTitle().contains("t = 0.00 s")) << panel_.exportTitle().toStdString();
}

TEST_F(PlotExportTest, ThePngHasATitleBandAndThePlotOnScreenDoesNot) {
  QCustomPlot* plot = panel_.plot(PlotKind::JointPositions);
  const int elements = plot->plotLayout()->elementCount();
  const QString png = directory_.filePath("joints.png");
  ASSERT_EQ(panel_.exportPlot(PlotKind::JointPositions, png), QString());
  const QImage image(png);
  ASSERT_FALSE(image.isNull());
  // The title's text inks the top band (4 % of the height), where the plot's frame starts
  // lower down.
  EXPECT_GT(inkedPixels(image, 0, image.height() / 25), 100);
  // The title was only for the file.
  EXPECT_EQ(plot->plotLayout()->elementCount(), elements);
  const QString pdf = directory_.filePath("joints.pdf");
  ASSERT_EQ(panel_.exportPlot(PlotKind::JointPositions, pdf), QString());
  EXPECT_GT(QFileInfo(pdf).size(), 0);
  EXPECT_EQ(plot->plotLayout()->elementCount(), elements);
}

// Exports `kind` to `path` with the playhead's pen taken away: what the export would be
// without any playhead.
QString exportWithoutPlayhead(PlotPanel& panel, PlotKind kind, const QString& path) {
  QCPItemStraightLine* playhead = panel.cursorLine(kind);
  const QPen pen = playhead->pen();
  playhead->setPen(Qt::NoPen);
  const QString problem = panel.exportPlot(kind, path);
  playhead->setPen(pen);
  return problem;
}

TEST_F(PlotExportTest, NoPlayheadOverTheAxisAtTheStart) {
  QCPItemStraightLine* playhead = panel_.cursorLine(PlotKind::JointPositions);
  ASSERT_TRUE(playhead->visible());
  const QString start = directory_.filePath("start.png");
  ASSERT_EQ(panel_.exportPlot(PlotKind::JointPositions, start), QString());
  EXPECT_TRUE(playhead->visible()) << "the screen's playhead must come back";
  const QString startWithout = directory_.filePath("start-without.png");
  ASSERT_EQ(exportWithoutPlayhead(panel_, PlotKind::JointPositions, startWithout), QString());
  EXPECT_EQ(QImage(start), QImage(startWithout)) << "a playhead is drawn at t = 0";
  // Mid-run the playhead is drawn: the picture differs from one without it.
  document_.setCursor(document_.trajectory()->size() / 2);
  panel_.refreshNow();
  const QString middle = directory_.filePath("middle.png");
  ASSERT_EQ(panel_.exportPlot(PlotKind::JointPositions, middle), QString());
  const QString middleWithout = directory_.filePath("middle-without.png");
  ASSERT_EQ(exportWithoutPlayhead(panel_, PlotKind::JointPositions, middleWithout), QString());
  EXPECT_NE(QImage(middle), QImage(middleWithout));
}

}  // namespace
}  // namespace redlab::gui
