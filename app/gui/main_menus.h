#pragma once
/// \file
/// The window's menus and their actions: File, Edit, Arm, Path, Run, View and Help, with their
/// texts, object names and shortcuts. Each action hands its request to the document, the
/// canvas, the file actions or the window; the menus keep no state of their own.

#include <QObject>
#include <QString>

#include <functional>

class QAction;
class QMenu;

namespace redlab::gui {

class FileActions;
class MainWindow;

class MainMenus : public QObject {
  Q_OBJECT

 public:
  /// How a refused request is shown (the status line and the canvas's banner).
  using ShowResult = std::function<void(const QString& problem)>;

  /// Fills `window`'s menu bar; `files` and `window` must outlive the menus.
  MainMenus(MainWindow& window, FileActions& files, ShowResult showResult);

  /// View > Presentation (F5): checkable; the window's settings save and restore it.
  QAction* presentation() const { return presentation_; }

 private:
  void buildFileMenu();
  void buildEditMenu();
  /// Path: draw one with the mouse, the straight line, a circle around the target, its cycles.
  void buildPathMenu();
  void buildRunMenu();
  void buildViewMenu();
  void buildHelpMenu();

  MainWindow& window_;
  FileActions& files_;
  ShowResult showResult_;
  QAction* presentation_{nullptr};
};

}  // namespace redlab::gui
