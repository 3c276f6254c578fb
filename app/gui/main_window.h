#pragma once
/// \file
/// The main window: it composes the canvas, the panels, the plots and the example browser
/// around one SceneDocument and wires the widgets' requests to it. It holds no scene state.

#include <QMainWindow>
#include <QMessageBox>
#include <QString>
#include <QStringList>

#include <functional>
#include <memory>

#include "redlab/session/session_types.h"

class QDockWidget;
class QLabel;
class QMenu;
class QTabWidget;

namespace redlab::gui {

class StatusLabel;

class ArmCanvas;
class ArmEditorPanel;
class ComparePanel;
class SelfMotionPanel;
class ExampleBrowser;
class MatrixInspector;
class PlotPanel;
class RecentFiles;
class RunControls;
class SceneDocument;
class SceneUndo;
class SolverPanel;
class StatusReadout;
class SvdPanel;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  SceneDocument& document() const { return *document_; }
  ArmCanvas* canvas() const { return canvas_; }
  SolverPanel* solverPanel() const { return solverPanel_; }
  RunControls* runControls() const { return runControls_; }
  PlotPanel* plotPanel() const { return plots_; }
  ExampleBrowser* exampleBrowser() const { return examples_; }
  ComparePanel* comparePanel() const { return compare_; }
  SelfMotionPanel* selfMotionPanel() const { return selfMotion_; }
  ArmEditorPanel* armEditor() const { return armEditor_; }
  StatusReadout* readout() const { return readout_; }
  /// Loads a scenario (resource or file) as the browser and File > Open do.
  QString openScenario(const QString& path);
  /// File > New: a new scene on the preset arm `key` (armPresets()), unsaved, as one undo step.
  QString newScene(const QString& key);
  /// Arm > Edit arm: brings the side panel's Arm tab to the front.
  void showArmEditor();
  /// Presentation mode: larger lines and labels on the canvas, larger fonts in the panels.
  void setPresentation(bool on);
  /// What the command line asked for and could not get (a scenario that cannot be read, a bad
  /// --at), in a non-blocking warning box named "commandLineProblem" over the window, which
  /// opens anyway: started from a desktop, nobody reads stderr.
  QMessageBox* showCommandLineProblem(const QString& problem);

  // ---- Files, undo and settings (the File and Edit menus call these after their dialogs) --
  SceneUndo& undo() const { return *undo_; }
  /// The scene file that Save writes (empty until a file was opened or saved).
  const QString& currentFile() const { return currentFile_; }
  /// Writes the scene to `path` and makes it the current file. On failure a message box names
  /// the path and the problem, and the scene stays as it is. Returns whether it was written.
  bool saveScenarioAs(const QString& path);
  /// Opens an entry of File > Open Recent; one whose file is gone is taken off the list with
  /// a message. Returns whether the scene was loaded.
  bool openRecentFile(const QString& path);
  QStringList recentFiles() const;
  /// Writes the planned trajectory with the CLI's CSV columns (message box on failure).
  bool exportTrajectory(const QString& path);
  /// Writes the plot of the front tab as PNG or PDF, by the suffix (message box on failure).
  bool exportCurrentPlot(const QString& path);

  // ---- Quitting, Help and Reset to the example -------------------------------------------
  /// What a close with unsaved changes asks: Save, Discard or Cancel. The default shows a
  /// modal QMessageBox named "unsavedChanges"; tests replace it to answer without a dialog.
  using UnsavedChangesQuestion = std::function<QMessageBox::StandardButton(MainWindow&)>;
  void setUnsavedChangesQuestion(UnsavedChangesQuestion question);
  /// Whether the scene differs from the file it was opened from or last saved to.
  bool hasUnsavedChanges() const;
  /// Run > Reset to the example: loads again the scene last opened (file or example list, or
  /// the start-up scene), as one undo step. Returns the document's problem, if any.
  QString resetToLoadedScene();
  /// Help > About and Help > Canvas key: non-blocking message boxes named "about" and
  /// "canvasKey" (returned so that a caller can read or close them).
  QMessageBox* showAbout();
  QMessageBox* showCanvasKey();

