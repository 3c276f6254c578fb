#pragma once
/// \file
/// The main window: it lays out the canvas, the panels, the plots and the example browser
/// around one SceneDocument and wires the widgets' requests to it. It holds no scene state, and
/// no job of its own: the menus are MainMenus' (main_menus.h), files and the unsaved-changes
/// question FileActions' (file_actions.h), what is remembered between runs window_settings.h's,
/// fitting the screen screen_fit.h's, the help texts help_texts.h's. The file and help
/// functions below only pass on to them, for main.cpp and the tests.

#include <QMainWindow>
#include <QMessageBox>
#include <QString>
#include <QStringList>

#include <functional>

class QDockWidget;
class QTabWidget;

namespace redlab {
enum class LessonView;
}

namespace redlab::gui {

class StatusLabel;

class ArmCanvas;
class ArmEditorPanel;
class ComparePanel;
class SelfMotionPanel;
class ExampleBrowser;
class FileActions;
class LessonPanel;
class MainMenus;
class MatrixInspector;
class PlotPanel;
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
  LessonPanel* lessonPanel() const { return lesson_; }
  SceneUndo& undo() const { return *undo_; }
  /// Arm > Edit arm: brings the side panel's Arm tab to the front.
  void showArmEditor();
  /// Presentation mode: larger lines and labels on the canvas, larger fonts in the panels, the
  /// window full screen (presentation_mode.h).
  void setPresentation(bool on);
  /// What the command line asked for and could not get (a scenario that cannot be read, a bad
  /// --at), in a non-blocking warning box named "commandLineProblem" over the window, which
  /// opens anyway: started from a desktop, nobody reads stderr.
  QMessageBox* showCommandLineProblem(const QString& problem);

  // ---- Files (FileActions does them; see file_actions.h) ----------------------------------
  /// Loads a scenario (resource or file) as the browser and File > Open do, after the
  /// unsaved-changes question (empty after a Cancel too: the scene stays).
  QString openScenario(const QString& path);
  /// File > New: a new scene on the preset arm `key` (armPresets()), in no file, as one undo step.
  QString newScene(const QString& key);
  /// The scene file that Save writes (empty until a file was opened or saved).
  const QString& currentFile() const;
  /// Writes the scene to `path` and makes it the current file (message box on failure).
  bool saveScenarioAs(const QString& path);
  /// Opens an entry of File > Open Recent (one that is gone is taken off with a message).
  bool openRecentFile(const QString& path);
  /// File > Open Recent's entries, newest first.
  QStringList recentFiles() const;
  /// Writes the planned trajectory with the CLI's CSV columns (message box on failure).
  bool exportTrajectory(const QString& path);
  /// Writes the plot of the front tab as PNG or PDF, by the suffix (message box on failure).
  bool exportCurrentPlot(const QString& path);
  /// Run > Reset to the example: the scene last opened again, as one undo step.
  QString resetToLoadedScene();

  // ---- Quitting and Help ------------------------------------------------------------------
  /// What a close, File > New, Open, Open Recent or an example (or lesson) from the Examples
  /// tab asks when the scene has unsaved changes: Save, Discard or Cancel. The default shows a
  /// modal QMessageBox named "unsavedChanges"; tests replace it to answer without a dialog.
  using UnsavedChangesQuestion = std::function<QMessageBox::StandardButton(MainWindow&)>;
  void setUnsavedChangesQuestion(UnsavedChangesQuestion question);
  /// Whether the scene differs from the file it was opened from or last saved to.
  bool hasUnsavedChanges() const;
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

 private:
  /// The run controls across the top, the canvas in the middle, the side panel's tabs at the
  /// right, the plots and the compare table tabbed under the canvas, the status line at the
  /// bottom.
  void buildLayout();
  /// Adds the "SVD", "Matrices", "Self-motion" and "Arm" tabs to the side panel.
  void buildInsightTabs();
  void wireCanvas();
  void wirePanels();
  void wireInsightPanels();
  /// A refused request: in the status line, and as a banner on the canvas that fades.
  void showRequestResult(const QString& problem);
  void showDocumentStatus();
  /// A scene was opened, made new or reset: fit it, and open a comparison planned.
  void showLoadedScene();
  /// The "Lesson" side tab (hidden while the scene has no lesson), its requests wired, and
  /// Page Down and Page Up as its Next and Back wherever the focus is, one Δt of a planned run
  /// without a lesson (main_window_lesson.cpp).
  void buildLessonTab();
  /// Brings a lesson step's view to the front: a plot tab, a side tab, the compare table.
  void showLessonView(LessonView view, const QString& matrix);
  /// Gives the side panel the width its tabs need and the canvas half the height (screen_fit.h).
  void balanceDocks();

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
  LessonPanel* lesson_{nullptr};
  StatusLabel* status_{nullptr};
  SceneUndo* undo_{nullptr};
  FileActions* files_{nullptr};
  MainMenus* menus_{nullptr};
};

}  // namespace redlab::gui
