#pragma once
/// \file
/// The main window: it composes the canvas, the panels, the plots and the example browser
/// around one SceneDocument and wires the widgets' requests to it. It holds no scene state.

#include <QMainWindow>

class QLabel;

namespace redlab::gui {

class ArmCanvas;
class ExampleBrowser;
class MatrixInspector;
class PlotPanel;
class RunControls;
class SceneDocument;
class SolverPanel;
class StatusReadout;
class SvdPanel;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);

  SceneDocument& document() const { return *document_; }
  ArmCanvas* canvas() const { return canvas_; }
  SolverPanel* solverPanel() const { return solverPanel_; }
  RunControls* runControls() const { return runControls_; }
  PlotPanel* plotPanel() const { return plots_; }
  ExampleBrowser* exampleBrowser() const { return examples_; }
  StatusReadout* readout() const { return readout_; }
  /// Loads a scenario (resource or file) as the browser and File > Open do.
  void openScenario(const QString& path);
  /// Presentation mode: larger lines and labels on the canvas, larger fonts in the panels.
  void setPresentation(bool on);

 private:
  void buildMenus();
  void wireCanvas();
  void wirePanels();
  /// Adds the "SVD" and "Matrices" tabs (SvdPanel, MatrixInspector) to the side dock.
  void wireInsightPanels();
  void showRequestResult(const QString& problem);
  void showDocumentStatus();

  SceneDocument* document_{nullptr};
  ArmCanvas* canvas_{nullptr};
  SolverPanel* solverPanel_{nullptr};
  RunControls* runControls_{nullptr};
  PlotPanel* plots_{nullptr};
  ExampleBrowser* examples_{nullptr};
  StatusReadout* readout_{nullptr};
  SvdPanel* svdPanel_{nullptr};
  MatrixInspector* matrixInspector_{nullptr};
  QLabel* status_{nullptr};
  QLabel* hover_{nullptr};
  QAction* presentation_{nullptr};
};

}  // namespace redlab::gui