 protected:
  /// Every way out (File > Quit, Ctrl+Q, the window's close button) ends here: it asks about
  /// unsaved changes, and saves the settings unless the user cancelled.
  void closeEvent(QCloseEvent* event) override;
  /// A new window size re-balances the docks (see balanceDocks()).
  void resizeEvent(QResizeEvent* event) override;
  /// Keeps the hover line in the canvas's bottom-right corner when the canvas changes size.
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void buildMenus();
  /// Path: draw one with the mouse, the straight line, a circle around the target, its cycles.
  void buildPathMenu();
  void wireCanvas();
  void wirePanels();
  /// Adds the "SVD" and "Matrices" tabs (SvdPanel, MatrixInspector) to the side dock.
  void wireInsightPanels();
  void showRequestResult(const QString& problem);
  void showDocumentStatus();
  /// File > Open Recent, Save, Save As, the exports; inserted into `file` after Open.
  void buildFileActions(QMenu* file);
  void rebuildRecentMenu();
  /// Edit > Undo / Redo and the canvas's drags merged into one undo step each.
  void wireUndo();
  /// The scene now matches the file at `path`, just opened or saved: Save writes there.
  void adoptFile(const QString& path);
  /// The end of a write: a message box naming the problem, or `done` in the status line.
  bool reportWrite(const QString& title, const QString& problem, const QString& done,
                   const QString& path);
  /// File > Save: the current file, or Save As when there is none.
  void saveOrSaveAs();
  /// File > Save As: a file dialog, then saveScenarioAs().
  void chooseFileAndSave();
  void showFileProblem(const QString& title, const QString& problem);
  void updateTitle();
  /// The directory file dialogs start in: the last one used, remembered between runs.
  QString lastDirectory() const;
  void rememberDirectory(const QString& path);
  void restoreSettings();
  /// Shrinks and moves the window so that it fits the screen it opens on.
  void fitToScreen();
  /// Gives the side panel the width its tabs need (at most 40 % of the window) and the canvas
  /// at least half the window's height, shrinking the plots down to their minimum. Runs when
  /// the window opens, changes size, or the presentation font changes.
  void balanceDocks();
  /// Sizes the hover line to its text (at most 3/5 of the canvas wide) and puts it in the
  /// canvas's bottom-right corner; hidden while there is no text.
  void placeHoverLine();
  void saveWindowSettings() const;
  /// The unsaved-changes question before closing; false when the user keeps the window open
  /// (Cancel, or a Save that did not write the scene).
  bool settleUnsavedChanges();
  /// The document now shows a freshly loaded scene: remember it for Reset to the example.
  void rememberLoadedScene();
  /// After File > Open, Open Recent or the Examples list loaded `path`: remember the scene,
  /// fit it, adopt the file and open a comparison planned.
  void showOpenedScene(const QString& path);
  /// A scene with compare variants is planned and shown in trajectory mode, its table in front.
  void openComparisonPlanned();
  /// A non-blocking, window-modal information box.
  QMessageBox* showInformation(const QString& name, const QString& title, const QString& text);

  SceneDocument* document_{nullptr};
  ArmCanvas* canvas_{nullptr};
  SolverPanel* solverPanel_{nullptr};
  RunControls* runControls_{nullptr};
  PlotPanel* plots_{nullptr};
  ExampleBrowser* examples_{nullptr};
  ComparePanel* compare_{nullptr};
  SelfMotionPanel* selfMotion_{nullptr};
  ArmEditorPanel* armEditor_{nullptr};
  QDockWidget* compareDock_{nullptr};
  QDockWidget* sideDock_{nullptr};
  QDockWidget* plotDock_{nullptr};
  QTabWidget* sidePanel_{nullptr};
  StatusReadout* readout_{nullptr};
  SvdPanel* svdPanel_{nullptr};
  MatrixInspector* matrixInspector_{nullptr};
  StatusLabel* status_{nullptr};
  QLabel* hover_{nullptr};
  QAction* presentation_{nullptr};
  SceneUndo* undo_{nullptr};
  std::unique_ptr<RecentFiles> recent_;
  QMenu* recentMenu_{nullptr};
  QString currentFile_;
  /// The scene as last loaded (its scenario and the state loading gave it), for Reset.
  SceneSnapshot loadedScene_{};
  UnsavedChangesQuestion unsavedChangesQuestion_;
};

}  // namespace redlab::gui
