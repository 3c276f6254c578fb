#pragma once
/// \file
/// The window's menus and their actions: File, Edit, Arm, Path, Run, View and Help, with their
/// texts, object names and shortcuts, and the window's Esc. Every key the window answers is one
/// of these actions (or the lesson's Page Down and Page Up), so that Help > Keyboard shortcuts,
/// read from the actions (keyboard_map.h), lists them all. Each action hands its request to the
/// document, the canvas, the file actions or the window; the menus keep no state of their own.

#include <QObject>
#include <QString>

#include <functional>

class QAction;
class QMenu;

namespace redlab::gui {

class FieldFocus;
class FileActions;
class MainWindow;
class PresentationMode;

class MainMenus : public QObject {
  Q_OBJECT

 public:
  /// How a refused request is shown (the status line and the canvas's banner).
  using ShowResult = std::function<void(const QString& problem)>;

  /// Fills `window`'s menu bar; `files` and `window` must outlive the menus.
  MainMenus(MainWindow& window, FileActions& files, ShowResult showResult);

  /// View > Presentation (F5): checkable; the window's settings save and restore it.
  QAction* presentation() const { return presentation_; }
  /// What presentation mode does to the window (full screen, fonts) and the geometry to save.
  const PresentationMode& presentationMode() const { return *presentationMode_; }
  /// How many Δt Shift+Left and Shift+Right step.
  static constexpr int kLongStep = 10;

 private:
  void buildFileMenu();
  void buildEditMenu();
  /// Path: draw one with the mouse, the straight line, a circle around the target, its cycles.
  void buildPathMenu();
  void buildRunMenu();
  /// Run > Live, Trajectory, Rates (Ctrl+1, 2, 3), checked with the document's mode.
  void buildModeActions(QMenu& run);
  /// Run > Next and Previous method (Ctrl+], Ctrl+[), in the solver panel's order.
  void buildMethodActions(QMenu& run);
  void buildViewMenu();
  void buildHelpMenu();
  /// Esc, outside the menus: cancels a drawing, else leaves a field, else leaves presentation.
  void buildEscape();
  /// The method `offset` places after the current one in the solver panel's list, cyclically.
  void stepMethod(int offset);

  MainWindow& window_;
  FileActions& files_;
  ShowResult showResult_;
  QAction* presentation_{nullptr};
  PresentationMode* presentationMode_{nullptr};
  FieldFocus* fieldFocus_{nullptr};
};

}  // namespace redlab::gui
