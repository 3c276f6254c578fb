#pragma once
/// \file
/// The texts of Help > How to use, About, Canvas key and Keyboard shortcuts, kept out of the
/// dialogs so that the tests read exactly what the window shows.

#include <QString>

#include <vector>

namespace redlab::gui {

struct KeyBinding;

/// The app's version: CMake's PROJECT_VERSION, compiled in by app/CMakeLists.txt.
QString applicationVersionText();

/// Help > How to use (plain text): the drags, the menus and the keys, in a few lines.
QString howToUseText();

/// Help > About (rich text): the version, the chapter the app teaches and its source, and the
/// licences of the libraries the app is built on.
QString aboutText(const QString& version);

/// Help > Canvas key (rich text): what each handle, colour and line of the canvas means, as
/// widgets/canvas/canvas_painter.cpp draws them.
QString canvasKeyText();

/// Help > Keyboard shortcuts (rich text): `map` (keyboardMap() of the window) as one table per
/// menu, each key beside what it does.
QString keyboardShortcutsText(const std::vector<KeyBinding>& map);

}  // namespace redlab::gui
