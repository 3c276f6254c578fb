// A presenter's remote and presentation mode, pressed as keys on the shown window: Page Down
// and Page Up step a planned run by one Δt where there is no lesson (and leave a live run
// alone); F5 toggles presentation, Shift+F5 only enters it, Esc leaves it; presentation is
// full screen and gives the window back its size and place, also across a save and restore
// of the settings; the canvas's focus ring shows, thicker, under F5.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QDataStream>
#include <QFocusFrame>
#include <QImage>
#include <QMessageBox>
#include <QScreen>
#include <QSettings>
#include <QTest>

#include <memory>

#include "canvas/arm_canvas.h"
#include "controls/number_field.h"
#include "document/scene_document.h"
#include "main_window.h"
#include "panels/lesson_panel.h"
#include "panels/run_controls.h"
#include "panels/solver_panel.h"

namespace redlab::gui {
namespace {

// Away from the offscreen screen's origin, so that full screen changes the place as well as
// the size (the window's minimum size decides the size it gets).
const QRect kNormalGeometry(40, 30, 640, 480);

// What QWidget::saveGeometry() wrote: the normal geometry and whether it was full screen
// (Qt's format: magic, version, frame geometry, normal geometry, screen, maximised, full
// screen).
struct SavedGeometry {
  QRect normal;
  bool fullScreen{false};
};
SavedGeometry readSavedGeometry(const QByteArray& blob) {
  QDataStream stream(blob);
  stream.setVersion(QDataStream::Qt_4_0);
  quint32 magic = 0;
  quint16 major = 0;
  quint16 minor = 0;
  QRect frame;
  SavedGeometry saved;
  qint32 screen = 0;
  quint8 maximized = 0;
  quint8 fullScreen = 0;
  stream >> magic >> major >> minor >> frame >> saved.normal >> screen >> maximized >> fullScreen;
  EXPECT_EQ(magic, 0x1D9D0CBu) << "not a saveGeometry() blob";
  saved.fullScreen = fullScreen != 0;
  return saved;
}

class PresenterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    font_ = QApplication::font();
    open();
  }
  void TearDown() override {
    if (window_)
      window_->setPresentation(false);
    window_.reset();
    QApplication::setFont(font_);
  }

  // A new window, shown at kNormalGeometry outside presentation, active, stopped, the keys
  // on the canvas.
  void open() {
    window_ = std::make_unique<MainWindow>();
    window_->setPresentation(false);
    window_->setGeometry(kNormalGeometry);
    window_->show();
    QApplication::setActiveWindow(window_.get());
    ASSERT_TRUE(QTest::qWaitForWindowActive(window_.get()));
    document().setRunning(false);
    canvas().setFocus(Qt::OtherFocusReason);
    ASSERT_EQ(QApplication::focusWidget(), &canvas());
  }
  // What the window has become once the window system answered a state change.
  void settle() {
    QApplication::processEvents();
    QTest::qWait(20);
  }

  SceneDocument& document() { return window_->document(); }
  ArmCanvas& canvas() { return *window_->canvas(); }
  QAction& presentation() { return *window_->findChild<QAction*>("view-presentation"); }
  void press(Qt::Key key, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
    QWidget* focus = QApplication::focusWidget();
    ASSERT_NE(focus, nullptr);
    QTest::keyClick(focus, key, modifiers);
  }

  QFont font_;
  std::unique_ptr<MainWindow> window_;
};

TEST_F(PresenterTest, PageDownAndUpStepThePlannedRunWhereThereIsNoLesson) {
  ASSERT_FALSE(window_->lessonPanel()->hasLesson()) << "the start-up scene has no lesson";
  ASSERT_TRUE(document().planTrajectory().isEmpty());
  document().setRunning(false);
  document().setCursor(10);
  press(Qt::Key_PageDown);
  EXPECT_EQ(document().cursor(), 11);
  EXPECT_EQ(document().posture(), document().trajectory()->history.q().col(11).eval());
  press(Qt::Key_PageUp);
  press(Qt::Key_PageUp);
  EXPECT_EQ(document().cursor(), 9);
  // Wherever the focus is, as a remote cannot know: a number field leaves them to the window.
  NumberField* field = window_->runControls()->intervalsField();
  field->setFocus(Qt::OtherFocusReason);
  const QString text = field->text();
  press(Qt::Key_PageDown);
  EXPECT_EQ(document().cursor(), 10);
  EXPECT_EQ(field->text(), text);
}

TEST_F(PresenterTest, PageDownLeavesALiveRunAlone) {
  ASSERT_EQ(document().mode(), RunMode::Live);
  // A planned run exists, but the arm is live: the remote must not drag it back to the run.
  ASSERT_TRUE(document().planTrajectory().isEmpty());
  ASSERT_TRUE(document().setMode(RunMode::Live).isEmpty());
  ASSERT_TRUE(document().setTarget({0.8, 0.45}).isEmpty());
  const Eigen::VectorXd posture = document().posture();
  press(Qt::Key_PageDown);
  press(Qt::Key_PageUp);
  EXPECT_EQ(document().mode(), RunMode::Live);
  EXPECT_EQ(document().posture(), posture);
}

