// Help > Keyboard shortcuts is read from the window's actions: every action with a shortcut is
// in it with its key and its text, no two actions share a key, the keys of the keyboard map
// (modes, methods, long steps, End, Esc, the presenter's keys) are all actions, and the canvas
// answers no key by itself, outside the actions.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QKeyEvent>
#include <QMap>
#include <QMessageBox>
#include <QTest>

#include <algorithm>
#include <vector>

#include "canvas/arm_canvas.h"
#include "help_texts.h"
#include "keyboard_map.h"
#include "window_fixture.h"

namespace redlab::gui {
namespace {

using KeyboardMapTest = test::WindowTest;

// Every shortcut of every action the window owns, as the platform writes it, with its actions.
QMap<QString, QStringList> actionsByKey(const QWidget& window) {
  QMap<QString, QStringList> byKey;
  for (const QAction* action : window.findChildren<QAction*>())
    for (const QKeySequence& keys : action->shortcuts())
      if (!keys.isEmpty())
        byKey[keys.toString(QKeySequence::NativeText)] << plainActionText(action->text());
  return byKey;
}

TEST(PlainActionText, DropsTheMnemonicMarksAndKeepsALiteralAmpersand) {
  EXPECT_EQ(plainActionText("&Fit to scene"), "Fit to scene");
  EXPECT_EQ(plainActionText("P&resentation"), "Presentation");
  EXPECT_EQ(plainActionText("R&&D"), "R&D");
  EXPECT_EQ(plainActionText("Plain"), "Plain");
}

TEST_F(KeyboardMapTest, HelpListsEveryActionWithAShortcutWithItsKeyAndText) {
  QAction* help = window_.findChild<QAction*>("help-keyboard");
  ASSERT_NE(help, nullptr);
  help->trigger();
  auto* box = window_.findChild<QMessageBox*>("keyboardShortcuts");
  ASSERT_NE(box, nullptr);
  const QString shown = box->text();
  const std::vector<KeyBinding> map = keyboardMap(window_);
  int shortcuts = 0;
  for (const QAction* action : window_.findChildren<QAction*>()) {
    for (const QKeySequence& keys : action->shortcuts()) {
      if (keys.isEmpty())
        continue;
      ++shortcuts;
      const QString key = keys.toString(QKeySequence::NativeText);
      const QString text = plainActionText(action->text());
      const auto listed = std::find_if(map.begin(), map.end(), [&](const KeyBinding& b) {
        return b.keys == key && b.action == text;
      });
      EXPECT_NE(listed, map.end()) << key.toStdString() << " " << text.toStdString();
      const QString row =
          QString("<tt>%1</tt></td><td>%2</td>").arg(key.toHtmlEscaped(), text.toHtmlEscaped());
      EXPECT_TRUE(shown.contains(row)) << row.toStdString();
    }
  }
  EXPECT_EQ(static_cast<int>(map.size()), shortcuts) << "one row per shortcut, none twice";
  EXPECT_GT(shortcuts, 30);
  box->close();
}

TEST_F(KeyboardMapTest, NoTwoActionsShareAShortcut) {
  const QMap<QString, QStringList> byKey = actionsByKey(window_);
  for (auto it = byKey.begin(); it != byKey.end(); ++it)
    EXPECT_EQ(it.value().size(), 1)
        << it.key().toStdString() << ": " << it.value().join(" | ").toStdString();
}

TEST_F(KeyboardMapTest, TheKeyboardMapsKeysAreAllActions) {
  const QMap<QString, QStringList> byKey = actionsByKey(window_);
  for (const QKeySequence& keys : {QKeySequence(Qt::CTRL + Qt::Key_1),
                                   QKeySequence(Qt::CTRL + Qt::Key_2),
                                   QKeySequence(Qt::CTRL + Qt::Key_3),
                                   QKeySequence(Qt::CTRL + Qt::Key_BracketRight),
                                   QKeySequence(Qt::CTRL + Qt::Key_BracketLeft),
                                   QKeySequence(Qt::Key_End),
                                   QKeySequence(Qt::Key_Home),
                                   QKeySequence(Qt::SHIFT + Qt::Key_Left),
                                   QKeySequence(Qt::SHIFT + Qt::Key_Right),
                                   QKeySequence(Qt::Key_Left),
                                   QKeySequence(Qt::Key_Right),
                                   QKeySequence(Qt::Key_Space),
                                   QKeySequence(Qt::Key_Escape),
                                   QKeySequence(Qt::Key_F5),
                                   QKeySequence(Qt::SHIFT + Qt::Key_F5),
                                   QKeySequence(Qt::Key_PageDown),
                                   QKeySequence(Qt::Key_PageUp),
                                   QKeySequence(Qt::Key_F),
                                   QKeySequence(Qt::Key_L),
                                   QKeySequence(Qt::Key_D)})
    EXPECT_TRUE(byKey.contains(keys.toString(QKeySequence::NativeText)))
        << keys.toString().toStdString();
  // The actions outside the menus are listed under their own heading.
  const std::vector<KeyBinding> map = keyboardMap(window_);
  const auto escape = std::find_if(map.begin(), map.end(), [](const KeyBinding& b) {
    return b.keys == QKeySequence(Qt::Key_Escape).toString(QKeySequence::NativeText);
  });
  ASSERT_NE(escape, map.end());
  EXPECT_EQ(escape->place, kAnywhere);
  const auto fit = std::find_if(map.begin(), map.end(), [](const KeyBinding& b) {
    return b.keys == QKeySequence(Qt::Key_F).toString(QKeySequence::NativeText);
  });
  ASSERT_NE(fit, map.end());
  EXPECT_EQ(fit->place, "View");
}

TEST_F(KeyboardMapTest, TheCanvasAnswersNoKeyOutsideTheActions) {
  // Handed straight to the canvas, past the shortcut map: a key the canvas handled itself
  // would be accepted here and missing from Help > Keyboard shortcuts.
  ArmCanvas& canvas = *window_.canvas();
  window_.findChild<QAction*>("path-draw")->trigger();
  ASSERT_TRUE(canvas.drawingPath());
  for (Qt::Key key : {Qt::Key_Escape, Qt::Key_F, Qt::Key_Space, Qt::Key_Left, Qt::Key_Home}) {
    QKeyEvent event(QEvent::KeyPress, key, Qt::NoModifier);
    // QObject::event() itself: QApplication::sendEvent() would try the shortcuts first.
    static_cast<QObject&>(canvas).event(&event);
    EXPECT_FALSE(event.isAccepted()) << QKeySequence(key).toString().toStdString();
  }
  EXPECT_TRUE(canvas.drawingPath()) << "only the window's Esc action ends a drawing";
}

}  // namespace
}  // namespace redlab::gui
