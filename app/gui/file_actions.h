#pragma once
/// \file
/// What the File menu does, apart from the menu itself: open, new, save and save as, Open
/// Recent, the CSV and plot exports, Reset to the example, the window's title, and the
/// unsaved-changes question before the window closes. It lives in app/, not in widgets/: it is
/// the app's policy (dialogs, message boxes over the window, the status line) around the
/// document's own reading and writing (document/scene_files.h, document/recent_files.h).

#include <QMessageBox>
#include <QObject>
#include <QString>
#include <QStringList>

#include <functional>
#include <memory>

#include "redlab/session/session_types.h"

class QMainWindow;
class QMenu;

namespace redlab::gui {

class PlotPanel;
class RecentFiles;
class SceneDocument;
class SceneUndo;
class StatusLabel;

class FileActions : public QObject {
  Q_OBJECT

 public:
  /// Acts on `document` for `window` (the parent of its dialogs and message boxes), reporting
  /// in `status`; all must outlive it. `undo`'s clean state is "saved".
  FileActions(QMainWindow& window, SceneDocument& document, SceneUndo& undo, StatusLabel& status,
              PlotPanel& plots);
  ~FileActions() override;

  /// The menu that lists the recent files, rebuilt each time it opens (owned by the menu bar).
  void setRecentMenu(QMenu* menu);

  /// Loads a scenario (resource or file) as the browser and File > Open do.
  QString openScenario(const QString& path);
  /// File > Open: a file dialog, then openScenario().
  void chooseAndOpen();
  /// File > New: a new scene on the preset arm `key` (armPresets()), unsaved, as one undo step.
  QString newScene(const QString& key);
  /// Opens an entry of File > Open Recent; one whose file is gone is taken off the list with
  /// a message. Returns whether the scene was loaded.
  bool openRecentFile(const QString& path);
  QStringList recentFiles() const;
  /// The scene file that Save writes (empty until a file was opened or saved).
  const QString& currentFile() const { return currentFile_; }

  /// Writes the scene to `path` and makes it the current file. On failure a message box names
  /// the path and the problem, and the scene stays as it is. Returns whether it was written.
  bool saveScenarioAs(const QString& path);
  /// File > Save: the current file, or Save As when there is none.
  void save();
  /// File > Save As: a file dialog, then saveScenarioAs().
  void chooseAndSave();
  /// Writes the planned trajectory with the CLI's CSV columns (message box on failure).
  bool exportTrajectory(const QString& path);
  void chooseAndExportTrajectory();
  /// Writes the plot of the front tab as PNG or PDF, by the suffix (message box on failure).
  bool exportCurrentPlot(const QString& path);
  void chooseAndExportPlot();

  /// Run > Reset to the example: loads again the scene last opened (file or example list, or
  /// the start-up scene), as one undo step. Returns the document's problem, if any.
  QString resetToLoadedScene();
  /// The document now shows a freshly loaded scene: remember it for Reset to the example.
  void rememberLoadedScene();

  /// Whether the scene differs from the file it was opened from or last saved to.
  bool hasUnsavedChanges() const;
  /// What a close with unsaved changes asks: Save, Discard or Cancel.
  using Question = std::function<QMessageBox::StandardButton()>;
  /// Before the window closes: asks `question` (or, when empty, a modal QMessageBox named
  /// "unsavedChanges") and saves when told to. False when the window stays open (Cancel, or
  /// a Save that did not write the scene).
  bool settleUnsavedChanges(const Question& question);

 signals:
  /// A scene was opened, made new or reset: the window fits it and plans a comparison.
  void sceneLoaded();

 private:
  void rebuildRecentMenu();
  /// The scene now matches the file at `path`, just opened or saved: Save writes there.
  void adoptFile(const QString& path);
  /// The end of a write: a message box naming the problem, or `done` in the status line.
  bool reportWrite(const QString& title, const QString& problem, const QString& done,
                   const QString& path);
  void showFileProblem(const QString& title, const QString& problem);
  void updateTitle();

  QMainWindow& window_;
  SceneDocument& document_;
  SceneUndo& undo_;
  StatusLabel& status_;
  PlotPanel& plots_;
  std::unique_ptr<RecentFiles> recent_;
  QMenu* recentMenu_{nullptr};
  QString currentFile_;
  /// The scene as last loaded (its scenario and the state loading gave it), for Reset.
  SceneSnapshot loadedScene_{};
};

}  // namespace redlab::gui
