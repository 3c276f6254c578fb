// What the app says of a path it cannot read as a scene: a FIFO or a device "is not a regular
// file", as the CLI says (one definition in the core), never "Operation not supported", and a
// loop of symbolic links "too many levels of symbolic links", never "no such file". Opening a
// FIFO must not hang the app.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <memory>

#include "document/recent_files.h"
#include "document/scene_document.h"
#include "main_window.h"
#include "redlab/scenario/scenario.h"

namespace redlab::gui {
namespace file_messages_test {

class FileMessagesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(files_.isValid());
    QSettings().remove(RecentFiles::kSettingsKey);
    window_ = std::make_unique<MainWindow>();
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    document().setRunning(false);
  }
  void TearDown() override {
    for (QMessageBox* box : window_->findChildren<QMessageBox*>())
      box->close();
  }
  SceneDocument& document() { return window_->document(); }
  QString file(const QString& name) const { return files_.filePath(name); }
  // Two links that lead to each other; returns the first.
  QString linkLoop() const {
    const QString a = file("loop-a.json");
    const QString b = file("loop-b.json");
    EXPECT_TRUE(QFile::link(b, a));
    EXPECT_TRUE(QFile::link(a, b));
    return a;
  }

  QTemporaryDir files_;
  std::unique_ptr<MainWindow> window_;
};

TEST_F(FileMessagesTest, AFifoIsNotARegularFileAndOpeningItDoesNotBlock) {
  const QString fifo = file("pipe.json");
  ASSERT_EQ(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
  const SceneSnapshot before = document().snapshot();
  const QString problem = window_->openScenario(fifo);
  EXPECT_TRUE(problem.contains("is not a regular file (a FIFO)")) << problem.toStdString();
  EXPECT_FALSE(problem.contains("not supported", Qt::CaseInsensitive)) << problem.toStdString();
  // The same words as the core's, which the CLI prints too.
  EXPECT_TRUE(problem.contains(QString::fromStdString(
      fileKindProblem(QFile::encodeName(fifo).toStdString()).value_or("?"))));
  EXPECT_TRUE(document().statusMessage().contains("is not a regular file (a FIFO)"))
      << document().statusMessage().toStdString();
  EXPECT_TRUE(sameSnapshot(document().snapshot(), before));
}

TEST_F(FileMessagesTest, ADeviceIsNotARegularFile) {
  const QString problem = window_->openScenario("/dev/null");
  EXPECT_TRUE(problem.contains("is not a regular file (a character device)"))
      << problem.toStdString();
}

TEST_F(FileMessagesTest, ALoopOfLinksSaysSoAndNotNoSuchFile) {
  const QString loop = linkLoop();
  const QString problem = window_->openScenario(loop);
  EXPECT_TRUE(problem.contains("too many levels of symbolic links")) << problem.toStdString();
  EXPECT_FALSE(problem.contains("no such file", Qt::CaseInsensitive)) << problem.toStdString();
}

TEST_F(FileMessagesTest, FileOpenLeavesTheWordingOfALoopToTheReader) {
  const QString loop = linkLoop();
  // The user types the link's name into File > Open's dialog and accepts it.
  bool chosen = false;
  int tries = 0;
  QTimer chooser;
  // The dialog is looked up as the window's child: with no other window active (this test run
  // alone) the offscreen platform need not make it the active modal widget. After 2 s of
  // tries it is rejected, so that a dialog that will not take the name fails the test instead
  // of hanging it.
  QObject::connect(&chooser, &QTimer::timeout, [this, &chosen, &tries, &loop] {
    for (QFileDialog* dialog : window_->findChildren<QFileDialog*>()) {
      if (!dialog->isVisible())
        continue;
      if (++tries > 100) {
        dialog->reject();
        return;
      }
      // Typed, as a user would: selectFile() takes only names the dialog's model lists, and a
      // loop of links is not listed (it cannot be stat'ed).
      if (auto* name = dialog->findChild<QLineEdit*>("fileNameEdit"))
        name->setText(loop);
      static_cast<QDialog*>(dialog)->accept();  // QFileDialog::accept(), public in QDialog
      chosen = true;
    }
  });
  chooser.start(20);
  QAction* open = nullptr;
  for (QAction* action : window_->findChildren<QAction*>())
    if (action->shortcut() == QKeySequence(QKeySequence::Open))
      open = action;
  ASSERT_NE(open, nullptr);
  open->trigger();
  chooser.stop();
  EXPECT_TRUE(chosen);
  EXPECT_TRUE(document().statusMessage().contains("too many levels of symbolic links"))
      << document().statusMessage().toStdString();
}

TEST_F(FileMessagesTest, ARecentFileThatBecameALoopStaysListedAndSaysWhatItIs) {
  const QString path = file("loop-a.json");
  ASSERT_TRUE(window_->saveScenarioAs(path));
  ASSERT_TRUE(QFile::remove(path));
  ASSERT_EQ(linkLoop(), path);
  EXPECT_FALSE(RecentFiles::isGone(path));
  EXPECT_FALSE(window_->openRecentFile(path));
  EXPECT_TRUE(document().statusMessage().contains("too many levels of symbolic links"))
      << document().statusMessage().toStdString();
  EXPECT_EQ(window_->findChild<QMessageBox*>("fileProblem"), nullptr)
      << "no \"no longer exists\" box";
  EXPECT_TRUE(window_->recentFiles().contains(path));
  // A file that is really gone still is taken off.
  ASSERT_TRUE(QFile::remove(path));
  EXPECT_TRUE(RecentFiles::isGone(path));
}

}  // namespace file_messages_test
}  // namespace redlab::gui
