#pragma once
/// \file
/// The status readout: method, task error, smallest singular value, active tasks, Box2D
/// clearance and contacts (and for a planned run its steps with a contact and inside a surface
/// of influence), solver time per frame and frame rate. Refreshed a few times a
/// second so the numbers stay readable while the loop runs at 60 Hz.

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

class QLabel;

namespace redlab::gui {

class SceneDocument;
class StatusLabel;
class ArmCanvas;

class StatusReadout : public QWidget {
  Q_OBJECT

 public:
  StatusReadout(const SceneDocument& document, const ArmCanvas& canvas, QWidget* parent = nullptr);
  /// The readout as one line of text (for tests and the clipboard).
  QString text() const;
  void refresh();

 private:
  const SceneDocument& document_;
  const ArmCanvas& canvas_;
  StatusLabel* label_{nullptr};
  QTimer timer_;
  QElapsedTimer clock_;
  int frames_{0};
  double framesPerSecond_{0.0};
};

}  // namespace redlab::gui
