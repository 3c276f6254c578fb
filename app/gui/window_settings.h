#pragma once
/// \file
/// What the window remembers between runs: its geometry and dock layout, presentation mode,
/// the legend and its corner, and the directory the file dialogs last used. The keys are the
/// ones users' settings already hold; main.cpp names the organisation and application they are
/// stored under.

#include <QByteArray>
#include <QString>

#include <functional>

class QAction;
class QMainWindow;

namespace redlab::gui {

class ArmCanvas;

/// Restores `window`'s geometry, then (after `fitToScreen`, so that a layout saved on a larger
/// screen does not open past this one) its docks, the `presentation` action and the legend.
/// The docks' sizes are those of the screen they were saved on: the window shares them out
/// again for its own screen once it is shown (balanceDocks() in screen_fit.h).
void restoreWindowSettings(QMainWindow& window, ArmCanvas& canvas, QAction& presentation,
                           const std::function<void()>& fitToScreen);
/// Saves what restoreWindowSettings() reads. `geometry` is the window's as saveGeometry()
/// writes it outside presentation mode (PresentationMode::normalGeometry()): a window closed
/// full screen opens again at its own size and place, then goes full screen with presentation.
void saveWindowSettings(const QMainWindow& window, const QByteArray& geometry,
                        const ArmCanvas& canvas, const QAction& presentation);
/// The directory file dialogs start in: the last one used, else the home directory.
QString lastDirectory();
/// Remembers the directory of `path` for the next file dialog.
void rememberDirectory(const QString& path);

}  // namespace redlab::gui
