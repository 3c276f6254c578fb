#pragma once
/// \file
/// The SVD of J_e made visible (Sec. 2.2.1, Eq. 2.16-2.17, 2.48): the singular values sigma_i
/// of J_e at the posture on screen, the condition number and the manipulability
/// w = sqrt(det(J_e J_e^T)); a plot of the two singular-value maps of Eq. 2.48, 1/sigma of the
/// pseudo-inverse and sigma/(sigma^2 + lambda^2) of damped least squares, with the current
/// sigma_i marked on both; and, for the augmented Jacobian (Eq. 2.35), det(J_a) over time, so
/// that an algorithmic singularity (Sec. 2.2.1.2) shows as a zero crossing.
///
/// The panel only reads the document and computes J_e(q) itself, so it shows the same numbers
/// in live, rates and trajectory mode (at the cursor). Updates are coalesced by one timer.

#include <QTimer>
#include <QWidget>

#include <deque>
#include <vector>

#include "document/scene_document.h"
#include "redlab/kinematics/jacobian_analysis.h"

class QCPGraph;
class QCPItemStraightLine;
class QCustomPlot;
class QLabel;

namespace redlab::gui {

class SvdPanel : public QWidget {
  Q_OBJECT

 public:
  /// Shortest time between two updates (ms): 30 Hz, as the plot panel.
  static constexpr int kRefreshIntervalMs = 33;
  /// Samples of each curve of Eq. 2.48.
  static constexpr int kCurveSamples = 400;
  /// Postures of a planned run at which det(J_a) is computed, per pixel of the plot's width.
  static constexpr int kDeterminantsPerPixel = 4;

  /// Shows `document`, which must outlive the panel.
  explicit SvdPanel(const SceneDocument& document, QWidget* parent = nullptr);

  /// The SVD of J_e at the posture on screen, as last shown.
  const JacobianAnalysis& analysis() const { return analysis_; }
  /// w = product of the singular values, as last shown.
  double manipulability() const { return manipulability_; }
  /// True when J_e has lost rank at the posture on screen (rank < min(m, n)).
  bool showsSingularity() const;
  /// The text of every number label, one per line (what a reader of the panel sees).
  QString summaryText() const;
  /// The plot of Eq. 2.48 and the plot of det(J_a) over time (owned by the panel).
  QCustomPlot* gainPlot() const { return gainPlot_; }
  QCustomPlot* determinantPlot() const { return determinantPlot_; }
  /// Brings labels and plots up to date at once (for tests, and before a grab).
  void refreshNow();

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  struct DeterminantSample {
    double key{0.0};  ///< Live time (s), or the count of postures seen in rates mode.
    double value{0.0};
  };

  void scheduleRefresh();
  void refresh();
  void updateLabels();
  void updateGainPlot();
  void updateDeterminantPlot();
  /// Appends det(J_a) at the shown posture to the live record (live and rates mode).
  void recordDeterminant();
  bool augmented() const;

  const SceneDocument& document_;
  JacobianAnalysis analysis_{};
  double manipulability_{0.0};
  QLabel* verdict_{nullptr};
  QLabel* numbers_{nullptr};  ///< A table: sigma_i, kappa, w, lambda, det(J_a).
  QLabel* note_{nullptr};     ///< Units and what lambda means for the method.
  QCustomPlot* gainPlot_{nullptr};
  QCPGraph* exactCurve_{nullptr};
  QCPGraph* dampedCurve_{nullptr};
  QCPGraph* exactMarks_{nullptr};
  QCPGraph* dampedMarks_{nullptr};
  QCustomPlot* determinantPlot_{nullptr};
  QCPGraph* determinantCurve_{nullptr};
  QCPItemStraightLine* cursorLine_{nullptr};
  /// det(J_a) of recent frames in live and rates mode, the last kTraceSeconds (or samples).
  std::deque<DeterminantSample> liveDeterminants_{};
  Eigen::VectorXd lastRecordedPosture_{};
  int ratesCount_{0};
  /// The samples of the shown trajectory where det(J_a) is computed (every one of a short run,
  /// evenly spaced ones of a long run), and det(J_a) there; recomputed when the run changes.
  std::vector<int> runDeterminantColumns_{};
  std::vector<double> runDeterminants_{};
  bool runDeterminantsStale_{true};
  QTimer refreshTimer_;
};

}  // namespace redlab::gui
