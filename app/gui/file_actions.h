#pragma once
/// \file
/// What the File menu does, apart from the menu itself: open, new, save and save as, Open
/// Recent, the CSV and plot exports, Reset to the example, the window's title, and the
/// unsaved-changes question before anything replaces the scene (New, Open, Open Recent, an
/// example or a lesson from the Examples tab) and before the window closes. It lives in app/,
/// not in widgets/: it is
/// the app's policy (dialogs, message boxes over the window, the status line) around the
/// document's own reading and writing (document/scene_files.h, document/recent_files.h).

#include <QMessageBox>
#include <QObject>
#include <QString>
#include <QStringList>

#include <functional>
#include <memory>
#include <optional>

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

  /// Loads a scenario (resource or file) as the browser and File > Open do, once the scene's
  /// unsaved changes are settled (settleUnsavedChanges()). Returns the document's problem, or
  /// empty: loaded, or kept because the user cancelled (the scene, its undo history and the
  /// file name untouched).
  QString openScenario(const QString& path);
  /// File > Open: a file dialog that takes any name, then openScenario(), whose reader words
  /// what is wrong with the name (missing, a FIFO, a loop of links).
  void chooseAndOpen();
  /// File > New: a new scene on the preset arm `key` (armPresets()), in no file and clean until
  /// edited, as one undo step, once the unsaved changes are settled. Returns why not, or empty
  /// (also after a Cancel).
  QString newScene(const QString& key);
  /// Opens an entry of File > Open Recent, once the unsaved changes are settled; one whose file
  /// is gone is taken off the list with a message. Returns whether the scene was loaded.
  bool openRecentFile(const QString& path);
  QStringList recentFiles() const;
  /// The scene file that Save writes (empty until a file was opened or saved).
  const QString& currentFile() const { return currentFile_; }

  /// Writes the scene to `path` and makes it the current file. A scene that began as a built-in
  /// example is written as a copy of its own (copyOfExample(): named after the file, "based
  /// on" the example, its arm renamed when edited), with the example's lesson. On failure a
  /// message box names the path and the problem, and the scene stays as it is. Returns whether
  /// it was written.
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
  /// What a replace or a close with unsaved changes asks: Save, Discard or Cancel.
  using Question = std::function<QMessageBox::StandardButton()>;
  /// Replaces the modal QMessageBox named "unsavedChanges" that settleUnsavedChanges() shows;
  /// tests answer with it. An empty one brings the message box back.
  void setUnsavedChangesQuestion(Question question) { question_ = std::move(question); }
  /// Before the scene is replaced or the window closes (`before`: "quitting", "opening another
  /// scene"): when there are unsaved changes, asks Save, Discard or Cancel, and saves when told
  /// to (Save As when there is no file). False when the scene is to stay (Cancel, or a Save
  /// that did not write it, a Save As dialog cancelled among them).
  bool settleUnsavedChanges(const QString& before);

 signals:
  /// A scene was opened, made new or reset: the window fits it and plans a comparison.
  void sceneLoaded();

 private:
  void rebuildRecentMenu();
  /// openScenario() without the question.
  QString loadScenario(const QString& path);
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
  /// The built-in example the scene began as (empty for a file or a new scene): Save writes a
  /// copy of it under a name of its own.
  std::optional<Scenario> example_{};
  Question question_;
};

}  // namespace redlab::gui
