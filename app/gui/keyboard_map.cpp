#include "keyboard_map.h"

#include <QAction>
#include <QKeySequence>
#include <QMenu>
#include <QMenuBar>
#include <QSet>
#include <QWidget>

namespace redlab::gui {

const char* const kAnywhere = "Anywhere in the window";

namespace {

void addBindings(const QAction& action, const QString& place, std::vector<KeyBinding>& map) {
  for (const QKeySequence& keys : action.shortcuts())
    if (!keys.isEmpty())
      map.push_back(
          {keys.toString(QKeySequence::NativeText), plainActionText(action.text()), place});
}

// A menu's own actions first, then each submenu's, as a reader goes down the menu.
void walkMenu(const QMenu& menu, const QString& place, std::vector<KeyBinding>& map,
              QSet<const QAction*>& seen) {
  for (const QAction* action : menu.actions()) {
    if (action->menu() == nullptr && !seen.contains(action)) {
      seen.insert(action);
      addBindings(*action, place, map);
    }
  }
  for (const QAction* action : menu.actions())
    if (const QMenu* sub = action->menu())
      walkMenu(*sub, place + " ▸ " + plainActionText(sub->title()), map, seen);
}

}  // namespace

QString plainActionText(const QString& text) {
  QString plain;
  for (int i = 0; i < text.size(); ++i) {
    if (text[i] == '&' && i + 1 < text.size())
      ++i;  // "&x" is x underlined, "&&" a literal &
    plain += text[i];
  }
  return plain;
}

std::vector<KeyBinding> keyboardMap(const QWidget& window) {
  std::vector<KeyBinding> map;
  QSet<const QAction*> seen;
  if (const auto* bar = window.findChild<QMenuBar*>()) {
    for (const QAction* entry : bar->actions())
      if (const QMenu* menu = entry->menu())
        walkMenu(*menu, plainActionText(menu->title()), map, seen);
  }
  for (const QAction* action : window.findChildren<QAction*>()) {
    if (!seen.contains(action)) {
      seen.insert(action);
      addBindings(*action, kAnywhere, map);
    }
  }
  return map;
}

}  // namespace redlab::gui