TEST_F(PresenterTest, F5GoesFullScreenAndBackToTheWindowsSizeAndPlace) {
  settle();
  const QRect normal = window_->geometry();
  ASSERT_EQ(normal.topLeft(), kNormalGeometry.topLeft());
  press(Qt::Key_F5);
  settle();
  EXPECT_TRUE(presentation().isChecked());
  EXPECT_TRUE(window_->isFullScreen());
  // At the screen's corner (the offscreen screen, 800 x 600, is smaller than the window's
  // minimum size, which therefore decides the size).
  EXPECT_EQ(window_->pos(), window_->screen()->geometry().topLeft());
  press(Qt::Key_F5);
  settle();
  EXPECT_FALSE(presentation().isChecked());
  EXPECT_FALSE(window_->isFullScreen());
  EXPECT_EQ(window_->geometry(), normal);
}

TEST_F(PresenterTest, ShiftF5OnlyEntersAndEscLeaves) {
  settle();
  const QRect normal = window_->geometry();
  press(Qt::Key_F5, Qt::ShiftModifier);
  settle();
  EXPECT_TRUE(presentation().isChecked());
  EXPECT_TRUE(window_->isFullScreen());
  press(Qt::Key_F5, Qt::ShiftModifier);  // a remote's second press keeps the show on
  settle();
  EXPECT_TRUE(presentation().isChecked());
  EXPECT_TRUE(window_->isFullScreen());
  press(Qt::Key_Escape);
  settle();
  EXPECT_FALSE(presentation().isChecked());
  EXPECT_FALSE(window_->isFullScreen());
  EXPECT_EQ(window_->geometry(), normal);
  // The menu's check is the one switch: unchecked from code, the window leaves full screen too.
  presentation().setChecked(true);
  settle();
  ASSERT_TRUE(window_->isFullScreen());
  window_->setPresentation(false);
  settle();
  EXPECT_FALSE(window_->isFullScreen());
  EXPECT_EQ(window_->geometry(), normal);
}

TEST_F(PresenterTest, ClosedInPresentationItSavesTheNormalGeometryAndOpensPresenting) {
  settle();
  const QRect normal = window_->normalGeometry();
  press(Qt::Key_F5);
  settle();
  ASSERT_TRUE(window_->isFullScreen());
  window_->setUnsavedChangesQuestion([](MainWindow&) { return QMessageBox::Discard; });
  ASSERT_TRUE(window_->close());  // the settings are written here
  window_.reset();
  // The key users' settings hold (window_settings.cpp): the window's own geometry, not the
  // full screen one.
  const SavedGeometry saved = readSavedGeometry(QSettings().value("window/geometry").toByteArray());
  EXPECT_FALSE(saved.fullScreen);
  EXPECT_EQ(saved.normal, normal);

  // The next run presents again, full screen once shown, and leaves to a normal window.
  auto next = std::make_unique<MainWindow>();
  EXPECT_TRUE(next->findChild<QAction*>("view-presentation")->isChecked());
  next->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(next.get()));
  settle();
  EXPECT_TRUE(next->isFullScreen());
  next->setPresentation(false);
  settle();
  EXPECT_FALSE(next->isFullScreen());
  EXPECT_EQ(next->windowState(), Qt::WindowNoState);
  EXPECT_NE(next->geometry(), next->screen()->geometry());
  // Leave the settings outside presentation for the tests after this one.
  next->setUnsavedChangesQuestion([](MainWindow&) { return QMessageBox::Discard; });
  next->close();
}

TEST_F(PresenterTest, TheCanvasShowsItsFocusRingAlsoUnderF5) {
  const QColor ring = canvas().palette().color(QPalette::Highlight);
  const auto edge = [this](int inset) {
    const QImage image = canvas().grab().toImage();
    return image.pixelColor(inset, image.height() / 2);
  };
  EXPECT_EQ(edge(0), ring);
  EXPECT_EQ(edge(1), ring);
  QWidget* field = window_->solverPanel()->mainWeightsField();
  field->setFocus(Qt::OtherFocusReason);
  ASSERT_EQ(QApplication::focusWidget(), field);
  EXPECT_NE(edge(0), ring) << "no ring without the focus";
  // The field wears the window's ring instead, in the same colour, around it.
  auto* fieldRing = window_->findChild<QFocusFrame*>("focusRing");
  ASSERT_NE(fieldRing, nullptr);
  EXPECT_EQ(fieldRing->widget(), field);
  EXPECT_TRUE(fieldRing->isVisible());
  const QRect around(field->mapTo(fieldRing->parentWidget(), QPoint(0, 0)), field->size());
  EXPECT_TRUE(fieldRing->geometry().contains(around));
  EXPECT_EQ(fieldRing->grab().toImage().pixelColor(0, fieldRing->height() / 2), ring);
  canvas().setFocus(Qt::OtherFocusReason);
  EXPECT_FALSE(fieldRing->isVisible()) << "the canvas draws its own";
  press(Qt::Key_F5);
  settle();
  ASSERT_TRUE(presentation().isChecked());
  // Twice as thick on a projector.
  EXPECT_EQ(edge(0), ring);
  EXPECT_EQ(edge(3), ring);
}

}  // namespace
}  // namespace redlab::gui
