#pragma once
/// \file
/// The matrices of one velocity-level step, laid out as the book prints them (the core's
/// methodMatrices(), which `redundancy-cli rates --verbose` prints too): J_e (Eq. 2.2,
/// 2.14), the method's inverse (J_e^+ of Eq. 2.16-2.18, the damped inverse of Eq. 2.47 and
/// 2.96, J_a and J_a^-1 of Eq. 2.35-2.40, the matrix of Eq. 2.59), the null-space projector
/// I - J_e^+ J_e (Eq. 2.20), the stacked additional tasks J_c and z-dot_d (Eq. 2.33, 2.56),
/// the weights diag(W_e), diag(W_c), diag(W_v) of configuration control (Eq. 2.55-2.59), x-dot
/// and q-dot, split for the null-space method into J^+ x-dot (Eq. 2.15) and (I - J^+ J) v
/// (Eq. 2.19-2.21). Beyond the chapter: J^+, P, J_c P and its inverse (priority, srpriority),
/// W and dH/dq (wln), the box, W with the saturated joints and the task scale s (sns), sigma_i,
/// gamma_i and the damping of each singular direction (sdls). Two buttons copy everything
/// shown as plain text or LaTeX.
///
/// The inspector reads the document and resolves the step again with its own resolver (with
/// keepMatrices), so it never changes the scene. It shows the live step, the rates of rates
/// mode, or the trajectory at the cursor; while running it refreshes at most 10 times a second.
/// A lesson step may frame one matrix (setHighlightedMatrix) and, for an exercise not yet
/// tried, leave out q-dot, its answer (setRatesHidden).

#include <QTimer>
#include <QWidget>

#include <vector>

#include "document/scene_document.h"
#include "redlab/methods/redundancy_problem.h"
#include "redlab/text/matrix_text.h"

class QLabel;
class QPushButton;
class QVBoxLayout;

namespace redlab::gui {

class MatrixInspector : public QWidget {
  Q_OBJECT

 public:
  /// Shortest time between two refreshes while running (ms): 10 Hz, as fast as anyone reads.
  static constexpr int kRunningRefreshMs = 100;

  /// Shows `document`, which must outlive the inspector.
  explicit MatrixInspector(const SceneDocument& document, QWidget* parent = nullptr);

  /// The matrices as last shown, in display order.
  const std::vector<LabelledMatrix>& matrices() const { return matrices_; }
  /// Everything shown, as "Copy as text" puts it on the clipboard.
  QString plainText() const;
  /// Everything shown, as "Copy as LaTeX" puts it on the clipboard.
  QString latexText() const;
  QPushButton* copyTextButton() const { return copyText_; }
  QPushButton* copyLatexButton() const { return copyLatex_; }
  /// Resolves the step and rebuilds the view at once (for tests, and before a grab).
  void refreshNow();
  /// Frames the matrix of `key` (a methodMatrices() key, "J_e") and scrolls it into view;
  /// empty: none.
  void setHighlightedMatrix(const QString& key);
  const QString& highlightedMatrix() const { return highlighted_; }
  /// Leaves out q-dot and its parts (MatrixRole::Rate) while `hidden`.
  void setRatesHidden(bool hidden);
  /// The title label of the matrix shown under `key`, or nullptr.
  QLabel* matrixTitle(const QString& key) const;

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  /// Refreshes now when paused; while running, at most once per kRunningRefreshMs.
  void documentChanged();
  void refresh();
  /// The x-dot of the step on screen: the live step's command, rates mode's x-dot, or the
  /// planned x-dot of the trajectory sample at the cursor.
  Eigen::VectorXd shownTaskRate() const;
  /// Gives the methods that read the posture (wln, sns) the step on screen as it was taken:
  /// in a run, step k after step k - 1 with the run's dt; live, the frame's dt and wln's W and
  /// dH/dq of the last frame (which compared its gradient with the frame before); in rates
  /// mode no step length, as `redundancy-cli rates`.
  void beginShownStep();
  void rebuildView();

  const SceneDocument& document_;
  VelocityResolver resolver_;
  RateStep step_;
  std::vector<LabelledMatrix> matrices_{};
  QString heading_;
  QLabel* headingLabel_{nullptr};
  QWidget* matrixArea_{nullptr};
  QVBoxLayout* matrixLayout_{nullptr};
  class QScrollArea* scroll_{nullptr};
  QString highlighted_;
  bool scrollToHighlight_{false};
  bool ratesHidden_{false};
  QPushButton* copyText_{nullptr};
  QPushButton* copyLatex_{nullptr};
  QTimer refreshTimer_;
};

}  // namespace redlab::gui
