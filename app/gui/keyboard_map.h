#pragma once
/// \file
/// The window's keyboard map, read from its actions: every key the window answers is a
/// QAction's shortcut, so this list is complete by construction and Help > Keyboard shortcuts
/// cannot fall behind the keys.

#include <QString>

#include <vector>

class QWidget;

namespace redlab::gui {

/// One shortcut of one action.
struct KeyBinding {
  QString keys;    ///< As the platform writes it: "Ctrl+]", "Shift+F5", "Space".
  QString action;  ///< The action's text without its & marks.
  QString place;   ///< "View", "View ▸ Legend", or kAnywhere for an action outside the menus.
};

/// Where an action outside the menus answers: anywhere in the window.
extern const char* const kAnywhere;

/// Every shortcut of every action that `window` owns, in menu-bar order (menus, then their
/// submenus), then the actions outside the menus.
std::vector<KeyBinding> keyboardMap(const QWidget& window);

/// An action's text as a list shows it: "&Fit to scene" -> "Fit to scene", "R&&D" -> "R&D".
QString plainActionText(const QString& text);

}  // namespace redlab::gui
